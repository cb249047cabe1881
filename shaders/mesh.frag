#include "modes.glsl"
#include "frame.glsl"
#if LIGHT_VARYINGS
#if NUM_DIRECTIONAL > 0
flat in vec4 vDirectionalData[NUM_DIRECTIONAL * 2];
#define DIRECTIONAL_DATA(k) vDirectionalData[k]
#endif
#if NUM_POINT > 0
flat in vec4 vPointData[NUM_POINT * 3];
#define POINT_DATA(k) vPointData[k]
#endif
#if NUM_SPOT > 0
flat in vec4 vSpotData[NUM_SPOT * 5];
#define SPOT_DATA(k) vSpotData[k]
#endif
flat in vec4 vCameraData;
flat in vec4 vAmbientData;
#define CAMERA_DATA vCameraData
#define AMBIENT_DATA vAmbientData
#endif
#include "shadow.glsl"
#include "lighting.glsl"

in vec3 vWorldPosition;
in vec3 vNormal;
#if MESH_UVS
in vec2 vUv;
#else
const vec2 vUv = vec2(0.0);
#endif
#if VERTEX_COLORS
in vec4 vColor;
#else
const vec4 vColor = vec4(1.0);
#endif
#if WIREFRAME
in vec3 vBarycentric;
#endif
#if MODE == MODE_GOURAUD
in vec3 vDiffuseLight;
in vec3 vSpecularLight;
#endif

#if MATERIAL_VARYINGS
flat in vec4 vMaterialDiffuse;  // rgb diffuse, a opacity
flat in vec4 vMaterialSpecular; // rgb specular, a shininess
flat in vec3 vMaterialAmbient;
flat in vec3 vMaterialEmissive;
#else
uniform vec3 uAmbientColor;
uniform vec3 uDiffuseColor;
uniform vec3 uSpecularColor;
uniform vec3 uEmissiveColor;
uniform float uShininess;
uniform float uOpacity;
#define vMaterialDiffuse vec4(uDiffuseColor, uOpacity)
#define vMaterialSpecular vec4(uSpecularColor, uShininess)
#define vMaterialAmbient uAmbientColor
#define vMaterialEmissive uEmissiveColor
#endif

uniform sampler2D uDiffuseMap;
uniform sampler2D uNormalMap;
uniform sampler2D uSpecularMap;
uniform sampler2D uEmissiveMap;
uniform sampler2D uOpacityMap;
uniform sampler2D uBumpMap;

out vec4 fragColor;

// Images are stored top row first; UVs have v up, as in FBX and OpenGL.
// The mip level is computed here, by the GL specification's formula, rather than left to
// the texture unit: implementations approximate its log2 differently (SwiftShader's is
// piecewise linear), which alone put the two cores 2 apart on minified high-contrast maps.
// Anisotropic filtering needs the texture unit's own footprint, so it keeps texture().
#ifndef HARDWARE_LOD
#define HARDWARE_LOD 0
#endif
vec4 sampleMap(sampler2D map) {
  vec2 uv = vec2(vUv.x, 1.0 - vUv.y);
#if HARDWARE_LOD
  return texture(map, uv);
#else
  vec2 size = vec2(textureSize(map, 0));
  vec2 dx = dFdx(uv) * size;
  vec2 dy = dFdy(uv) * size;
  return textureLod(map, uv, 0.5 * log2(max(max(dot(dx, dx), dot(dy, dy)), 1e-12)));
#endif
}



// Tangent frame from screen-space derivatives, so normal maps need no tangent attribute.
vec3 perturbNormal(vec3 N, vec3 P) {
  vec3 dp1 = dFdx(P);
  vec3 dp2 = dFdy(P);
  vec2 duv1 = dFdx(vUv);
  vec2 duv2 = dFdy(vUv);
  vec3 dp2perp = cross(dp2, N);
  vec3 dp1perp = cross(N, dp1);
  vec3 T = dp2perp * duv1.x + dp1perp * duv2.x;
  vec3 B = dp2perp * duv1.y + dp1perp * duv2.y;
  vec3 m = sampleMap(uNormalMap).xyz * 2.0 - 1.0;  // before the branch: it takes derivatives
  float invmax = inversesqrt(max(dot(T, T), dot(B, B)));
  if (!(invmax < 1e30)) return N;
  return normalize(mat3(T * invmax, B * invmax, N) * m);
}

// Bump mapping without tangents (Mikkelsen, "Bump Mapping Unparametrized Surfaces on the GPU").
vec3 bumpNormal(vec3 N, vec3 P) {
  float h = sampleMap(uBumpMap).r;
  vec2 dh = vec2(dFdx(h), dFdy(h));
  vec3 dpx = dFdx(P);
  vec3 dpy = dFdy(P);
  vec3 r1 = cross(dpy, N);
  vec3 r2 = cross(N, dpx);
  float det = dot(dpx, r1);
  vec3 grad = sign(det) * (dh.x * r1 + dh.y * r2);
  vec3 bumped = abs(det) * N - grad;
  return dot(bumped, bumped) > 0.0 ? normalize(bumped) : N;
}

#if WIREFRAME
float edgeFactor() {
  vec3 d = fwidth(vBarycentric);
  vec3 a = smoothstep(vec3(0.0), d * uWireframe.a, vBarycentric);
  return 1.0 - min(min(a.x, a.y), a.z);
}
#endif

void main() {
  vec3 N = normalize(vNormal);
#if DOUBLE_SIDED
  if (!gl_FrontFacing) N = -N;
#endif
#if SHADOWS
  shadowVisibility = computeShadow(vWorldPosition, N);
#endif
#if SHADOW_CATCHER
  // Only the shadow: black, as opaque as the light it keeps off (where none falls, its
  // alpha of 0 leaves the pixel as it was; no discard, so depth tests may come first).
#if SHADOWS
  fragColor = vec4(0.0, 0.0, 0.0, (1.0 - shadowVisibility) * vMaterialDiffuse.a);
#else
  discard;
#endif
  return;
#endif
  // MAPS is defined per program (bits: 1 diffuse, 2 normal, 4 specular, 8 emissive,
  // 16 opacity, 32 bump), so materials without a map pay nothing for it.
  vec4 base = vMaterialDiffuse * vColor;
#if (MAPS & 1) != 0
  vec4 diffuseTexel = sampleMap(uDiffuseMap);
  base *= diffuseTexel;
#endif
#if (MAPS & 16) != 0
  base.a *= sampleMap(uOpacityMap).g;
#endif
  vec3 ks = vMaterialSpecular.rgb;
  float specularStrength = 1.0;
#if (MAPS & 4) != 0
#if MODE == MODE_THREE
  // three.js reads a specular map as a strength, from its red channel.
  specularStrength = sampleMap(uSpecularMap).r;
#else
  ks *= sampleMap(uSpecularMap).rgb;
#endif
#endif
  vec3 emissive = vMaterialEmissive;
#if (MAPS & 8) != 0
  emissive *= sampleMap(uEmissiveMap).rgb;
#endif
  // The diffuse map modulates the ambient term too, as fixed-function GL's MODULATE did: a
  // textured surface in shade is the texture in shade, not the map washed with flat grey.
  vec3 ka = vMaterialAmbient * vColor.rgb;
#if (MAPS & 1) != 0
  ka *= diffuseTexel.rgb;
#endif

  vec3 color;
#if MODE == MODE_PHONG || MODE == MODE_BLINN || MODE == MODE_THREE
#if (MAPS & 2) != 0
  N = perturbNormal(N, vWorldPosition);
#elif (MAPS & 32) != 0
  N = bumpNormal(N, vWorldPosition);
#endif
  vec3 diffuse;
  vec3 specular;
#if MODE == MODE_THREE
  threeSpecularColor = ks;
  accumulateLights(vWorldPosition, N, viewDirection(vWorldPosition), vMaterialSpecular.a, diffuse, specular);
  color = combineThree(base.rgb, specularStrength, emissive, diffuse, specular);
#else
  accumulateLights(vWorldPosition, N, viewDirection(vWorldPosition), vMaterialSpecular.a, diffuse, specular);
  color = combineLighting(ka, base.rgb, ks, emissive, diffuse, specular);
#endif
#elif MODE == MODE_GOURAUD
  color = combineLighting(ka, base.rgb, ks, emissive, vDiffuseLight, vSpecularLight);
#elif MODE == MODE_UNLIT
  color = clamp(base.rgb + emissive, 0.0, 1.0);
#elif MODE == MODE_NORMALS
  color = N * 0.5 + 0.5;
  base.a = 1.0;
#else
  float check = mod(floor(vUv.x * 8.0) + floor(vUv.y * 8.0), 2.0);
  color = mix(vec3(0.18), vec3(0.92), check) * vec3(0.55 + 0.45 * fract(vUv), 1.0);
  base.a = 1.0;
#endif
  // The normal and UV views show their values as they are.
#if SRGB_OUTPUT && MODE != MODE_NORMALS && MODE != MODE_UV
  color = linearToSrgb(color);
#endif
#if WIREFRAME
  color = mix(color, uWireframe.rgb, edgeFactor());
#endif
  fragColor = vec4(color, base.a);
}
