#include "fp/sensors/panorama_geometry.h"

#include <gtest/gtest.h>

#include <cmath>

#include "fp/model/feature.h"

namespace fp {
namespace {

TEST(PanoramaGeometry, CentreLooksAheadAndColumnsTurnRight) {
  const PanoramaGeometry g;
  const int w = 1024;
  // The centre column looks ahead; a quarter image to the right looks right (bearing −90°).
  EXPECT_NEAR(AngularDistance(g.ColumnToBearing(w / 2 - 0.5, w), 0.0), 0.0, 1e-12);
  EXPECT_NEAR(AngularDistance(g.ColumnToBearing(0.75 * w - 0.5, w), 1.5 * M_PI), 0.0, 1e-12);
  for (bool ccw : {false, true}) {
    PanoramaGeometry h;
    h.direction = ccw ? -1 : 1;
    h.azimuth_offset = 0.3;
    for (double c = 0; c < w; c += 37.25) {
      EXPECT_NEAR(h.BearingToColumn(h.ColumnToBearing(c, w), w), c, 1e-9);
    }
  }
}

}  // namespace
}  // namespace fp
