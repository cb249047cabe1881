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

// P world position, N unit world normal, V unit vector towards the eye.
void accumulateLights(vec3 P, vec3 N, vec3 V, float shininess, out vec3 diffuse, out vec3 specular) {
  diffuse = vec3(0.0);
  specular = vec3(0.0);
  // The core compiles one program per light count (NUM_*), so these loops have fixed
  // bounds; software rasterisers in particular pay for every iteration of every lane.
  for (int i = 0; i < NUM_DIRECTIONAL; i++) {
    addLight(N, -normalize(uDirectional[i * 2].xyz), V, uDirectional[i * 2 + 1].rgb, shininess, diffuse, specular);
  }
  for (int i = 0; i < NUM_POINT; i++) {
    vec3 toLight = uPoint[i * 3].xyz - P;
    float d = length(toLight);
    vec3 color = uPoint[i * 3 + 1].rgb * attenuation(uPoint[i * 3 + 2], d);
    addLight(N, toLight / max(d, 1e-6), V, color, shininess, diffuse, specular);
  }
  for (int i = 0; i < NUM_SPOT; i++) {
    vec3 toLight = uSpot[i * 5].xyz - P;
    float d = length(toLight);
    vec3 L = toLight / max(d, 1e-6);
    vec4 cone = uSpot[i * 5 + 4];
    float spot = smoothstep(cone.y, cone.x, dot(-L, normalize(uSpot[i * 5 + 1].xyz)));
    vec3 color = uSpot[i * 5 + 2].rgb * attenuation(uSpot[i * 5 + 3], d) * spot;
    addLight(N, L, V, color, shininess, diffuse, specular);
  }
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
