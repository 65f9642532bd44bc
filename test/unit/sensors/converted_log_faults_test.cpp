// ConvertedLogFaults: the field of view and the max range that MRPT's carmen2rawlog guesses for
// a CARMEN laser message are undone, each said once; other scans pass untouched.
#include "fp/sensors/converted_log_faults.h"

#include <gtest/gtest.h>
#include <mrpt/obs/CObservation2DRangeScan.h>

#include <cmath>
#include <memory>
#include <string>

namespace fp {
namespace {

// A scan as carmen2rawlog writes a FLASER message of `rays` readings without PARAM lines:
// aperture 0.5° per ray, max range 81 m.
std::shared_ptr<mrpt::obs::CObservation2DRangeScan> Converted(const std::string& label,
                                                              std::size_t rays) {
  auto scan = std::make_shared<mrpt::obs::CObservation2DRangeScan>();
  scan->sensorLabel = label;
  scan->aperture = static_cast<float>(0.5 * M_PI / 180.0 * rays);
  scan->maxRange = 81.0f;
  scan->resizeScan(rays);
  for (std::size_t i = 0; i < rays; ++i) {
    scan->setScanRange(i, i % 2 ? 50.0f : 3.0f);  // every other ray: aces' "no echo" 50 m
    scan->setScanRangeValidity(i, true);
  }
  return scan;
}

TEST(ConvertedLogFaults, CarmenScansSpan180DegreesAndTheirNoEchoReadingsAreInvalid) {
  ConvertedLogFaults faults("aces.rawlog");
  const auto original = Converted("FLASER", 180);
  const auto fixed = faults.Repair(original);
  EXPECT_NEAR(fixed->aperture, M_PI, 1e-6);
  EXPECT_FLOAT_EQ(fixed->maxRange, static_cast<float>(kCarmenMaxRangeM));
  for (std::size_t i = 0; i < 180; ++i) {
    EXPECT_EQ(fixed->getScanRangeValidity(i), i % 2 == 0) << i;
  }
  // The rawlog's own observation is left as it was (a copy is fixed).
  EXPECT_NEAR(original->aperture, M_PI / 2, 1e-6);
  EXPECT_TRUE(original->getScanRangeValidity(1));
  ASSERT_EQ(faults.warnings().size(), 2u);
  EXPECT_EQ(faults.warnings()[0].rfind("aces.rawlog: laser FLASER: aperture 90° for 180 rays", 0),
            0u)
      << faults.warnings()[0];
  EXPECT_NE(faults.warnings()[1].find("max range 81 m"), std::string::npos);
  // Said once per laser, however many scans.
  faults.Repair(Converted("FLASER", 180));
  EXPECT_EQ(faults.warnings().size(), 2u);
  // 181 rays (orebro, acapulco) too; the rear laser is said apart.
  EXPECT_NEAR(faults.Repair(Converted("RLASER", 181))->aperture, M_PI, 1e-6);
  EXPECT_EQ(faults.warnings().size(), 4u);
  EXPECT_FALSE(faults.times_lost());
}

TEST(ConvertedLogFaults, OtherScansAndRightGuessesPassUntouched) {
  ConvertedLogFaults faults("x.rawlog");
  // 360 rays at 0.5° (freiburg-101) are 180°, and a log that gives its max range keeps it.
  auto freiburg = Converted("FLASER", 360);
  freiburg->maxRange = 80.99f;
  EXPECT_EQ(faults.Repair(freiburg), freiburg);
  // Another sensor's label: a 90° laser is what it says.
  const auto other = Converted("LASER", 180);
  EXPECT_EQ(faults.Repair(other), other);
  EXPECT_TRUE(faults.warnings().empty());
  faults.FramesStampedAlike();
  faults.FramesStampedAlike();
  EXPECT_TRUE(faults.times_lost());
  ASSERT_EQ(faults.warnings().size(), 1u);
  EXPECT_NE(faults.warnings()[0].find("line by line"), std::string::npos);
}

}  // namespace
}  // namespace fp
