#include "fp/model/fingerprint_builder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "fp/common/error.h"

namespace fp {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Lays out the features of a target fingerprint string by hand, as the sensors would report
// them: corners/beacons from the laser, edges/hues from the camera, an 'f' as a corner and an
// edge 0.5° apart, and a run of k 'n' as an empty gap of 20·k + 6 degrees.
std::vector<Feature> HandMadeFeatures(const std::string& target) {
  std::vector<Feature> laser, camera;
  double bearing = 1.0 * kDeg;
  // Between neighbours: wider than the fusion tolerance, and chosen so that the 34 symbols fill
  // the circle with a gap of only 5° across 0° (no trailing n).
  const double step = 8.5 * kDeg;
  std::size_t i = 0;
  bool first = true;
  while (i < target.size()) {
    const char s = target[i];
    if (s == 'n') {
      std::size_t run = 0;
      while (i < target.size() && target[i] == 'n') ++run, ++i;
      bearing += (20.0 * run + 6.0) * kDeg - step;  // gap to the next feature
      continue;
    }
    if (!first) bearing += step;
    first = false;
    if (s == 'f') {
      laser.push_back(Feature{'c', bearing, 0.8, 2.0, {}});
      camera.push_back(Feature{'v', bearing + 0.5 * kDeg, 0.9, 40.0, {}});
    } else if (s == 'c' || s == 'b' || s == 'e') {
      laser.push_back(Feature{s, bearing, 0.9, 1.5, {}});
    } else {
      camera.push_back(Feature{s, bearing, 0.7, 0.5, {}});
    }
    ++i;
  }
  // The builder must not depend on the order it is given features in.
  std::vector<Feature> all = camera;
  all.insert(all.end(), laser.begin(), laser.end());
  std::shuffle(all.begin(), all.end(), std::mt19937(42));
  return all;
}

TEST(FingerprintBuilder, BuildsThePapersFigure1String) {
  const std::string figure1 = "cbccbnfGenEnvcencbevnennfvvvnccAcb";
  const auto features = HandMadeFeatures(figure1);
  ASSERT_LT(features.back().bearing, 2 * M_PI);
  const FingerprintBuilder builder{FingerprintBuilderOptions(), UncertaintyModel()};
  const Fingerprint fp = builder.Build(features);
  EXPECT_EQ(fp.symbols(), figure1);
  // Bearings increase; 'f' takes the mean u of its corner and edge.
  for (std::size_t i = 1; i < fp.size(); ++i) {
    EXPECT_LE(fp.features[i - 1].bearing, fp.features[i].bearing);
  }
  const auto f = std::find_if(fp.features.begin(), fp.features.end(),
                              [](const Feature& x) { return x.symbol == 'f'; });
  ASSERT_NE(f, fp.features.end());
  EXPECT_DOUBLE_EQ(f->u, 0.85);
}

TEST(FingerprintBuilder, EmptySpaceCountsTwentyDegreeSteps) {
  const FingerprintBuilder builder{FingerprintBuilderOptions(), UncertaintyModel()};
  // Gaps: 10° → no n, 45° → 2 n, 305° (across 0°) → 15 n.
  const Fingerprint fp =
      builder.Build({{'c', 0.0, 1, 0}, {'c', 10 * kDeg, 1, 0}, {'b', 55 * kDeg, 1, 0}});
  EXPECT_EQ(fp.symbols(), "ccnnb" + std::string(15, 'n'));
  // u of 'n' grows with its gap.
  EXPECT_LT(fp.features[2].u, fp.features.back().u);
}

TEST(FingerprintBuilder, FusesClosestPairOnlyAndAcrossZero) {
  FingerprintBuilderOptions o;
  o.fusion_tolerance_deg = 2.0;
  const FingerprintBuilder builder(o, UncertaintyModel());
  // Edge at 359.5° and corner at 0.5° fuse across 0°; the second edge stays an edge.
  const Fingerprint fp = builder.Build(
      {{'c', 0.5 * kDeg, 0.6, 1}, {'v', 359.5 * kDeg, 0.8, 30}, {'v', 1.9 * kDeg, 0.8, 30}});
  std::string s = fp.symbols();
  s.erase(std::remove(s.begin(), s.end(), 'n'), s.end());
  EXPECT_EQ(s.size(), 2u);
  EXPECT_NE(s.find('f'), std::string::npos);
  EXPECT_NE(s.find('v'), std::string::npos);
}

// A feature in ring 1 (the camera's lower band).
Feature Lower(char symbol, double bearing) {
  Feature f{symbol, bearing, 0.7, 10};
  f.ring = 1;
  return f;
}

TEST(FingerprintBuilder, EachRingHasItsOwnEmptySpaceAndFusion) {
  const FingerprintBuilder builder{FingerprintBuilderOptions(), UncertaintyModel()};
  // Ring 0: a corner at 0° and an edge at 100°; ring 1: an edge 1° from the corner, which must
  // not fuse with it, and a hue patch at 200°.
  const Fingerprint fp = builder.Build({{'c', 0.0, 0.6, 2},
                                        {'v', 100 * kDeg, 0.8, 30},
                                        Lower('v', 1 * kDeg),
                                        Lower('C', 200 * kDeg)});
  std::string ring0, ring1;
  for (const Feature& f : fp.features) (f.ring == 0 ? ring0 : ring1).push_back(f.symbol);
  // Ring 0's gaps: 100° → 5 n, 260° → 13 n; ring 1's: 199° → 9 n, 161° → 8 n.
  EXPECT_EQ(ring0, "c" + std::string(5, 'n') + "v" + std::string(13, 'n'));
  EXPECT_EQ(ring1, "v" + std::string(9, 'n') + "C" + std::string(8, 'n'));
  for (std::size_t k = 1; k < fp.size(); ++k) {
    EXPECT_LE(fp.features[k - 1].bearing, fp.features[k].bearing);
  }
  Feature out_of_range{'v', 0.0, 1, 0};
  out_of_range.ring = kRingCount;
  EXPECT_THROW(builder.Build({out_of_range}), Error);
}

TEST(FingerprintBuilder, RejectsBadInput) {
  const FingerprintBuilder builder{FingerprintBuilderOptions(), UncertaintyModel()};
  EXPECT_THROW(builder.Build({{'n', 0.0, 1, 0}}), Error);
  EXPECT_THROW(builder.Build({{'c', NAN, 1, 0}}), Error);
  EXPECT_THROW(builder.Build({{'c', 0.0, 1.5, 0}}), Error);
  EXPECT_TRUE(builder.Build({}).empty());
  FingerprintBuilderOptions bad;
  bad.empty_space_step_deg = 0.0;
  EXPECT_THROW(FingerprintBuilder(bad, UncertaintyModel()), Error);
}

}  // namespace
}  // namespace fp

namespace fp {
namespace {

TEST(FingerprintBuilder, EmptySpaceOnlyWhereTheSensorsLooked) {
  const FingerprintBuilder builder{FingerprintBuilderOptions(), UncertaintyModel()};
  const double kDeg = M_PI / 180.0;
  const std::vector<Feature> fs = {{'c', 10 * kDeg, 1, 0}, {'c', 350 * kDeg, 1, 0}};
  const auto count_n = [](const Fingerprint& f) {
    const std::string s = f.symbols();
    return std::count(s.begin(), s.end(), 'n');
  };
  // All around: the 340° gap behind holds 17 'n', the 20° gap across 0° one.
  EXPECT_EQ(count_n(builder.Build(fs)), 18);
  // A front laser of 180° saw 80° of the big gap on each side: 160° → 8 'n', plus the one
  // across 0°, all in front.
  const Fingerprint front = builder.Build(fs, {{270 * kDeg, 180 * kDeg}});
  int n = 0;
  for (const Feature& f : front.features) {
    if (f.symbol != 'n') continue;
    ++n;
    EXPECT_TRUE(f.bearing <= 90 * kDeg + 1e-9 || f.bearing >= 270 * kDeg - 1e-9) << f.bearing;
  }
  EXPECT_EQ(n, 9);
  // Nothing observed: no empty space at all.
  EXPECT_EQ(builder.Build(fs, {}).symbols(), "cc");
}

}  // namespace
}  // namespace fp
