// The twin's coverage pass for the parity suite (desktop GL only: gl_PrimitiveID needs a
// GLSL that WebGL2 lacks). Each pixel gets the draw and the triangle that cover it, so the
// suite can tell which pixels lie on a triangle edge. Links with the shared mesh.vert.
#include "modes.glsl"
#include "frame.glsl"

uniform int uDrawId;

out vec4 fragColor;

void main() {
  uint id = uint(uDrawId) * 1000003u + uint(gl_PrimitiveID) + 1u;
  fragColor = vec4(float(id & 255u), float((id >> 8) & 255u), float((id >> 16) & 255u), float((id >> 24) & 255u)) / 255.0;
}
