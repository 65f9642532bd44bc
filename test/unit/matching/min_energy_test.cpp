#include "fp/matching/min_energy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fp/model/fingerprint_builder.h"

namespace fp {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(MinimumEnergy, RotatedFingerprintHasZeroEnergyAndItsHeading) {
  std::mt19937 rng(3);
  const FingerprintBuilder builder{FingerprintBuilderOptions(), UncertaintyModel()};
  std::uniform_real_distribution<double> bearing(0, 2 * M_PI);
  const char kSymbols[] = "vABcb";
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Feature> fs;
    for (int i = 0; i < 10; ++i) fs.push_back({kSymbols[rng() % 5], bearing(rng), 0.9, 1.0});
    const Fingerprint original = builder.Build(fs);
    const double theta = bearing(rng);
    for (Feature& f : fs) f.bearing = WrapBearing(f.bearing - theta);
    const MatchResult r = MinimumEnergy(CostOptions()).Match(original, builder.Build(fs));
    EXPECT_NEAR(r.cost, 0.0, 1e-9);
    EXPECT_NEAR(AngularDistance(r.heading, theta), 0.0, 1e-9);
  }
}

TEST(MinimumEnergy, HandComputedEnergy) {
  // Reference: c at 0°, v at 90°, b at 180°. Query: c at 0°, v at 100° (b not seen).
  // Pass 1 aligns c–c and v–v and skips b; ψ = circular mean(0°, −10°) = −5°.
  // Energy: c–c displacement 5°, v–v displacement 5°, one occlusion:
  //   λ·(5° + 5°)/180° + κ = 1·(10/180) + 0.6.
  Fingerprint r, q;
  r.features = {{'c', 0.0, 1, 0}, {'v', 90 * kDeg, 1, 0}, {'b', 180 * kDeg, 1, 0}};
  q.features = {{'c', 0.0, 1, 0}, {'v', 100 * kDeg, 1, 0}};
  const MatchResult m = MinimumEnergy(CostOptions()).Match(r, q);
  EXPECT_NEAR(m.cost, 10.0 / 180.0 + 0.6, 1e-9);
  EXPECT_EQ(m.rotation, 0);
  EXPECT_NEAR(AngularDistance(m.heading, -5 * kDeg), 0.0, 1e-9);
}

TEST(MinimumEnergy, PenalisesAngularDisplacement) {
  // Same symbols in the same order, but the query's angles are distorted: a higher energy
  // than the undistorted query, whereas global alignment cannot tell them apart.
  Fingerprint r, same, distorted;
  r.features = {{'c', 0.0, 1, 0}, {'v', 60 * kDeg, 1, 0}, {'A', 200 * kDeg, 1, 0}};
  same = r;
  distorted.features = {{'c', 0.0, 1, 0}, {'v', 150 * kDeg, 1, 0}, {'A', 170 * kDeg, 1, 0}};
  const MinimumEnergy me{CostOptions()};
  EXPECT_NEAR(me.Cost(r, same), 0.0, 1e-12);
  EXPECT_GT(me.Cost(r, distorted), 0.1);
}

}  // namespace
}  // namespace fp
