// The vertex stage of the example geometry sets: world-space values under names of
// their own, since a geometry shader's outputs (vWorldPosition, … as mesh.frag reads
// them) cannot share names with its inputs.
#include "frame.glsl"

in vec3 aPosition;
in vec3 aNormal;
in vec2 aUv;
in vec4 aColor;

uniform mat4 uModel;
uniform mat3 uNormalMatrix;

out vec3 gsPosition;
out vec3 gsNormal;
out vec2 gsUv;
out vec4 gsColor;

void main() {
  vec4 world = uModel * vec4(aPosition, 1.0);
  gsPosition = world.xyz;
  gsNormal = normalize(uNormalMatrix * aNormal);
  gsUv = aUv;
  gsColor = aColor;
  gl_Position = uProjection * uView * world;
}
