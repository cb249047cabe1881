// Bilinear interpolation over the quad's four corners; the domain coordinate goes on so
// the fragment shader can shade the grid's cells in a checker.
#include "frame.glsl"

layout(quads, equal_spacing, ccw) in;

in vec3 tPosition[];
in vec3 tNormal[];
in vec2 tUv[];
in vec4 tColor[];

out vec3 vWorldPosition;
out vec3 vNormal;
out vec2 vUv;
out vec4 vColor;
out vec2 vDomain;

void main() {
  float u = gl_TessCoord.x;
  float v = gl_TessCoord.y;
  vec3 p = mix(mix(tPosition[0], tPosition[1], u), mix(tPosition[3], tPosition[2], u), v);
  vNormal = normalize(mix(mix(tNormal[0], tNormal[1], u), mix(tNormal[3], tNormal[2], u), v));
  vUv = mix(mix(tUv[0], tUv[1], u), mix(tUv[3], tUv[2], u), v);
  vColor = mix(mix(tColor[0], tColor[1], u), mix(tColor[3], tColor[2], u), v);
  vWorldPosition = p;
  vDomain = gl_TessCoord.xy;
  gl_Position = snapToSubpixel(uProjection * uView * vec4(p, 1.0));
}
