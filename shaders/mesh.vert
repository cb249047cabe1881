#include "modes.glsl"
#include "frame.glsl"
#include "lighting.glsl"

in vec3 aPosition;
in vec3 aNormal;
in vec2 aUv;
in vec4 aColor;
in vec3 aBarycentric;

uniform mat4 uModel;
uniform mat3 uNormalMatrix;
uniform float uShininess;

out vec3 vWorldPosition;
out vec3 vNormal;
out vec2 vUv;
out vec4 vColor;
// Only what the mode uses is interpolated: each varying costs every fragment.
#if WIREFRAME
out vec3 vBarycentric;
#endif
#if MODE == MODE_GOURAUD
out vec3 vDiffuseLight;
out vec3 vSpecularLight;
#endif

void main() {
  vec4 world = uModel * vec4(aPosition, 1.0);
  vWorldPosition = world.xyz;
  vNormal = normalize(uNormalMatrix * aNormal);
  vUv = aUv;
  vColor = aColor;
#if WIREFRAME
  vBarycentric = aBarycentric;
#endif
#if MODE == MODE_GOURAUD
  // Gouraud: light at the vertices; the rasteriser interpolates the result.
  accumulateLights(world.xyz, vNormal, viewDirection(world.xyz), uShininess, vDiffuseLight, vSpecularLight);
#endif
  gl_Position = uProjection * uView * world;
}
