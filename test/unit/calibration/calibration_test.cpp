#include "fp/calibration/calibration.h"

#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>

#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace fp {
namespace {

std::vector<ReobservationSample> Draw(FeatureType type, const UncertaintyBounds& truth, int n,
                                      double lo, double hi, std::mt19937& rng) {
  std::uniform_real_distribution<double> value(lo, hi);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<ReobservationSample> out;
  for (int i = 0; i < n; ++i) {
    const double v = value(rng);
    out.push_back({type, v, unit(rng) < truth.Evaluate(v)});
  }
  return out;
}

TEST(Calibration, RecoversKnownBoundsFromSyntheticExperience) {
  std::mt19937 rng(99);
  const UncertaintyBounds truth{15.0, 45.0, 0.3, 0.95};
  const auto samples = Draw(FeatureType::kVerticalEdge, truth, 20000, 0.0, 80.0, rng);
  // Start far from the truth; min and max fixed at the true values.
  UncertaintyBounds start{30.0, 70.0, 0.3, 0.95};
  const TypeCalibration c =
      CalibrateType(FeatureType::kVerticalEdge, samples, start, CalibrationOptions());
  ASSERT_TRUE(c.fitted) << c.message;
  EXPECT_NEAR(c.after.low_bound, truth.low_bound, 3.0);
  EXPECT_NEAR(c.after.high_bound, truth.high_bound, 3.0);
  EXPECT_GT(c.log_likelihood_after, c.log_likelihood_before);
  EXPECT_GE(c.log_likelihood_after, LogLikelihood(samples, truth) - 5.0);
  // The fitted model is reliable: in every bin, predicted ≈ observed.
  for (const ReliabilityBin& b : c.reliability_after) {
    if (b.samples > 500) {
      EXPECT_NEAR(b.observed_rate, b.mean_predicted, 0.05);
    }
  }
}

TEST(Calibration, AlsoFitsMinAndMax) {
  std::mt19937 rng(5);
  const UncertaintyBounds truth{1.0, 3.0, 0.4, 0.9};
  const auto samples = Draw(FeatureType::kCorner, truth, 30000, 0.0, 5.0, rng);
  CalibrationOptions o;
  o.fit_min_max = true;
  const TypeCalibration c =
      CalibrateType(FeatureType::kCorner, samples, UncertaintyBounds{0.5, 3.0, 0.6, 0.99}, o);
  ASSERT_TRUE(c.fitted) << c.message;
  EXPECT_NEAR(c.after.low_bound, 1.0, 0.3);
  EXPECT_NEAR(c.after.high_bound, 3.0, 0.3);
  EXPECT_NEAR(c.after.min_u, 0.4, 0.03);
  EXPECT_NEAR(c.after.max_u, 0.9, 0.03);
  EXPECT_TRUE(c.after.IsValid());
}

TEST(Calibration, DegenerateInputKeepsTheDefaultsAndSaysWhy) {
  const UncertaintyBounds base{20, 60, 0.6, 0.99};
  std::vector<ReobservationSample> all_seen, none_seen;
  for (int i = 0; i < 50; ++i) {
    all_seen.push_back({FeatureType::kHue, 0.01 * i, true});
    none_seen.push_back({FeatureType::kHue, 0.01 * i, false});
  }
  for (const auto* s : {&all_seen, &none_seen}) {
    const TypeCalibration c = CalibrateType(FeatureType::kHue, *s, base, CalibrationOptions());
    EXPECT_FALSE(c.fitted);
    EXPECT_EQ(c.after, base);
    EXPECT_NE(c.message.find("re-observed"), std::string::npos) << c.message;
  }
  const TypeCalibration empty = CalibrateType(FeatureType::kHue, {}, base, CalibrationOptions());
  EXPECT_FALSE(empty.fitted);
  EXPECT_NE(empty.message.find("0 samples"), std::string::npos) << empty.message;
}

TEST(Calibration, CalibratedModelRoundTripsThroughItsIniSection) {
  std::mt19937 rng(1);
  auto samples = Draw(FeatureType::kVerticalEdge, {10, 30, 0.6, 0.99}, 3000, 0, 50, rng);
  std::vector<TypeCalibration> per_type;
  const UncertaintyModel m =
      Calibrate(samples, UncertaintyModel(), CalibrationOptions(), &per_type);
  ASSERT_EQ(per_type.size(), 3u);
  EXPECT_TRUE(per_type[0].fitted);
  EXPECT_FALSE(per_type[1].fitted);  // no hue samples
  EXPECT_EQ(m.hue, UncertaintyModel().hue);
  mrpt::config::CConfigFileMemory ini;
  m.saveToConfigFile(ini, UncertaintyModel::kSection);
  UncertaintyModel back;
  back.loadFromConfigFile(ini, UncertaintyModel::kSection);
  EXPECT_EQ(back, m);
}

// The likelihood alone pushes a ramp that starts below the data far out of it (corner low
// bounds of −15 m on a real tour); the fit keeps every bound inside the values it saw.
TEST(Calibration, FittedBoundsStayInsideTheRangeTheDataCovers) {
  std::mt19937 rng(3);
  // The true ramp starts below the data: distances 2..6 m, u rising from −10 m to 8 m.
  const UncertaintyBounds truth{-10.0, 8.0, 0.6, 0.99};
  const auto samples = Draw(FeatureType::kCorner, truth, 5000, 2.0, 6.0, rng);
  for (bool min_max : {false, true}) {
    CalibrationOptions o;
    o.fit_min_max = min_max;
    const TypeCalibration c =
        CalibrateType(FeatureType::kCorner, samples, UncertaintyBounds{0.5, 3.0, 0.6, 0.99}, o);
    ASSERT_TRUE(c.fitted) << c.message;
    EXPECT_GE(c.after.low_bound, c.value_min) << min_max;
    EXPECT_LT(c.after.low_bound, c.after.high_bound) << min_max;
    EXPECT_LE(c.after.high_bound, c.value_max) << min_max;
    EXPECT_GE(c.value_min, 2.0);
    EXPECT_LE(c.value_max, 6.0);
    EXPECT_GE(c.after.min_u, 0.0);
    EXPECT_LT(c.after.min_u, c.after.max_u);
    EXPECT_LE(c.after.max_u, 1.0);
    EXPECT_GT(c.log_likelihood_after, c.log_likelihood_before);
  }
}

// An office_c tour's edges (data/office_c_tour_edges.txt: 892 samples, gradients 4-35; 63 %
// seen again below 5, 91 % above) sent the ramp's parameters far out, where σ overflowed under
// autodiff to a NaN gradient, on which Ceres' line search aborted the whole process. They must
// be fitted, with bounds inside the data's range.
TEST(Calibration, ExperienceThatOnceAbortedTheLineSearchIsFitted) {
  std::ifstream in(FP_CALIBRATION_TEST_DATA "/office_c_tour_edges.txt");
  ASSERT_TRUE(in) << "missing " FP_CALIBRATION_TEST_DATA "/office_c_tour_edges.txt";
  std::vector<ReobservationSample> samples;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    double value = 0;
    int reobserved = 0;
    ASSERT_TRUE(fields >> value >> reobserved) << line;
    samples.push_back({FeatureType::kVerticalEdge, value, reobserved != 0});
  }
  ASSERT_EQ(samples.size(), 892u);
  for (bool min_max : {false, true}) {
    CalibrationOptions o;
    o.fit_min_max = min_max;
    const TypeCalibration c =
        CalibrateType(FeatureType::kVerticalEdge, samples, UncertaintyModel().edge, o);
    ASSERT_TRUE(c.fitted) << c.message;
    EXPECT_TRUE(c.after.IsValid()) << min_max;
    EXPECT_GE(c.after.low_bound, c.value_min) << min_max;
    EXPECT_LE(c.after.high_bound, c.value_max) << min_max;
    EXPECT_GT(c.log_likelihood_after, c.log_likelihood_before) << min_max;
  }
}

TEST(Calibration, HeldOutSamplesAreScoredUnderBothBounds) {
  std::mt19937 rng(8);
  const UncertaintyBounds truth{10, 30, 0.6, 0.99};
  const auto fit = Draw(FeatureType::kVerticalEdge, truth, 3000, 0, 50, rng);
  const auto held = Draw(FeatureType::kVerticalEdge, truth, 1000, 0, 50, rng);
  std::vector<TypeCalibration> per_type;
  Calibrate(fit, UncertaintyModel(), CalibrationOptions(), &per_type);
  ScoreHeldOut(held, per_type);
  ASSERT_TRUE(per_type[0].fitted);
  EXPECT_EQ(per_type[0].held_out_samples, 1000);
  EXPECT_EQ(per_type[0].held_out_log_likelihood_before, LogLikelihood(held, per_type[0].before));
  EXPECT_GT(per_type[0].held_out_log_likelihood_after, per_type[0].held_out_log_likelihood_before);
  EXPECT_EQ(per_type[1].held_out_samples, 0);  // no hue
}

}  // namespace
}  // namespace fp
