#include "fp/model/uncertainty.h"

#include <gtest/gtest.h>
#include <mrpt/config/CConfigFile.h>
#include <mrpt/config/CConfigFileMemory.h>

#include <cmath>

#include "fp/common/error.h"
#include "fp/test/source_dir.h"

namespace fp {
namespace {

TEST(Uncertainty, PiecewiseLinearAsInPaperSection3) {
  UncertaintyBounds b{10.0, 30.0, 0.6, 0.99};
  EXPECT_DOUBLE_EQ(b.Evaluate(5.0), 0.6);
  EXPECT_DOUBLE_EQ(b.Evaluate(10.0), 0.6);
  EXPECT_DOUBLE_EQ(b.Evaluate(20.0), 0.6 + 0.5 * 0.39);
  EXPECT_DOUBLE_EQ(b.Evaluate(30.0), 0.99);
  EXPECT_DOUBLE_EQ(b.Evaluate(1e9), 0.99);
}

TEST(Uncertainty, PerTypeRules) {
  UncertaintyModel m;
  EXPECT_DOUBLE_EQ(m.ForFeature('b', 0.0), m.beacon_u);
  EXPECT_DOUBLE_EQ(m.ForFeature('v', m.edge.high_bound), m.edge.max_u);
  EXPECT_DOUBLE_EQ(m.ForFeature('K', m.hue.low_bound), m.hue.min_u);
  EXPECT_DOUBLE_EQ(m.ForFeature('e', 100.0), m.corner.max_u);
  EXPECT_DOUBLE_EQ(UncertaintyModel::Virtual(0.6, 0.8), 0.7);
  // 'n': proportional to the gap, saturating.
  const double u20 = m.Empty(20.0 * M_PI / 180.0);
  const double u40 = m.Empty(40.0 * M_PI / 180.0);
  EXPECT_NEAR(u40, 2 * u20, 1e-12);
  EXPECT_DOUBLE_EQ(m.Empty(M_PI), m.empty_max_u);
  EXPECT_THROW(m.ForFeature('f', 1.0), Error);
}

TEST(Uncertainty, IniRoundTripAndValidation) {
  UncertaintyModel m;
  m.edge = {12.5, 47.0, 0.55, 0.97};
  m.corner.high_bound = 5.5;
  m.beacon_u = 0.95;
  mrpt::config::CConfigFileMemory ini;
  m.saveToConfigFile(ini, UncertaintyModel::kSection);
  UncertaintyModel back;
  back.loadFromConfigFile(ini, UncertaintyModel::kSection);
  EXPECT_EQ(back, m);

  mrpt::config::CConfigFileMemory bad;
  bad.write("uncertainty", "hue_low_bound", 0.9);
  bad.write("uncertainty", "hue_high_bound", 0.1);
  UncertaintyModel rejected;
  try {
    rejected.loadFromConfigFile(bad, "uncertainty");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("hue_low_bound"), std::string::npos);
  }
}

TEST(Uncertainty, SampleIniLoads) {
  // The sample config shipped with the apps documents every key with its default.
  mrpt::config::CConfigFile ini(test::SourceDir() + "/apps/fp-match/fp-match.ini");
  UncertaintyModel m;
  m.loadFromConfigFile(ini, UncertaintyModel::kSection);
  EXPECT_EQ(m, UncertaintyModel());
}

}  // namespace
}  // namespace fp
