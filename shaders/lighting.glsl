// The thesis's illumination model, per light:
//   I = ka·ia + kd·(L·N)·id + ks·(R·V)^α·is
// with dot products clamped at 0 and the sum clamped to [0, 1]. BLINN swaps (R·V) for
// Blinn's half-vector term (N·H). The diffuse and specular sums are returned apart so
// Gouraud can interpolate them and still apply texture maps per fragment.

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
  diffuse += max(dot(N, L), 0.0) * color;
  specular += specularTerm(N, L, V, shininess) * color;
}

float attenuation(vec4 att, float d) {
  return 1.0 / max(att.x + att.y * d + att.z * d * d, 1e-6);
}

void directionalLight(int i, vec3 N, vec3 V, float shininess, inout vec3 diffuse, inout vec3 specular) {
  addLight(N, -normalize(uDirectional[i * 2].xyz), V, uDirectional[i * 2 + 1].rgb, shininess, diffuse, specular);
}

void pointLight(int i, vec3 P, vec3 N, vec3 V, float shininess, inout vec3 diffuse, inout vec3 specular) {
  vec3 toLight = uPoint[i * 3].xyz - P;
  float d = length(toLight);
  vec3 color = uPoint[i * 3 + 1].rgb * attenuation(uPoint[i * 3 + 2], d);
  addLight(N, toLight / max(d, 1e-6), V, color, shininess, diffuse, specular);
}

void spotLight(int i, vec3 P, vec3 N, vec3 V, float shininess, inout vec3 diffuse, inout vec3 specular) {
  vec3 toLight = uSpot[i * 5].xyz - P;
  float d = length(toLight);
  vec3 L = toLight / max(d, 1e-6);
  vec4 cone = uSpot[i * 5 + 4];
  float spot = smoothstep(cone.y, cone.x, dot(-L, normalize(uSpot[i * 5 + 1].xyz)));
  vec3 color = uSpot[i * 5 + 2].rgb * attenuation(uSpot[i * 5 + 3], d) * spot;
  addLight(N, L, V, color, shininess, diffuse, specular);
}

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
  directionalLight(0, N, V, shininess, diffuse, specular);
#endif
#if NUM_DIRECTIONAL > 1
  directionalLight(1, N, V, shininess, diffuse, specular);
#endif
#if NUM_DIRECTIONAL > 2
  directionalLight(2, N, V, shininess, diffuse, specular);
#endif
#if NUM_DIRECTIONAL > 3
  directionalLight(3, N, V, shininess, diffuse, specular);
#endif
#if NUM_DIRECTIONAL > 4
  directionalLight(4, N, V, shininess, diffuse, specular);
#endif
#if NUM_DIRECTIONAL > 5
  directionalLight(5, N, V, shininess, diffuse, specular);
#endif
#if NUM_DIRECTIONAL > 6
  directionalLight(6, N, V, shininess, diffuse, specular);
#endif
#if NUM_DIRECTIONAL > 7
  directionalLight(7, N, V, shininess, diffuse, specular);
#endif
#if NUM_POINT > 0
  pointLight(0, P, N, V, shininess, diffuse, specular);
#endif
#if NUM_POINT > 1
  pointLight(1, P, N, V, shininess, diffuse, specular);
#endif
#if NUM_POINT > 2
  pointLight(2, P, N, V, shininess, diffuse, specular);
#endif
#if NUM_POINT > 3
  pointLight(3, P, N, V, shininess, diffuse, specular);
#endif
#if NUM_POINT > 4
  pointLight(4, P, N, V, shininess, diffuse, specular);
#endif
#if NUM_POINT > 5
  pointLight(5, P, N, V, shininess, diffuse, specular);
#endif
#if NUM_POINT > 6
  pointLight(6, P, N, V, shininess, diffuse, specular);
#endif
#if NUM_POINT > 7
  pointLight(7, P, N, V, shininess, diffuse, specular);
#endif
#if NUM_SPOT > 0
  spotLight(0, P, N, V, shininess, diffuse, specular);
#endif
#if NUM_SPOT > 1
  spotLight(1, P, N, V, shininess, diffuse, specular);
#endif
#if NUM_SPOT > 2
  spotLight(2, P, N, V, shininess, diffuse, specular);
#endif
#if NUM_SPOT > 3
  spotLight(3, P, N, V, shininess, diffuse, specular);
#endif
#if NUM_SPOT > 4
  spotLight(4, P, N, V, shininess, diffuse, specular);
#endif
#if NUM_SPOT > 5
  spotLight(5, P, N, V, shininess, diffuse, specular);
#endif
#if NUM_SPOT > 6
  spotLight(6, P, N, V, shininess, diffuse, specular);
#endif
#if NUM_SPOT > 7
  spotLight(7, P, N, V, shininess, diffuse, specular);
#endif
}

vec3 viewDirection(vec3 P) {
  // Orthographic cameras look along one direction everywhere.
  if (uCameraPosition.w > 0.5) return normalize(-vec3(uView[0][2], uView[1][2], uView[2][2]));
  return normalize(uCameraPosition.xyz - P);
}

vec3 combineLighting(vec3 ka, vec3 kd, vec3 ks, vec3 emissive, vec3 diffuse, vec3 specular) {
  return clamp(ka * uAmbient.rgb + kd * diffuse + ks * specular + emissive, 0.0, 1.0);
}

// The sRGB transfer function, for frames that encode their output.
vec3 linearToSrgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}
