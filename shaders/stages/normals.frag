// The normal visualiser's fragments: the surface lit, the normals in their own colour.
#include "stage-shading.glsl"

in vec3 vWorldPosition;
in vec3 vNormal;
in vec2 vUv;
in vec4 vColor;
in float vMarker;

out vec4 fragColor;

void main() {
  if (vMarker > 0.5) {
    fragColor = vec4(vColor.rgb, 1.0);
    return;
  }
  vec3 N = normalize(vNormal);
  if (!gl_FrontFacing) N = -N;
  fragColor = shadeSurface(vWorldPosition, N, vUv, vColor);
}
