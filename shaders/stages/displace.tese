// Lifts each generated point along its normal by the height texture (uHeightMap, which
// both cores make the same, 128 × 128 and repeating), sampled at the point's world
// position so any model works.
#include "frame.glsl"

layout(triangles, fractional_odd_spacing, ccw) in;

in vec3 tPosition[];
in vec3 tNormal[];
in vec2 tUv[];
in vec4 tColor[];

uniform sampler2D uHeightMap;

out vec3 vWorldPosition;
out vec3 vNormal;
out vec2 vUv;
out vec4 vColor;

const float AMOUNT = 0.12;
const float SCALE = 0.9;

// Bilinear by hand from texelFetch: texture units filter 8-bit texels with weights of
// their own precision, which would move the surface a little differently on each device.
float heightAt(vec3 p) {
  ivec2 size = textureSize(uHeightMap, 0);
  vec2 t = (p.xz * SCALE + p.y * 0.37) * vec2(size) - 0.5;
  vec2 f = fract(t);
  ivec2 i = ivec2(floor(t));
  float h00 = texelFetch(uHeightMap, (i + ivec2(0, 0)) & (size - 1), 0).r;
  float h10 = texelFetch(uHeightMap, (i + ivec2(1, 0)) & (size - 1), 0).r;
  float h01 = texelFetch(uHeightMap, (i + ivec2(0, 1)) & (size - 1), 0).r;
  float h11 = texelFetch(uHeightMap, (i + ivec2(1, 1)) & (size - 1), 0).r;
  return mix(mix(h00, h10, f.x), mix(h01, h11, f.x), f.y);
}

void main() {
  vec3 b = gl_TessCoord;
  vec3 p = tPosition[0] * b.x + tPosition[1] * b.y + tPosition[2] * b.z;
  vec3 n = normalize(tNormal[0] * b.x + tNormal[1] * b.y + tNormal[2] * b.z);
  p += n * (heightAt(p) * AMOUNT);
  vWorldPosition = p;
  vNormal = n;
  vUv = tUv[0] * b.x + tUv[1] * b.y + tUv[2] * b.z;
  vColor = tColor[0] * b.x + tColor[1] * b.y + tColor[2] * b.z;
  gl_Position = snapToSubpixel(uProjection * uView * vec4(p, 1.0));
}
