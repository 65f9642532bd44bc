// End-to-end test of one sensory frame (issue 4): a synthetic room seen by a 360° laser and by a
// panoramic camera whose image has vertical edges at the room's corners; the fingerprint must
// fuse each corner with its edge into a virtual feature 'f' (paper §2.2).
#include "fp/sensors/place_extractor.h"

#include <gtest/gtest.h>
#include <mrpt/img/CImage.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationImage.h>

#include <algorithm>
#include <cmath>

#include "fp/test/synthetic_panoramas.h"
#include "fp/test/synthetic_scans.h"

namespace fp {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(PlaceExtractor, CornersAndEdgesAtTheSameBearingBecomeVirtualFeatures) {
  // Room [0, 6] × [0, 4], robot at (2, 1.5) heading 0; a 360° laser at the robot's centre.
  const double rx = 2.0, ry = 1.5;
  const auto scan = test::FullTurnRoomScan(6.0, 4.0, rx, ry);
  // The panorama: each wall has its own grey level, so there is a vertical edge at each corner.
  const std::vector<std::pair<double, double>> corners{{0, 0}, {6, 0}, {6, 4}, {0, 4}};
  std::vector<double> corner_bearings;
  for (const auto& [cx, cy] : corners) {
    corner_bearings.push_back(WrapBearing(std::atan2(cy - ry, cx - rx)));
  }
  const cv::Mat pano = test::GreyWallsPanorama(corner_bearings);
  auto image = std::make_shared<mrpt::obs::CObservationImage>();
  image->image = mrpt::img::CImage(pano, mrpt::img::DEEP_COPY);

  SensorFrame frame;
  frame.index = 7;
  frame.scans.push_back(scan);
  frame.images.push_back(image);
  const PlaceExtractor extractor{PlaceExtractorOptions()};
  const Fingerprint fp = extractor.FromFrame(frame, "synthetic");
  EXPECT_EQ(fp.id, "7");
  int virtual_features = 0;
  for (const auto& f : fp.features) {
    if (f.symbol != 'f') continue;
    ++virtual_features;
    bool at_corner = false;
    for (double cb : corner_bearings) at_corner |= AngularDistance(f.bearing, cb) < 1.5 * kDeg;
    EXPECT_TRUE(at_corner) << f.bearing / kDeg;
  }
  EXPECT_EQ(virtual_features, 4) << fp.symbols();
  // The builder filled the gaps between the four corners (~60–120° each) with empty space.
  EXPECT_GE(std::count_if(fp.features.begin(), fp.features.end(),
                          [](const Feature& f) { return f.symbol == 'n'; }),
            8);
}

}  // namespace
}  // namespace fp
