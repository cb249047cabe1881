// Displacement: each triangle is split finely (fractional odd spacing, so the level can
// change smoothly) and the evaluation shader lifts the points by the height texture.
layout(vertices = 3) out;

in vec3 vWorldPosition[];
in vec3 vNormal[];
in vec2 vUv[];
in vec4 vColor[];

out vec3 tPosition[];
out vec3 tNormal[];
out vec2 tUv[];
out vec4 tColor[];

const float LEVEL = 9.0;

void main() {
  tPosition[gl_InvocationID] = vWorldPosition[gl_InvocationID];
  tNormal[gl_InvocationID] = vNormal[gl_InvocationID];
  tUv[gl_InvocationID] = vUv[gl_InvocationID];
  tColor[gl_InvocationID] = vColor[gl_InvocationID];
  gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
  // Every invocation writes the same levels, as GL allows.
  gl_TessLevelOuter[0] = LEVEL;
  gl_TessLevelOuter[1] = LEVEL;
  gl_TessLevelOuter[2] = LEVEL;
  gl_TessLevelInner[0] = LEVEL;
}
