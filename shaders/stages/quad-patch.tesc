// A subdivided quad patch (the original engine's figure 9): each triangle is taken as a
// bilinear quad whose fourth corner meets the third, and cut into a 6 × 6 grid.
layout(vertices = 4) out;

in vec3 vWorldPosition[];
in vec3 vNormal[];
in vec2 vUv[];
in vec4 vColor[];

out vec3 tPosition[];
out vec3 tNormal[];
out vec2 tUv[];
out vec4 tColor[];

const float LEVEL = 6.0;

void main() {
  // Corners 0, 1, 2 and 2 again, in the quad's order (u along 0→1, v along 0→3).
  int src = gl_InvocationID == 3 ? 2 : gl_InvocationID;
  tPosition[gl_InvocationID] = vWorldPosition[src];
  tNormal[gl_InvocationID] = vNormal[src];
  tUv[gl_InvocationID] = vUv[src];
  tColor[gl_InvocationID] = vColor[src];
  gl_out[gl_InvocationID].gl_Position = gl_in[src].gl_Position;
  barrier();
  // After the barrier every invocation sees all corners; the last one sets the levels.
  if (gl_InvocationID == 3) {
    float edges = distance(tPosition[0], tPosition[1]) + distance(tPosition[1], tPosition[2]);
    float level = edges > 0.0 ? LEVEL : 1.0;
    for (int i = 0; i < 4; i++) gl_TessLevelOuter[i] = level;
    gl_TessLevelInner[0] = level;
    gl_TessLevelInner[1] = level;
  }
}
