#include "modes.glsl"
#include "frame.glsl"
#include "lighting.glsl"

in vec3 aPosition;
in vec3 aNormal;
in vec2 aUv;
in vec4 aColor;
in vec3 aBarycentric;

#ifndef INSTANCED
#define INSTANCED 0
#endif
#if INSTANCED
// Repeated meshes are drawn in one call, each instance with its own matrices.
in mat4 aInstanceModel;
in mat3 aInstanceNormal;
#define MODEL_MATRIX aInstanceModel
#define NORMAL_MATRIX aInstanceNormal
#else
uniform mat4 uModel;
uniform mat3 uNormalMatrix;
#define MODEL_MATRIX uModel
#define NORMAL_MATRIX uNormalMatrix
#endif
uniform float uShininess;

out vec3 vWorldPosition;
out vec3 vNormal;
#if MESH_UVS
out vec2 vUv;
#endif
#if VERTEX_COLORS
out vec4 vColor;
#endif
// Only what the mode uses is interpolated: each varying costs every fragment.
#if WIREFRAME
out vec3 vBarycentric;
#endif
#if MODE == MODE_GOURAUD
out vec3 vDiffuseLight;
out vec3 vSpecularLight;
#endif

void main() {
  vec4 world = MODEL_MATRIX * vec4(aPosition, 1.0);
  vWorldPosition = world.xyz;
  vNormal = normalize(NORMAL_MATRIX * aNormal);
#if MESH_UVS
  vUv = aUv;
#endif
#if VERTEX_COLORS
  vColor = aColor;
#endif
#if WIREFRAME
  vBarycentric = aBarycentric;
#endif
#if MODE == MODE_GOURAUD
  // Gouraud: light at the vertices; the rasteriser interpolates the result.
  accumulateLights(world.xyz, vNormal, viewDirection(world.xyz), uShininess, vDiffuseLight, vSpecularLight);
#endif
  gl_Position = snapToSubpixel(uProjection * uView * world);
}
