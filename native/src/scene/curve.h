// One animated number over time, as the FBX SDK evaluates it (src/scene/curve.ts): constant,
// linear and cubic Bézier keys, tangents as steps (dx, dy) from their key, weighted tangents
// by Newton's method on the Bézier parameter, and pre- and post-extrapolation. The TS core
// evaluates the same keys the same way; tests/vectors/curves.json holds cases both check.
#pragma once

#include <cstdint>
#include <vector>

namespace valo {

enum class Interpolation : std::uint8_t { Constant = 0, ConstantNext = 1, Linear = 2, Cubic = 3 };

enum class ExtrapolationMode { Constant, Repeat, RepeatRelative, Mirror, Slope };

struct Extrapolation {
  ExtrapolationMode mode = ExtrapolationMode::Constant;
  /** How many repeats, or -1 for no limit. */
  int repeat = -1;
};

struct CurveKeys {
  /** Seconds, ascending. */
  std::vector<double> times;
  std::vector<float> values;
  /** Each key's interpolation to the next. */
  std::vector<Interpolation> interpolation;
  /** The tangents as steps from the key: left towards the previous key, right towards the next. */
  std::vector<float> leftDx, leftDy, rightDx, rightDy;
};

class AnimationCurve {
 public:
  AnimationCurve(CurveKeys keys, Extrapolation pre = {}, Extrapolation post = {}, double defaultValue = 0);

  /** The value at `time` seconds. */
  double evaluate(double time) const;

  std::size_t size() const { return keys_.times.size(); }
  double start() const { return size() ? keys_.times.front() : 0; }
  double end() const { return size() ? keys_.times.back() : 0; }

 private:
  double inside(double time) const;
  double extrapolate(double time) const;

  CurveKeys keys_;
  Extrapolation pre_, post_;
  double defaultValue_;
};

}  // namespace valo
