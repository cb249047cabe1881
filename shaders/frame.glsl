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
  vec4 uDirectional[MAX_LIGHTS * 2]; // direction of travel, colour * intensity
  vec4 uPoint[MAX_LIGHTS * 3];       // position, colour * intensity, attenuation (c, l, q)
  vec4 uSpot[MAX_LIGHTS * 5];        // position, direction, colour * intensity, attenuation, cone (cos inner, cos outer)
  vec4 uWireframe;               // rgb edge colour, a = edge width in pixels
  vec4 uViewport;                // width, height in pixels
};
