// The thesis's illumination model, per light:
//   I = ka·ia + kd·(L·N)·id + ks·(R·V)^α·is
// with dot products clamped at 0 and the sum clamped to [0, 1]. BLINN swaps (R·V) for
// Blinn's half-vector term (N·H). The diffuse and specular sums are returned apart so
// Gouraud can interpolate them and still apply texture maps per fragment.
//
// THREE is three.js's MeshPhongMaterial (its lights_phong_pars_fragment and BRDF_BlinnPhong):
//   I = kd·ia + kd·(L·N)·id + F(ks, V·H)·¼·(α/2 + 1)·(N·H)^α·(L·N)·is
// F is Schlick's Fresnel in three.js's spherical-Gaussian form. three.js divides its
// Lambert and Blinn-Phong terms by π and takes lights in physical units; valo's lights are
// its units times π (the FBX bridge divides FBXLoader's intensities by π), so π is gone here.

#if MODE == MODE_THREE
// ks, for the Fresnel term inside each light's specular; mesh.frag sets it first.
vec3 threeSpecularColor = vec3(0.0);
#endif

float specularTerm(vec3 N, vec3 L, vec3 V, float shininess) {
  if (dot(N, L) <= 0.0) return 0.0;
#if MODE == MODE_BLINN
  vec3 H = normalize(L + V);
  return pow(max(dot(N, H), 0.0), shininess);
#else
  vec3 R = reflect(-L, N);
  return pow(max(dot(R, V), 0.0), shininess);
#endif
}

void addLight(vec3 N, vec3 L, vec3 V, vec3 color, float shininess, inout vec3 diffuse, inout vec3 specular) {
#if MODE == MODE_THREE
  vec3 irradiance = max(dot(N, L), 0.0) * color;
  diffuse += irradiance;
  vec3 H = normalize(L + V);
  float dotVH = max(dot(V, H), 0.0);
  float fresnel = exp2((-5.55473 * dotVH - 6.98316) * dotVH);
  vec3 F = threeSpecularColor * (1.0 - fresnel) + fresnel;
  // three.js clamps the shininess at 1e-4, so 0 (Cheetah3D writes it) is a broad lobe.
  float a = max(shininess, 1e-4);
  specular += irradiance * F * (0.25 * (a * 0.5 + 1.0) * pow(max(dot(N, H), 0.0), a));
#else
  diffuse += max(dot(N, L), 0.0) * color;
  specular += specularTerm(N, L, V, shininess) * color;
#endif
}

float attenuation(vec4 att, float d) {
  return 1.0 / max(att.x + att.y * d + att.z * d * d, 1e-6);
}

// Each light's values come in as arguments, read by the *_LIGHT(i) macros at the call with
// constant indices.
void directionalLight(vec3 direction, vec3 color, vec3 N, vec3 V, float shininess, inout vec3 diffuse, inout vec3 specular) {
  // The core stores unit directions.
  addLight(N, -direction, V, color, shininess, diffuse, specular);
}

void pointLight(vec3 position, vec3 color, vec4 att, vec3 P, vec3 N, vec3 V, float shininess, inout vec3 diffuse, inout vec3 specular) {
  vec3 toLight = position - P;
  float d = length(toLight);
  addLight(N, toLight / max(d, 1e-6), V, color * attenuation(att, d), shininess, diffuse, specular);
}

void spotLight(vec3 position, vec3 direction, vec3 color, vec4 att, vec4 cone, vec3 P, vec3 N, vec3 V, float shininess, inout vec3 diffuse, inout vec3 specular) {
  vec3 toLight = position - P;
  float d = length(toLight);
  vec3 L = toLight / max(d, 1e-6);
  float spot = smoothstep(cone.y, cone.x, dot(-L, direction));
  addLight(N, L, V, color * attenuation(att, d) * spot, shininess, diffuse, specular);
}

// Where the lights, the eye and the ambient light are read: the Frame block, or flat copies
// of it that mesh.vert made (LIGHT_VARYINGS, defined by mesh.frag).
#ifndef DIRECTIONAL_DATA
#define DIRECTIONAL_DATA(k) uDirectional[k]
#endif
#ifndef POINT_DATA
#define POINT_DATA(k) uPoint[k]
#endif
#ifndef SPOT_DATA
#define SPOT_DATA(k) uSpot[k]
#endif
#ifndef CAMERA_DATA
#define CAMERA_DATA uCameraPosition
#endif
#ifndef AMBIENT_DATA
#define AMBIENT_DATA uAmbient
#endif

// The light a shadow map darkens (shadow.glsl defines these per fragment); 1 elsewhere.
#ifndef DIRECTIONAL_SHADOW
#define DIRECTIONAL_SHADOW(i) 1.0
#endif
#ifndef SPOT_SHADOW
#define SPOT_SHADOW(i) 1.0
#endif

#define DIRECTIONAL_LIGHT(i) directionalLight(DIRECTIONAL_DATA((i) * 2).xyz, DIRECTIONAL_DATA((i) * 2 + 1).rgb * DIRECTIONAL_SHADOW(i), N, V, shininess, diffuse, specular)
#define POINT_LIGHT(i) pointLight(POINT_DATA((i) * 3).xyz, POINT_DATA((i) * 3 + 1).rgb, POINT_DATA((i) * 3 + 2), P, N, V, shininess, diffuse, specular)
#define SPOT_LIGHT(i) spotLight(SPOT_DATA((i) * 5).xyz, SPOT_DATA((i) * 5 + 1).xyz, SPOT_DATA((i) * 5 + 2).rgb * SPOT_SHADOW(i), SPOT_DATA((i) * 5 + 3), SPOT_DATA((i) * 5 + 4), P, N, V, shininess, diffuse, specular)

// P world position, N unit world normal, V unit vector towards the eye.
void accumulateLights(vec3 P, vec3 N, vec3 V, float shininess, out vec3 diffuse, out vec3 specular) {
  diffuse = vec3(0.0);
  specular = vec3(0.0);
  // The core compiles one program per light count (NUM_*), and each light is its own call
  // with constant indices rather than a loop: Chromium's SwiftShader JIT neither unrolls
  // loops nor folds their indices into the uniform block's offsets, and such loops cost as
  // much as the lighting itself (the default scene at 1280×720: 12.6 ms a frame, 7.1 ms
  // unrolled). Software rasterisers pay for every instruction of every lane.
#if NUM_DIRECTIONAL > 0
  DIRECTIONAL_LIGHT(0);
#endif
#if NUM_DIRECTIONAL > 1
  DIRECTIONAL_LIGHT(1);
#endif
#if NUM_DIRECTIONAL > 2
  DIRECTIONAL_LIGHT(2);
#endif
#if NUM_DIRECTIONAL > 3
  DIRECTIONAL_LIGHT(3);
#endif
#if NUM_DIRECTIONAL > 4
  DIRECTIONAL_LIGHT(4);
#endif
#if NUM_DIRECTIONAL > 5
  DIRECTIONAL_LIGHT(5);
#endif
#if NUM_DIRECTIONAL > 6
  DIRECTIONAL_LIGHT(6);
#endif
#if NUM_DIRECTIONAL > 7
  DIRECTIONAL_LIGHT(7);
#endif
#if NUM_POINT > 0
  POINT_LIGHT(0);
#endif
#if NUM_POINT > 1
  POINT_LIGHT(1);
#endif
#if NUM_POINT > 2
  POINT_LIGHT(2);
#endif
#if NUM_POINT > 3
  POINT_LIGHT(3);
#endif
#if NUM_POINT > 4
  POINT_LIGHT(4);
#endif
#if NUM_POINT > 5
  POINT_LIGHT(5);
#endif
#if NUM_POINT > 6
  POINT_LIGHT(6);
#endif
#if NUM_POINT > 7
  POINT_LIGHT(7);
#endif
#if NUM_SPOT > 0
  SPOT_LIGHT(0);
#endif
#if NUM_SPOT > 1
  SPOT_LIGHT(1);
#endif
#if NUM_SPOT > 2
  SPOT_LIGHT(2);
#endif
#if NUM_SPOT > 3
  SPOT_LIGHT(3);
#endif
#if NUM_SPOT > 4
  SPOT_LIGHT(4);
#endif
#if NUM_SPOT > 5
  SPOT_LIGHT(5);
#endif
#if NUM_SPOT > 6
  SPOT_LIGHT(6);
#endif
#if NUM_SPOT > 7
  SPOT_LIGHT(7);
#endif
}

vec3 viewDirection(vec3 P) {
#if ORTHOGRAPHIC
  // Orthographic cameras look along one direction everywhere.
  return normalize(-vec3(uView[0][2], uView[1][2], uView[2][2]));
#else
  return normalize(CAMERA_DATA.xyz - P);
#endif
}

vec3 combineLighting(vec3 ka, vec3 kd, vec3 ks, vec3 emissive, vec3 diffuse, vec3 specular) {
  return clamp(ka * AMBIENT_DATA.rgb + kd * diffuse + ks * specular + emissive, 0.0, 1.0);
}

// THREE's sum: the ambient light lights the textured diffuse as the key lights do, and the
// specular sum already holds ks (Fresnel); `strength` is the specular map's red channel.
vec3 combineThree(vec3 kd, float strength, vec3 emissive, vec3 diffuse, vec3 specular) {
  return clamp(kd * (AMBIENT_DATA.rgb + diffuse) + specular * strength + emissive, 0.0, 1.0);
}

// The sRGB transfer function, for frames that encode their output. Above the linear toe,
// 1.055·c^(1/2.4) − 0.055 is a minimax polynomial of degree 5 in c^(1/4) over
// [0.0031308, 1], at most 0.002/255 from the exact curve (tests/unit/srgb.test.ts), so an
// 8-bit frame moves by 1 only where the exact value lies that close to a rounding step.
// pow() is exp2(log2()), long polynomials on software rasterisers, three times a fragment:
// a full 1280×720 frame spent 5.3 ms in it on SwiftShader, and 2.3 ms in this.
vec3 linearToSrgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  vec3 q = sqrt(sqrt(c));
  vec3 curve = ((((-0.0681473941 * q + 0.2895324) * q - 0.577481194) * q + 1.25540324) * q + 0.162026619) * q - 0.0613402544;
  return mix(c * 12.92, curve, step(vec3(0.0031308), c));
}
