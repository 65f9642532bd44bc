// Camera features of a synthetic panorama: vertical edges and hue patches at their azimuths.
#include "fp/sensors/vision_features.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fp/sensors/panorama.h"
#include "fp/test/synthetic_panoramas.h"

namespace fp {
namespace {

constexpr double kDeg = M_PI / 180.0;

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

TEST(VisionFeatures, AppearancesDescribeEachSide) {
  const Panorama pano =
      MakePanorama(test::BandAndPatchesPanorama(), PanoramaOptions(), "synthetic");
  VisionOptions o;
  o.appearance = true;
  const VisionFeatureExtractor ex{o, UncertaintyModel()};
  const auto bearing = [&](double column) { return pano.geometry.ColumnToBearing(column, 1024); };
  bool left_border = false, red = false;
  for (const auto& f : ex.Extract(pano)) {
    if (f.symbol == 'v') {
      ASSERT_EQ(f.appearance.size, 6);  // Lab of one side, then of the other
      // The dark band (columns 300-339) is darker than the grey around it: at its first border
      // the side at higher columns is the darker one.
      if (AngularDistance(f.bearing, bearing(299.5)) < 1.5 * kDeg) {
        left_border = true;
        EXPECT_GT(f.appearance.values[0], f.appearance.values[3] + 10.0f);
      }
    } else {
      ASSERT_EQ(f.appearance.size, 3);  // the patch's mean Lab
      if (f.symbol == 'A') {
        red = true;
        EXPECT_GT(f.appearance.values[1], 20.0f);  // a*: red
      }
    }
  }
  EXPECT_TRUE(left_border);
  EXPECT_TRUE(red);
  // Off (the default): no appearance at all.
  for (const auto& f : VisionFeatureExtractor(VisionOptions(), UncertaintyModel()).Extract(pano)) {
    EXPECT_TRUE(f.appearance.empty());
  }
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

}  // namespace
}  // namespace fp
