// The few matrix operations the scene needs, on GLM types. Each works in double precision
// and rounds its result to float, as gl-matrix does in the TS core (JavaScript numbers in,
// Float32Array out); that keeps both cores' matrices equal to the last bit, which pixel
// parity depends on.
#pragma once
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace valo::math {

glm::mat4 multiply(const glm::mat4& a, const glm::mat4& b);
/** gl-matrix's mat4.fromRotationTranslationScale. */
glm::mat4 fromRotationTranslationScale(const glm::quat& q, const glm::vec3& t, const glm::vec3& s);
/** gl-matrix's quat.fromEuler (degrees, its default "zyx" order). */
glm::quat fromEuler(double x, double y, double z);
glm::mat4 lookAt(const glm::vec3& eye, const glm::vec3& center, const glm::vec3& up);
glm::mat4 perspective(double fovyRadians, double aspect, double near, double far);
glm::mat4 ortho(double left, double right, double bottom, double top, double near, double far);
/** gl-matrix's mat3.normalFromMat4: the inverse transpose of the upper 3x3. */
glm::mat3 normalFromMat4(const glm::mat4& m);
double determinant(const glm::mat3& m);
/** The point `p` moved by `m`, divided by w (gl-matrix's vec3.transformMat4). */
glm::vec3 transformPoint(const glm::vec3& p, const glm::mat4& m);
glm::vec3 normalize(const glm::vec3& v);
/** gl-matrix's mat4.invert; false (and `out` untouched) for a singular matrix. */
bool invert(const glm::mat4& m, glm::mat4& out);
/** gl-matrix's mat4.rotateX/Y/Z: `m` times a rotation about that axis (radians). */
glm::mat4 rotateX(const glm::mat4& m, double rad);
glm::mat4 rotateY(const glm::mat4& m, double rad);
glm::mat4 rotateZ(const glm::mat4& m, double rad);
/** gl-matrix's mat4.getScaling: the length of each of the first three columns. */
glm::vec3 getScaling(const glm::mat4& m);
/** gl-matrix's vec3.transformMat3. */
glm::vec3 transformMat3(const glm::vec3& v, const glm::mat3& m);
/** gl-matrix's mat3.normalFromMat4, or false where the matrix is singular (gl-matrix returns null). */
bool normalMatrix(const glm::mat4& m, glm::mat3& out);
double distance(const glm::vec3& a, const glm::vec3& b);

}  // namespace valo::math
