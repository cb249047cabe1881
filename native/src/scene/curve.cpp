#include "scene/curve.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace valo {

namespace {

/** The Bézier parameter at which x(t) = x0, for x's inner control points p1 and p2 (x(0)=0, x(1)=1). */
double bezierParameter(double p1, double p2, double x0) {
  const double a = 3 * p1 - 3 * p2 + 1;
  const double b = 3 * p2 - 6 * p1;
  const double c = 3 * p1;
  double t = x0;
  for (int i = 0; i < 12; ++i) {
    const double x = ((a * t + b) * t + c) * t - x0;
    if (std::fabs(x) <= 8.881784197001252e-16) break;
    const double d = (3 * a * t + 2 * b) * t + c;
    if (d == 0) break;
    t -= x / d;
  }
  return t;
}

}  // namespace

AnimationCurve::AnimationCurve(CurveKeys keys, Extrapolation pre, Extrapolation post, double defaultValue)
    : keys_(std::move(keys)), pre_(pre), post_(post), defaultValue_(defaultValue) {
  // Every list as long as the keys: a short one reads as zeros, never past its end.
  const std::size_t n = std::min(keys_.times.size(), keys_.values.size());
  keys_.times.resize(n);
  keys_.values.resize(n);
  keys_.interpolation.resize(n, Interpolation::Linear);
  for (auto* v : {&keys_.leftDx, &keys_.leftDy, &keys_.rightDx, &keys_.rightDy}) v->resize(n, 0.0f);
}

double AnimationCurve::evaluate(double time) const {
  const std::size_t n = size();
  if (n == 0) return defaultValue_;
  if (n == 1) return keys_.values[0];
  if (time < start() || time > end()) return extrapolate(time);
  return inside(time);
}

double AnimationCurve::inside(double time) const {
  const auto& k = keys_;
  const std::size_t n = k.times.size();
  // The first key after `time`.
  const std::size_t lo = static_cast<std::size_t>(std::upper_bound(k.times.begin(), k.times.end(), time) - k.times.begin());
  if (lo == 0) return k.values[0];
  if (lo == n) return k.values[n - 1];
  const std::size_t i = lo - 1;
  if (k.times[i] == time) return k.values[i];
  const double span = k.times[lo] - k.times[i];
  const double s = (time - k.times[i]) / span;
  const double y0 = k.values[i], y3 = k.values[lo];
  switch (k.interpolation[i]) {
    case Interpolation::Constant:
      return y0;
    case Interpolation::ConstantNext:
      return y3;
    case Interpolation::Cubic: {
      const double t = bezierParameter(k.rightDx[i] / span, 1 - k.leftDx[lo] / span, s);
      const double u = 1 - t;
      const double y1 = y0 + k.rightDy[i];
      const double y2 = y3 - k.leftDy[lo];
      return u * u * u * y0 + 3 * (u * u * t * y1 + u * t * t * y2) + t * t * t * y3;
    }
    default:
      return y0 * (1 - s) + y3 * s;
  }
}

double AnimationCurve::extrapolate(double time) const {
  const auto& k = keys_;
  const std::size_t n = k.times.size();
  const bool before = time < start();
  const std::size_t at = before ? 0 : n - 1;
  const Extrapolation& ext = before ? pre_ : post_;
  const double value = k.values[at];
  if (ext.mode == ExtrapolationMode::Constant) return value;
  if (ext.mode == ExtrapolationMode::Slope) {
    const double dx = before ? k.rightDx[at] : k.leftDx[at];
    const double dy = before ? k.rightDy[at] : k.leftDy[at];
    return dx > 0 ? value + dy / dx * (time - k.times[at]) : value;
  }
  if (ext.repeat == 0) return value;
  const double duration = end() - start();
  if (!(duration > 0)) return value;
  const double delta = before ? start() - time : time - end();
  double reps = std::floor(delta / duration);
  double into = delta - reps * duration;
  if (ext.repeat > 0 && reps >= ext.repeat) {
    reps = ext.repeat - 1;
    into = duration;
  }
  if (ext.mode == ExtrapolationMode::Mirror && std::fmod(reps, 2.0) == 0) into = duration - into;
  if (before) into = duration - into;
  double v = inside(start() + into);
  if (ext.mode == ExtrapolationMode::RepeatRelative) {
    const double rise = static_cast<double>(k.values[n - 1]) - k.values[0];
    v += (before ? -rise : rise) * (reps + 1);
  }
  return v;
}

}  // namespace valo
