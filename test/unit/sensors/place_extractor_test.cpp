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
#include <limits>

namespace fp {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(PlaceExtractor, CornersAndEdgesAtTheSameBearingBecomeVirtualFeatures) {
  // Room [0, 6] × [0, 4], robot at (2, 1.5) heading 0; a 360° laser at the robot's centre.
  const double rx = 2.0, ry = 1.5;
  auto scan = std::make_shared<mrpt::obs::CObservation2DRangeScan>();
  const std::size_t rays = 720;
  const double step = 2 * M_PI / rays;
  scan->aperture = static_cast<float>(2 * M_PI - step);
  scan->resizeScan(rays);
  for (std::size_t i = 0; i < rays; ++i) {
    const double a = -0.5 * scan->aperture + step * static_cast<double>(i);
    const double dx = std::cos(a), dy = std::sin(a);
    double t = std::numeric_limits<double>::infinity();
    if (dx > 1e-12) t = std::min(t, (6.0 - rx) / dx);
    if (dx < -1e-12) t = std::min(t, -rx / dx);
    if (dy > 1e-12) t = std::min(t, (4.0 - ry) / dy);
    if (dy < -1e-12) t = std::min(t, -ry / dy);
    scan->setScanRange(i, static_cast<float>(t));
    scan->setScanRangeValidity(i, true);
  }
  // The panorama: each wall has its own grey level, so there is a vertical edge at each corner.
  const PanoramaGeometry geometry;
  const std::vector<std::pair<double, double>> corners{{0, 0}, {6, 0}, {6, 4}, {0, 4}};
  std::vector<double> corner_bearings;
  for (const auto& [cx, cy] : corners) {
    corner_bearings.push_back(WrapBearing(std::atan2(cy - ry, cx - rx)));
  }
  cv::Mat pano(512, 1024, CV_8UC3);
  for (int c = 0; c < 1024; ++c) {
    const double b = geometry.ColumnToBearing(c, 1024);
    // Which wall: count the corner bearings below b (walls between consecutive corners).
    int wall = 0;
    for (double cb : corner_bearings) wall += b >= cb ? 1 : 0;
    const int grey = 60 + 40 * (wall % 4);
    pano.col(c).setTo(cv::Scalar(grey, grey, grey));
  }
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
