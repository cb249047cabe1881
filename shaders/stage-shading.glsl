// Surface shading for the example stages' own fragment shaders (shaders/stages/): the
// material's colours and diffuse map, lit per fragment as mesh.frag lights Phong and
// Blinn-Phong, and encoded as the frame asks.
#include "modes.glsl"
#include "frame.glsl"
#include "lighting.glsl"

#ifndef MAPS
#define MAPS 0
#endif

uniform vec3 uAmbientColor;
uniform vec3 uDiffuseColor;
uniform vec3 uSpecularColor;
uniform vec3 uEmissiveColor;
uniform float uShininess;
uniform float uOpacity;
uniform sampler2D uDiffuseMap;

vec4 shadeSurface(vec3 P, vec3 N, vec2 uv, vec4 color) {
  vec4 base = vec4(uDiffuseColor, uOpacity) * color;
#if (MAPS & 1) != 0
  // The mip level by GL's formula, as mesh.frag picks it.
  vec2 st = vec2(uv.x, 1.0 - uv.y);
  vec2 size = vec2(textureSize(uDiffuseMap, 0));
  vec2 dx = dFdx(st) * size;
  vec2 dy = dFdy(st) * size;
  base *= textureLod(uDiffuseMap, st, 0.5 * log2(max(max(dot(dx, dx), dot(dy, dy)), 1e-12)));
#endif
  vec3 diffuse;
  vec3 specular;
#if MODE == MODE_THREE
  threeSpecularColor = uSpecularColor;
  accumulateLights(P, N, viewDirection(P), uShininess, diffuse, specular);
  vec3 c = combineThree(base.rgb, 1.0, uEmissiveColor, diffuse, specular);
#else
  accumulateLights(P, N, viewDirection(P), max(uShininess, 1e-3), diffuse, specular);
  vec3 c = combineLighting(uAmbientColor * color.rgb, base.rgb, uSpecularColor, uEmissiveColor, diffuse, specular);
#endif
  return vec4(SRGB_OUTPUT != 0 ? linearToSrgb(c) : c, base.a);
}
