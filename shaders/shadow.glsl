// Shadow maps (src/render/shadows.ts): how much of the shadowed light reaches a fragment.
// The depth pass drew the casters from the light into a depth texture; here each fragment,
// moved along its normal by about a texel (so a surface never shadows itself: no acne, and
// no bias large enough to lift a shadow off its caster), is compared with the 2×2 texels
// around it in one lookup, which the texture unit filters (hardware PCF: a smooth edge a
// texel wide). One lookup rather than a box of nearest ones: on a software rasteriser every
// receiving pixel pays for each, and a branch saves none of them. Texture units may weigh
// the four a rounding step apart, so two rasterisers' shades can differ on a shadow's edge,
// and only there.
#if SHADOWS
uniform highp sampler2DShadow uShadowMap;
float shadowVisibility = 1.0;

float computeShadow(vec3 P, vec3 geometricNormal) {
  vec4 s = uShadowMatrix * vec4(P + geometricNormal * uShadowParams.x, 1.0);
  vec3 c = s.xyz / s.w;
  // Outside the map, or beyond its far plane: lit.
  if (c.x <= 0.0 || c.x >= 1.0 || c.y <= 0.0 || c.y >= 1.0 || c.z >= 1.0) return 1.0;
  return texture(uShadowMap, vec3(c.xy, c.z - uShadowParams.z));
}

#if SHADOWS == 1
#define DIRECTIONAL_SHADOW(i) ((i) == 0 ? shadowVisibility : 1.0)
#else
#define SPOT_SHADOW(i) ((i) == 0 ? shadowVisibility : 1.0)
#endif
#endif
