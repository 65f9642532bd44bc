// Unit tests of the feature extraction (issue 4): laser corners of a synthetic room, camera edges
// and hues of a synthetic panorama, panorama and CSV input checks, the evaluation protocol.
#include <gtest/gtest.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/system/filesystem.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "fp/common/error.h"
#include "fp/evaluation/appearance_histogram.h"
#include "fp/model/fingerprint_builder.h"
#include "fp/pipeline/config.h"
#include "fp/sensors/image_list.h"
#include "fp/sensors/laser_features.h"
#include "fp/sensors/panorama.h"
#include "fp/sensors/vision_features.h"
#include "fp/test/synthetic_panoramas.h"
#include "fp/test/synthetic_scans.h"

namespace fp {
namespace {

constexpr double kDeg = M_PI / 180.0;
using ScanPtr = std::shared_ptr<const mrpt::obs::CObservation2DRangeScan>;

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

TEST(VisionFeatures, EdgesAndHuesOfASyntheticPanoramaAtTheRightAzimuths) {
  const Panorama pano =
      MakePanorama(test::BandAndPatchesPanorama(), PanoramaOptions(), "synthetic");
  const VisionFeatureExtractor ex{VisionOptions(), UncertaintyModel()};
  const auto features = ex.Extract(pano);
  const auto bearing = [&](double column) { return pano.geometry.ColumnToBearing(column, 1024); };
  // Expected edges at the dark band's borders and at the patches' borders.
  const std::vector<double> edge_columns{299.5, 339.5, 599.5, 659.5, 849.5, 909.5};
  int edges = 0;
  for (const auto& f : features) {
    if (f.symbol != 'v') continue;
    ++edges;
    bool near = false;
    for (double c : edge_columns) near |= AngularDistance(f.bearing, bearing(c)) < 1.5 * kDeg;
    EXPECT_TRUE(near) << "spurious edge at " << f.bearing / kDeg << "°";
    EXPECT_GE(f.u, 0.6);
  }
  EXPECT_GE(edges, 2);
  EXPECT_LE(edges, 6);
  bool red = false, blue = false;
  for (const auto& f : features) {
    if (f.symbol == 'A') {
      red = true;
      EXPECT_LT(AngularDistance(f.bearing, bearing(629.5)), 1.5 * kDeg);
      EXPECT_GT(f.value, 0.5);
    } else if (f.symbol == 'K') {
      // BGR (220, 60, 30) has hue ≈ 230.5°: bin floor((230.5 + 11.25) / 22.5) = 10 = 'K'.
      blue = true;
      EXPECT_LT(AngularDistance(f.bearing, bearing(879.5)), 1.5 * kDeg);
    } else {
      EXPECT_EQ(f.symbol, 'v') << "unexpected hue " << f.symbol;
    }
  }
  EXPECT_TRUE(red);
  EXPECT_TRUE(blue);
}

TEST(VisionFeatures, ExposureChangeKeepsTheEdges) {
  // Log-intensity gradients: halving the exposure leaves the edges where they are.
  const cv::Mat bright = test::BandAndPatchesPanorama();
  cv::Mat dark;
  bright.convertTo(dark, -1, 0.5);
  const VisionFeatureExtractor ex{VisionOptions(), UncertaintyModel()};
  const auto a = ex.ExtractEdges(MakePanorama(bright, PanoramaOptions(), "bright"));
  const auto b = ex.ExtractEdges(MakePanorama(dark, PanoramaOptions(), "dark"));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_LT(AngularDistance(a[i].bearing, b[i].bearing), 0.5 * kDeg);
  }
}

TEST(VisionFeatures, UniformImageHasNoFeatures) {
  const cv::Mat grey(512, 1024, CV_8UC3, cv::Scalar(128, 128, 128));
  const VisionFeatureExtractor ex{VisionOptions(), UncertaintyModel()};
  EXPECT_TRUE(ex.Extract(MakePanorama(grey, PanoramaOptions(), "grey")).empty());
}

TEST(Panorama, EquirectangularMustBeTwoToOne) {
  const cv::Mat square(512, 512, CV_8UC3, cv::Scalar(0, 0, 0));
  try {
    MakePanorama(square, PanoramaOptions(), "square.jpg");
    FAIL();
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("square.jpg"), std::string::npos);
    EXPECT_NE(m.find("not 2:1"), std::string::npos);
  }
  EXPECT_THROW(LoadImageFile("/nonexistent/x.jpg"), Error);
}

TEST(Panorama, OmniUnwrapPutsAMarkAtItsBearing) {
  // A red dot at 90° counter-clockwise from image-up (the image's left) on the mirror ring.
  cv::Mat omni(500, 500, CV_8UC3, cv::Scalar(120, 120, 120));
  cv::circle(omni, cv::Point(250 - 150, 250), 12, cv::Scalar(0, 0, 255), cv::FILLED);
  PanoramaOptions o;
  o.projection = PanoramaProjection::kOmni;
  o.omni_inner_radius = 50;
  o.omni_outer_radius = 240;
  const Panorama pano = MakePanorama(omni, o, "omni");
  ASSERT_EQ(pano.image.cols, o.omni_width);
  cv::Mat hsv;
  cv::cvtColor(pano.image, hsv, cv::COLOR_BGR2HSV);
  double best = -1, best_col = -1;
  for (int c = 0; c < pano.image.cols; ++c) {
    double s = cv::sum(hsv.col(c))[1];
    if (s > best) {
      best = s;
      best_col = c;
    }
  }
  EXPECT_LT(AngularDistance(pano.geometry.ColumnToBearing(best_col, pano.image.cols), M_PI / 2),
            2.0 * kDeg);
}

TEST(ImageList, ParsesAndReportsBadLinesWithTheirNumber) {
  const std::string dir = mrpt::system::getTempFileName() + "_csv";
  mrpt::system::createDirectory(dir);
  {
    std::ofstream f(dir + "/ok.csv");
    f << "file,place\n# comment\na.jpg,room1\n/abs/b.png,room2,1,2,0.5\n";
  }
  const auto list = ReadImageList(dir + "/ok.csv");
  ASSERT_EQ(list.size(), 2u);
  EXPECT_NE(list[0].path.find(dir), std::string::npos);
  EXPECT_EQ(list[0].label, "room1");
  EXPECT_EQ(list[1].path, "/abs/b.png");
  ASSERT_TRUE(list[1].pose);
  EXPECT_DOUBLE_EQ(list[1].pose->y, 2.0);
  {
    std::ofstream f(dir + "/bad.csv");
    f << "a.jpg,room1\nb.jpg,room2,1,x,3\n";
  }
  try {
    ReadImageList(dir + "/bad.csv");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:2:"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadImageList(dir + "/missing.csv"), Error);
  mrpt::system::deleteFilesInDirectory(dir, true);
}

TEST(AppearanceHistogram, IdenticalImagesAreClosestAndRotationInvariant) {
  const cv::Mat a = test::BandAndPatchesPanorama();
  cv::Mat rotated;
  cv::hconcat(a.colRange(400, 1024), a.colRange(0, 400), rotated);
  cv::Mat other(512, 1024, CV_8UC3, cv::Scalar(30, 200, 30));
  const cv::Mat ha = AppearanceHistogram(a), hr = AppearanceHistogram(rotated);
  const cv::Mat ho = AppearanceHistogram(other);
  EXPECT_NEAR(HistogramDissimilarity(ha, hr, HistogramDistance::kIntersection), 0.0, 1e-6);
  EXPECT_GT(HistogramDissimilarity(ha, ho, HistogramDistance::kIntersection), 0.5);
  EXPECT_GT(HistogramDissimilarity(ha, ho, HistogramDistance::kChiSquare),
            HistogramDissimilarity(ha, hr, HistogramDistance::kChiSquare));
}

}  // namespace
}  // namespace fp

namespace fp {
namespace {

TEST(ExtractConfig, SampleIniListsTheDefaults) {
  const Config defaults;
  const Config sample = LoadConfig(std::string(FP_SOURCE_DIR) + "/apps/fp-extract/fp-extract.ini");
  EXPECT_EQ(FormatConfig(sample), FormatConfig(defaults));
  // Every key of the sections fp-extract reads is written out in the sample.
  std::ifstream in(std::string(FP_SOURCE_DIR) + "/apps/fp-extract/fp-extract.ini");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::stringstream formatted(FormatConfig(defaults));
  std::string line, section;
  int keys = 0;
  while (std::getline(formatted, line)) {
    if (!line.empty() && line[0] == '[') section = line;
    const auto eq = line.find('=');
    // Sections fp-extract does not read are documented in topo-slam.ini and fp-match.ini.
    if (eq == std::string::npos || section == "[matching]" || section == "[topology]" ||
        section == "[events]" || section == "[localization]" || section == "[mapping]") {
      continue;
    }
    std::string key = line.substr(0, eq);
    key.erase(key.find_last_not_of(" \t") + 1);
    EXPECT_NE(text.find("\n" + key + " ="), std::string::npos) << key << " missing";
    ++keys;
  }
  EXPECT_GT(keys, 50);
}

}  // namespace
}  // namespace fp
