#include "modes.glsl"
#include "frame.glsl"
#include "lighting.glsl"

#ifndef INSTANCED
#define INSTANCED 0
#endif
#if INSTANCED == 2
// Repeated meshes merged into one index buffer, for rasterisers on the CPU
// (src/render/merging.ts): each index is copy × uMergedVertexCount + vertex, and both the
// vertex and the copy's matrices come from float textures, in rows of 1024 texels.
uniform highp sampler2D uMergedVertices;
uniform highp sampler2D uMergedInstances;
uniform int uMergedVertexCount;
vec3 aPosition;
vec3 aNormal;
vec2 aUv;
vec4 aColor = vec4(1.0);
vec3 aBarycentric = vec3(0.0);
mat4 mergedModel;
mat3 mergedNormal;
vec4 mergedTexel(sampler2D data, int i) {
  return texelFetch(data, ivec2(i & 1023, i >> 10), 0);
}
void fetchMerged() {
  int copy = gl_VertexID / uMergedVertexCount;
  int v = gl_VertexID - copy * uMergedVertexCount;
  vec4 a = mergedTexel(uMergedVertices, 2 * v);
  vec4 b = mergedTexel(uMergedVertices, 2 * v + 1);
  aPosition = a.xyz;
  aNormal = b.xyz;
  aUv = vec2(a.w, b.w);
  int m = 8 * copy;
  mergedModel = mat4(mergedTexel(uMergedInstances, m), mergedTexel(uMergedInstances, m + 1), mergedTexel(uMergedInstances, m + 2), mergedTexel(uMergedInstances, m + 3));
  mergedNormal = mat3(mergedTexel(uMergedInstances, m + 4).xyz, mergedTexel(uMergedInstances, m + 5).xyz, mergedTexel(uMergedInstances, m + 6).xyz);
}
#define MODEL_MATRIX mergedModel
#define NORMAL_MATRIX mergedNormal
#else
in vec3 aPosition;
in vec3 aNormal;
in vec2 aUv;
in vec4 aColor;
in vec3 aBarycentric;
#endif

#ifndef SKINNED
#define SKINNED 0
#endif
#if SKINNED
// Skinning as src/scene/deform.ts does it on the CPU: each vertex moves by its (up to) four
// bones, weighted and normalised. SKINNED 1 blends their matrices (geometry space to the mesh
// node's, for this frame), each four texels of a float texture in rows of 1024. SKINNED 2
// blends them as dual quaternions, each bone five texels: the rotation, the dual part, then
// the 3x3 that the rotation leaves (scale), column by column.
in uvec4 aSkinIndex;
in vec4 aSkinWeight;
uniform highp sampler2D uBones;
vec4 boneTexel(int i) {
  return texelFetch(uBones, ivec2(i & 1023, i >> 10), 0);
}
mat4 boneMatrix(uint bone) {
  int t = int(bone) * 4;
  return mat4(texelFetch(uBones, ivec2(t & 1023, t >> 10), 0), texelFetch(uBones, ivec2((t + 1) & 1023, (t + 1) >> 10), 0),
    texelFetch(uBones, ivec2((t + 2) & 1023, (t + 2) >> 10), 0), texelFetch(uBones, ivec2((t + 3) & 1023, (t + 3) >> 10), 0));
}
#endif

#ifndef MORPHED
#define MORPHED 0
#endif
#if MORPHED
// Blend shapes, sparse: texel v (v = the vertex's index) holds where its entries start and
// how many there are; each entry is two texels, the target and its position offset, then
// its normal offset. uMorphWeights holds each target's weight change from the base's.
uniform highp sampler2D uMorphs;
uniform vec4 uMorphWeights[64];
vec4 morphTexel(int i) {
  return texelFetch(uMorphs, ivec2(i & 1023, i >> 10), 0);
}
#endif

#if INSTANCED == 1
// Repeated meshes are drawn in one call, each instance with its own matrices.
in mat4 aInstanceModel;
in mat3 aInstanceNormal;
#define MODEL_MATRIX aInstanceModel
#define NORMAL_MATRIX aInstanceNormal
#elif INSTANCED == 0
uniform mat4 uModel;
uniform mat3 uNormalMatrix;
#define MODEL_MATRIX uModel
#define NORMAL_MATRIX uNormalMatrix
#endif
uniform vec3 uAmbientColor;
uniform vec3 uDiffuseColor;
uniform vec3 uSpecularColor;
uniform vec3 uEmissiveColor;
uniform float uShininess;
uniform float uOpacity;

out vec3 vWorldPosition;
out vec3 vNormal;
#if MESH_UVS
out vec2 vUv;
#endif
#if VERTEX_COLORS
out vec4 vColor;
#endif
// Only what the mode uses is interpolated: each smooth varying costs every fragment.
#if WIREFRAME
out vec3 vBarycentric;
#endif
#if MODE == MODE_GOURAUD
out vec3 vDiffuseLight;
out vec3 vSpecularLight;
#endif
#if LIGHT_VARYINGS
#if NUM_DIRECTIONAL > 0
flat out vec4 vDirectionalData[NUM_DIRECTIONAL * 2];
#endif
#if NUM_POINT > 0
flat out vec4 vPointData[NUM_POINT * 3];
#endif
#if NUM_SPOT > 0
flat out vec4 vSpotData[NUM_SPOT * 5];
#endif
flat out vec4 vCameraData;
flat out vec4 vAmbientData;

// The Frame block's values mesh.frag reads, as they are (the counts modes.glsl allows).
void copyFrameLights() {
#if NUM_DIRECTIONAL > 0
  vDirectionalData[0] = uDirectional[0];
  vDirectionalData[1] = uDirectional[1];
#endif
#if NUM_DIRECTIONAL > 1
  vDirectionalData[2] = uDirectional[2];
  vDirectionalData[3] = uDirectional[3];
#endif
#if NUM_POINT > 0
  vPointData[0] = uPoint[0];
  vPointData[1] = uPoint[1];
  vPointData[2] = uPoint[2];
#endif
#if NUM_POINT > 1
  vPointData[3] = uPoint[3];
  vPointData[4] = uPoint[4];
  vPointData[5] = uPoint[5];
#endif
#if NUM_SPOT > 0
  vSpotData[0] = uSpot[0];
  vSpotData[1] = uSpot[1];
  vSpotData[2] = uSpot[2];
  vSpotData[3] = uSpot[3];
  vSpotData[4] = uSpot[4];
#endif
  vCameraData = uCameraPosition;
  vAmbientData = uAmbient;
}
#endif
#if MATERIAL_VARYINGS
flat out vec4 vMaterialDiffuse;  // rgb diffuse, a opacity
flat out vec4 vMaterialSpecular; // rgb specular, a shininess
flat out vec3 vMaterialAmbient;
flat out vec3 vMaterialEmissive;
#endif

void main() {
#if INSTANCED == 2
  fetchMerged();
#endif
  vec3 position = aPosition;
  vec3 normal = aNormal;
#if MORPHED
  vec4 morphHead = morphTexel(gl_VertexID);
  int morphFirst = int(morphHead.x);
  for (int k = 0; k < int(morphHead.y); k++) {
    vec4 a = morphTexel(morphFirst + k * 2);
    int t = int(a.x);
    float w = uMorphWeights[t >> 2][t & 3];
    position += w * a.yzw;
    normal += w * morphTexel(morphFirst + k * 2 + 1).xyz;
  }
#endif
#if SKINNED == 1
  float total = aSkinWeight.x + aSkinWeight.y + aSkinWeight.z + aSkinWeight.w;
  if (total > 0.0) {
    mat4 skin = (aSkinWeight.x * boneMatrix(aSkinIndex.x) + aSkinWeight.y * boneMatrix(aSkinIndex.y) +
      aSkinWeight.z * boneMatrix(aSkinIndex.z) + aSkinWeight.w * boneMatrix(aSkinIndex.w)) / total;
    position = (skin * vec4(position, 1.0)).xyz;
    // Normals by the inverse transpose, as the cofactors give it up to the determinant's sign.
    mat3 m = mat3(skin);
    mat3 cofactor = mat3(cross(m[1], m[2]), cross(m[2], m[0]), cross(m[0], m[1]));
    normal = cofactor * normal * sign(dot(m[0], cofactor[0]));
  }
#elif SKINNED == 2
  float total = 0.0;
  vec4 real = vec4(0.0), dual = vec4(0.0);
  mat3 rest = mat3(0.0);
  for (int k = 0; k < 4; k++) {
    float w = aSkinWeight[k];
    if (!(w > 0.0)) continue;
    int t = int(aSkinIndex[k]) * 5;
    vec4 r = boneTexel(t), a = boneTexel(t + 2), b = boneTexel(t + 3), c = boneTexel(t + 4);
    total += w;
    // Each rotation in the same hemisphere as the blend so far.
    float s = dot(real, r) < 0.0 ? -w : w;
    real += s * r;
    dual += s * boneTexel(t + 1);
    rest += w * mat3(a.xyz, vec3(a.w, b.xy), vec3(b.zw, c.x));
  }
  if (total > 0.0) {
    float len = length(real);
    vec4 q = real / len, d = dual / len;
    vec3 translation = 2.0 * (q.w * d.xyz - d.w * q.xyz + cross(q.xyz, d.xyz));
    vec3 x2 = q.xyz * 2.0;
    mat3 rotation = mat3(1.0 - q.y * x2.y - q.z * x2.z, q.x * x2.y + q.w * x2.z, q.x * x2.z - q.w * x2.y,
      q.x * x2.y - q.w * x2.z, 1.0 - q.x * x2.x - q.z * x2.z, q.y * x2.z + q.w * x2.x,
      q.x * x2.z + q.w * x2.y, q.y * x2.z - q.w * x2.x, 1.0 - q.x * x2.x - q.y * x2.y);
    mat3 m = rotation * (rest / total);
    position = m * position + translation;
    mat3 cofactor = mat3(cross(m[1], m[2]), cross(m[2], m[0]), cross(m[0], m[1]));
    normal = cofactor * normal * sign(dot(m[0], cofactor[0]));
  }
#endif
  vec4 world = MODEL_MATRIX * vec4(position, 1.0);
  vWorldPosition = world.xyz;
  vNormal = normalize(NORMAL_MATRIX * normal);
#if MESH_UVS
  vUv = aUv;
#endif
#if VERTEX_COLORS
  vColor = aColor;
#endif
#if WIREFRAME
  vBarycentric = aBarycentric;
#endif
#if LIGHT_VARYINGS
  copyFrameLights();
#endif
#if MATERIAL_VARYINGS
  vMaterialDiffuse = vec4(uDiffuseColor, uOpacity);
  vMaterialSpecular = vec4(uSpecularColor, uShininess);
  vMaterialAmbient = uAmbientColor;
  vMaterialEmissive = uEmissiveColor;
#endif
#if MODE == MODE_GOURAUD
  // Gouraud: light at the vertices; the rasteriser interpolates the result.
  accumulateLights(world.xyz, vNormal, viewDirection(world.xyz), uShininess, vDiffuseLight, vSpecularLight);
#endif
  gl_Position = snapToSubpixel(uProjection * uView * world);
}
