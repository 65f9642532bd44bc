// Laser features (issue 4): corners of a synthetic room from one or two scans, segment ends at
// an occluding box, beacons from intensity, bad scans, and the options' validation.
#include "fp/sensors/laser_features.h"

#include <gtest/gtest.h>
#include <mrpt/obs/CObservation2DRangeScan.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "fp/common/error.h"
#include "fp/test/synthetic_scans.h"

namespace fp {
namespace {

constexpr double kDeg = M_PI / 180.0;

using test::Room;

// Bearings (robot frame) and distances of the room's four corners.
std::vector<std::pair<double, double>> RoomCorners(const Room& room) {
  std::vector<std::pair<double, double>> out;
  for (const auto& [cx, cy] :
       std::vector<std::pair<double, double>>{{0, 0}, {room.w, 0}, {room.w, room.h}, {0, room.h}}) {
    const double dx = cx - room.rx, dy = cy - room.ry;
    out.emplace_back(WrapBearing(std::atan2(dy, dx) - room.rphi), std::hypot(dx, dy));
  }
  return out;
}

void ExpectCornersFound(const std::vector<Feature>& features, const Room& room) {
  std::vector<Feature> corners;
  for (const auto& f : features) {
    if (f.symbol == 'c') corners.push_back(f);
  }
  EXPECT_EQ(corners.size(), 4u);
  for (const auto& [bearing, distance] : RoomCorners(room)) {
    bool found = false;
    for (const auto& c : corners) {
      if (AngularDistance(c.bearing, bearing) < 1.0 * kDeg && std::abs(c.value - distance) < 0.05) {
        found = true;
        EXPECT_GT(c.u, 0.0);
        EXPECT_LE(c.u, 1.0);
      }
    }
    EXPECT_TRUE(found) << "corner at bearing " << bearing / kDeg << "° not found";
  }
}

TEST(LaserFeatures, CornersOfASyntheticRoomFrom360Scan) {
  const Room room;
  const double step = 2 * M_PI / 720;
  const auto scan = test::RoomScan(room, 0.0, 0.0, 0.0, 720, 2 * M_PI - step, true);
  const LaserFeatureExtractor ex{LaserOptions(), UncertaintyModel()};
  const auto features = ex.Extract({scan});
  ExpectCornersFound(features, room);
  // A convex room has no depth jump: no segment ends.
  for (const auto& f : features) EXPECT_NE(f.symbol, 'e');
}

TEST(LaserFeatures, CornersOfASyntheticRoomFromTwoOffsetScansEitherDirection) {
  const Room room;
  // A front laser scanning right-to-left and a rear one scanning left-to-right.
  const auto front = test::RoomScan(room, 0.3, 0.0, 0.0, 361, M_PI, true);
  const auto rear = test::RoomScan(room, -0.3, 0.05, M_PI, 181, M_PI, false);
  const LaserFeatureExtractor ex{LaserOptions(), UncertaintyModel()};
  ExpectCornersFound(ex.Extract({front, rear}), room);
}

TEST(LaserFeatures, ApertureOverrideFixesWrongScanMetadata) {
  // Two 180° scans whose metadata says 90° (as carmen2rawlog writes for CARMEN logs).
  const Room room;
  auto front = std::make_shared<mrpt::obs::CObservation2DRangeScan>(
      *test::RoomScan(room, 0.3, 0.0, 0.0, 361, M_PI, true));
  auto rear = std::make_shared<mrpt::obs::CObservation2DRangeScan>(
      *test::RoomScan(room, -0.3, 0.05, M_PI, 181, M_PI, false));
  front->aperture = rear->aperture = static_cast<float>(M_PI / 2);
  LaserOptions o;
  o.aperture_override_deg = 180.0;
  const LaserFeatureExtractor fixed{o, UncertaintyModel()};
  ExpectCornersFound(fixed.Extract({front, rear}), room);
}

TEST(LaserFeatures, OccludingBoxGivesSegmentEndsAtItsSides) {
  // A 360° scan of the room with a box in front of the robot: its visible face ends at two
  // depth jumps, which are reported as 'e' at the box's corners.
  Room room;
  room.rphi = 0.0;
  const double step = 2 * M_PI / 720;
  auto scan = std::make_shared<mrpt::obs::CObservation2DRangeScan>(
      *test::RoomScan(room, 0, 0, 0, 720, 2 * M_PI - step, true));
  const double box_x = room.rx + 1.0;  // face at x = 3, spanning y in [1.0, 2.0]
  for (std::size_t i = 0; i < scan->getScanSize(); ++i) {
    const double ang = -0.5 * scan->aperture + step * static_cast<double>(i);
    if (std::cos(ang) <= 0) continue;
    const double t = (box_x - room.rx) / std::cos(ang);
    const double y = room.ry + t * std::sin(ang);
    if (y >= 1.0 && y <= 2.0 && t < scan->getScanRange(i)) {
      scan->setScanRange(i, static_cast<float>(t));
    }
  }
  const LaserFeatureExtractor ex{LaserOptions(), UncertaintyModel()};
  const auto features = ex.Extract({scan});
  int ends = 0;
  for (const auto& f : features) {
    if (f.symbol != 'e') continue;
    ++ends;
    const double b1 = std::atan2(1.0 - room.ry, 1.0), b2 = std::atan2(2.0 - room.ry, 1.0);
    EXPECT_TRUE(AngularDistance(f.bearing, WrapBearing(b1)) < 1.5 * kDeg ||
                AngularDistance(f.bearing, WrapBearing(b2)) < 1.5 * kDeg)
        << f.bearing / kDeg;
  }
  EXPECT_EQ(ends, 2);
}

TEST(LaserFeatures, InvalidNanAndEmptyScansGiveNoFeatures) {
  auto nan_scan = std::make_shared<mrpt::obs::CObservation2DRangeScan>();
  nan_scan->resizeScan(181);
  for (std::size_t i = 0; i < 181; ++i) {
    nan_scan->setScanRange(i, std::numeric_limits<float>::quiet_NaN());
    nan_scan->setScanRangeValidity(i, true);
  }
  auto empty_scan = std::make_shared<mrpt::obs::CObservation2DRangeScan>();
  auto max_range = std::make_shared<mrpt::obs::CObservation2DRangeScan>();
  max_range->resizeScan(181);
  for (std::size_t i = 0; i < 181; ++i) {
    max_range->setScanRange(i, max_range->maxRange);
    max_range->setScanRangeValidity(i, true);
  }
  const LaserFeatureExtractor ex{LaserOptions(), UncertaintyModel()};
  EXPECT_TRUE(ex.Extract({nan_scan, empty_scan, max_range}).empty());
  EXPECT_TRUE(ex.Extract({}).empty());
  EXPECT_TRUE(MergeScans({nan_scan}, LaserOptions()).empty());
}

TEST(LaserFeatures, BeaconsFromIntensity) {
  Room room;
  const double step = 2 * M_PI / 720;
  auto scan = std::make_shared<mrpt::obs::CObservation2DRangeScan>(
      *test::RoomScan(room, 0, 0, 0, 720, 2 * M_PI - step, true));
  scan->setScanHasIntensity(true);
  for (std::size_t i = 0; i < scan->getScanSize(); ++i) scan->setScanIntensity(i, 0);
  for (std::size_t i = 100; i < 104; ++i) scan->setScanIntensity(i, 200);
  LaserOptions o;
  o.beacon_min_intensity = 100;
  const LaserFeatureExtractor ex(o, UncertaintyModel());
  int beacons = 0;
  for (const auto& f : ex.Extract({scan})) {
    if (f.symbol != 'b') continue;
    ++beacons;
    const double a = -0.5 * scan->aperture + step * 101.5;
    EXPECT_LT(AngularDistance(f.bearing, WrapBearing(a)), 1.0 * kDeg);
    EXPECT_DOUBLE_EQ(f.value, 200.0);
  }
  EXPECT_EQ(beacons, 1);
}

TEST(LaserOptions, ValidateNamesTheKey) {
  LaserOptions o;
  o.corner_min_angle_deg = 120;
  try {
    o.Validate();
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("corner_min_angle_deg"), std::string::npos);
  }
}

}  // namespace
}  // namespace fp
