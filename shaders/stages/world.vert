// The vertex stage of the example stage sets: world-space position, normal, UV and
// colour for the stages after it, and the snapped clip position for a set without them.
#include "frame.glsl"

in vec3 aPosition;
in vec3 aNormal;
in vec2 aUv;
in vec4 aColor;

uniform mat4 uModel;
uniform mat3 uNormalMatrix;

out vec3 vWorldPosition;
out vec3 vNormal;
out vec2 vUv;
out vec4 vColor;

void main() {
  vec4 world = uModel * vec4(aPosition, 1.0);
  vWorldPosition = world.xyz;
  vNormal = normalize(uNormalMatrix * aNormal);
  vUv = aUv;
  vColor = aColor;
  gl_Position = snapToSubpixel(uProjection * uView * world);
}
