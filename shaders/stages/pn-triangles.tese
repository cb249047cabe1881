// Evaluates the PN-triangle patch: the cubic Bézier position and the quadratic normal at
// each generated point. gl_TessCoord (u, v, w) weighs corners 0, 1 and 2.
#include "frame.glsl"

layout(triangles, equal_spacing, ccw) in;

in vec3 tPosition[];
in vec3 tNormal[];
in vec2 tUv[];
in vec4 tColor[];

patch in vec3 pB210;
patch in vec3 pB120;
patch in vec3 pB021;
patch in vec3 pB012;
patch in vec3 pB102;
patch in vec3 pB201;
patch in vec3 pB111;
patch in vec3 pN110;
patch in vec3 pN011;
patch in vec3 pN101;

out vec3 vWorldPosition;
out vec3 vNormal;
out vec2 vUv;
out vec4 vColor;

void main() {
  float u = gl_TessCoord.x;
  float v = gl_TessCoord.y;
  float w = gl_TessCoord.z;
  vec3 p = tPosition[0] * (u * u * u) + tPosition[1] * (v * v * v) + tPosition[2] * (w * w * w) +
           pB210 * (3.0 * u * u * v) + pB120 * (3.0 * u * v * v) + pB021 * (3.0 * v * v * w) +
           pB012 * (3.0 * v * w * w) + pB102 * (3.0 * u * w * w) + pB201 * (3.0 * u * u * w) +
           pB111 * (6.0 * u * v * w);
  vec3 n = tNormal[0] * (u * u) + tNormal[1] * (v * v) + tNormal[2] * (w * w) +
           pN110 * (u * v) + pN011 * (v * w) + pN101 * (u * w);
  vWorldPosition = p;
  vNormal = normalize(n);
  vUv = tUv[0] * u + tUv[1] * v + tUv[2] * w;
  vColor = tColor[0] * u + tColor[1] * v + tColor[2] * w;
  gl_Position = snapToSubpixel(uProjection * uView * vec4(p, 1.0));
}
