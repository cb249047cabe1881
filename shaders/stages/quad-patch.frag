// The quad patch's fragments: the surface lit, its 6 × 6 grid of cells in a checker.
#include "stage-shading.glsl"

in vec3 vWorldPosition;
in vec3 vNormal;
in vec2 vUv;
in vec4 vColor;
in vec2 vDomain;

out vec4 fragColor;

void main() {
  vec3 N = normalize(vNormal);
  if (!gl_FrontFacing) N = -N;
  vec4 c = shadeSurface(vWorldPosition, N, vUv, vColor);
  vec2 cell = floor(clamp(vDomain, 0.0, 0.999) * 6.0);
  float dark = mod(cell.x + cell.y, 2.0);
  fragColor = vec4(c.rgb * (1.0 - 0.45 * dark), c.a);
}
