#include "fbx/axes.h"

namespace valo {

glm::mat4 axisConversion(std::int64_t up, std::int64_t upSign, std::int64_t front, std::int64_t frontSign, std::int64_t coord, std::int64_t coordSign) {
  auto valid = [](std::int64_t a) { return a >= 0 && a <= 2; };
  if (!valid(up) || !valid(front) || !valid(coord) || up == front || up == coord || front == coord) return glm::mat4(1.0f);
  glm::mat4 m(0.0f);
  // Row 0 takes the file's right axis, row 1 its up, row 2 its front.
  m[coord][0] = coordSign < 0 ? -1.0f : 1.0f;
  m[up][1] = upSign < 0 ? -1.0f : 1.0f;
  m[front][2] = frontSign < 0 ? -1.0f : 1.0f;
  m[3][3] = 1;
  return m;
}

}  // namespace valo
