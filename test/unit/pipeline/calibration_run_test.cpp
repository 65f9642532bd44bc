#include "fp/pipeline/calibration_run.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "fp/common/atomic_file.h"
#include "fp/pipeline/config.h"
#include "fp/test/small_office.h"
#include "fp/test/temp_paths.h"

namespace fp {
namespace {

// A tour of the small office with revisits, and its truth.
const std::string& Tour() {
  static const std::string base = [] {
    const std::string b = test::TempPath("calibration_tour");
    FloorplanRequest r = test::SmallOfficeRequest("path", b);
    r.seed = 1;
    SimulateFloorplan(r, SimulatorConfig());
    return b;
  }();
  return base;
}

// What fp-calibrate's plot marks "(written)" is what the INI it writes holds: the bounds of
// CalibrationRunResult::fits.written are those the calibrated config loads, and in each type's
// panel the curve with those bounds is the one marked written.
void ExpectThePlotMarksTheWrittenBounds(const std::string& fit) {
  CalibrationRunOptions o;
  o.experience = Tour() + ".rawlog";
  o.truth = Tour() + ".truth";
  o.fit = fit;
  const CalibrationRunResult r = RunCalibration(o, [](const std::string&) {});
  const std::string ini = test::TempPath("calibrated_" + fit + ".ini");
  WriteFileAtomically(ini, r.config);
  const UncertaintyModel written = LoadConfig(ini).uncertainty;
  ASSERT_TRUE(r.fits.written.has_value());
  EXPECT_TRUE(r.fits.written->edge == written.edge) << fit;
  EXPECT_TRUE(r.fits.written->hue == written.hue) << fit;
  EXPECT_TRUE(r.fits.written->corner == written.corner) << fit;
  ASSERT_FALSE(r.per_type.empty());
  // A fit that moved some bounds, so that "written" is not the base's by default.
  EXPECT_TRUE(std::any_of(r.per_type.begin(), r.per_type.end(), [](const TypeCalibration& t) {
    return t.fitted;
  })) << fit;
  for (const TypeCalibration& t : r.per_type) {
    const std::vector<PlottedFit> curves = PlottedFits(t, r.fits);
    const UncertaintyBounds* held = written.BoundsFor(t.type);
    ASSERT_NE(held, nullptr);
    const auto marked =
        std::find_if(curves.begin(), curves.end(), [](const PlottedFit& c) { return c.written; });
    ASSERT_NE(marked, curves.end()) << fit << ": no curve of the written bounds";
    EXPECT_TRUE(marked->bounds == *held) << fit << " " << marked->name;
  }
}

TEST(CalibrationRun, ThePlotMarksTheBoundsTheWrittenConfigHolds) {
  ExpectThePlotMarksTheWrittenBounds("likelihood");
  ExpectThePlotMarksTheWrittenBounds("both");
}

}  // namespace
}  // namespace fp
