// The curve cases both cores check (tests/vectors/curves.json; the TS side is
// tests/unit/curve.test.ts): the same keys, times and values.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "scene/curve.h"

using nlohmann::json;
using valo::AnimationCurve;
using valo::CurveKeys;
using valo::Extrapolation;
using valo::ExtrapolationMode;
using valo::Interpolation;

namespace {

Interpolation interpolationOf(const std::string& s) {
  if (s == "constant") return Interpolation::Constant;
  if (s == "constant-next") return Interpolation::ConstantNext;
  if (s == "cubic") return Interpolation::Cubic;
  return Interpolation::Linear;
}

Extrapolation extrapolationOf(const json& j) {
  Extrapolation e;
  if (!j.is_object()) return e;
  const std::string mode = j.value("mode", "constant");
  e.mode = mode == "repeat"            ? ExtrapolationMode::Repeat
           : mode == "repeat-relative" ? ExtrapolationMode::RepeatRelative
           : mode == "mirror"          ? ExtrapolationMode::Mirror
           : mode == "slope"           ? ExtrapolationMode::Slope
                                       : ExtrapolationMode::Constant;
  e.repeat = j.value("repeat", -1);
  return e;
}

}  // namespace

TEST(Curve, SharedVectors) {
  std::ifstream in(VALO_VECTORS "/curves.json");
  ASSERT_TRUE(in) << "tests/vectors/curves.json";
  const json doc = json::parse(in);
  ASSERT_TRUE(doc.contains("cases") && doc["cases"].is_array());
  int checked = 0;
  for (const json& c : doc["cases"]) {
    const json& k = c.at("keys");
    CurveKeys keys;
    keys.times = k.at("times").get<std::vector<double>>();
    keys.values = k.at("values").get<std::vector<float>>();
    for (const json& i : k.at("interpolation")) keys.interpolation.push_back(interpolationOf(i.get<std::string>()));
    keys.leftDx = k.at("leftDx").get<std::vector<float>>();
    keys.leftDy = k.at("leftDy").get<std::vector<float>>();
    keys.rightDx = k.at("rightDx").get<std::vector<float>>();
    keys.rightDy = k.at("rightDy").get<std::vector<float>>();
    const AnimationCurve curve(keys, extrapolationOf(c.value("pre", json())), extrapolationOf(c.value("post", json())),
                               c.value("defaultValue", 0.0));
    for (const json& s : c.at("samples")) {
      const double t = s.at(0).get<double>(), want = s.at(1).get<double>();
      // To float precision, as the TS suite's toBeCloseTo(v, 5).
      EXPECT_NEAR(curve.evaluate(t), want, 5e-6) << c.at("name").get<std::string>() << " at " << t;
      ++checked;
    }
  }
  EXPECT_GT(checked, 30);
}
