// Shadow maps (src/render/shadows.ts): how much of the shadowed light reaches a fragment.
// The depth pass drew the casters from the light into a depth texture; here each fragment,
// moved along its normal by about a texel (so a surface never shadows itself: no acne, and
// no bias large enough to lift a shadow off its caster), is compared with the nearest depth
// at the 2×2 texels around it and the results averaged (PCF): five shades across a shadow's
// edge. Four lookups, not a 3×3 box's nine: on a software rasteriser every receiving pixel
// pays for each, and a branch saves none of them. The comparisons are nearest-texel and the
// filter is this code's, so every rasteriser gives the same shades.
#if SHADOWS
uniform highp sampler2DShadow uShadowMap;
float shadowVisibility = 1.0;

float shadowTap(vec2 uv, float depth) {
  return texture(uShadowMap, vec3(uv, depth));
}

float computeShadow(vec3 P, vec3 geometricNormal) {
  vec4 s = uShadowMatrix * vec4(P + geometricNormal * uShadowParams.x, 1.0);
  vec3 c = s.xyz / s.w;
  // Outside the map, or beyond its far plane: lit.
  if (c.x <= 0.0 || c.x >= 1.0 || c.y <= 0.0 || c.y >= 1.0 || c.z >= 1.0) return 1.0;
  float d = c.z - uShadowParams.z;
  float h = uShadowParams.y * 0.5;
  // Written out: SwiftShader neither unrolls loops nor folds their offsets.
  return (shadowTap(c.xy + vec2(-h, -h), d) + shadowTap(c.xy + vec2(h, -h), d) + shadowTap(c.xy + vec2(-h, h), d)
    + shadowTap(c.xy + vec2(h, h), d)) * 0.25;
}

#if SHADOWS == 1
#define DIRECTIONAL_SHADOW(i) ((i) == 0 ? shadowVisibility : 1.0)
#else
#define SPOT_SHADOW(i) ((i) == 0 ? shadowVisibility : 1.0)
#endif
#endif
