// Per-frame data shared by every draw: camera and lights, in one std140 uniform block.
// The TS and C++ renderers fill it at the offsets documented in render/frame-uniforms.

#define MAX_LIGHTS 8
// How many lights of each kind the frame has; the core defines them per program.
#ifndef NUM_DIRECTIONAL
#define NUM_DIRECTIONAL 0
#endif
#ifndef NUM_POINT
#define NUM_POINT 0
#endif
#ifndef NUM_SPOT
#define NUM_SPOT 0
#endif

layout(std140) uniform Frame {
  mat4 uView;
  mat4 uProjection;
  vec4 uCameraPosition;          // xyz; w = 1 for orthographic projection
  vec4 uAmbient;                 // rgb = sum of ambient lights (ia); a = 1 to encode output as sRGB
  ivec4 uLightCount;             // directional, point, spot (as NUM_* in this program)
  vec4 uDirectional[MAX_LIGHTS * 2]; // unit direction of travel, colour * intensity
  vec4 uPoint[MAX_LIGHTS * 3];       // position, colour * intensity, attenuation (c, l, q)
  vec4 uSpot[MAX_LIGHTS * 5];        // position, unit direction, colour * intensity, attenuation, cone (cos inner, cos outer)
  vec4 uWireframe;               // rgb edge colour, a = edge width in pixels
  vec4 uViewport;                // width, height in pixels
  mat4 uShadowMatrix;            // world to the shadow map's texture coordinates and depth, 0..1 (shadow.glsl)
  vec4 uShadowParams;            // normal offset in world units, one texel in texture units, depth bias, unused
};

// Vertices land on a 1/16-pixel grid, the coarsest subpixel precision GL allows and the one
// SwiftShader uses. Rasterisers with finer grids then see the same triangles, so the same
// frame covers the same pixels, with the same interpolated values, on every device and in
// both of valo's cores. Points behind the eye are left to the clipper.
vec4 snapToSubpixel(vec4 clip) {
  if (clip.w <= 0.0) return clip;
  vec2 window = (clip.xy / clip.w * 0.5 + 0.5) * uViewport.xy;
  window = floor(window * 16.0 + 0.5) / 16.0;
  return vec4((window / uViewport.xy * 2.0 - 1.0) * clip.w, clip.zw);
}
