// Camera features of a synthetic panorama: vertical edges and hue patches at their azimuths.
#include "fp/sensors/vision_features.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>
#include <vector>

#include "fp/common/error.h"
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

TEST(VisionFeatures, EdgeAppearanceIsItsSignedProfileDownTheBand) {
  const Panorama pano =
      MakePanorama(test::BandAndPatchesPanorama(), PanoramaOptions(), "synthetic");
  VisionOptions on;
  on.appearance = true;
  const VisionFeatureExtractor ex{on, UncertaintyModel()};
  const auto bearing = [&](double column) { return pano.geometry.ColumnToBearing(column, 1024); };
  const float even = 1.0f / std::sqrt(12.0f);  // a full-height edge: every cell alike
  int borders = 0;
  for (const auto& f : ex.Extract(pano)) {
    if (f.symbol != 'v') {
      EXPECT_TRUE(f.appearance.empty()) << f.symbol;  // hue patches carry none
      continue;
    }
    ASSERT_EQ(f.appearance.size(), 12u);
    double norm = 0.0;
    for (int k = 0; k < 12; ++k) norm += f.appearance[k] * f.appearance[k];
    EXPECT_NEAR(norm, 1.0, 1e-5);
    // The dark band (columns 300-339) spans the whole height: into it the gradient is negative
    // in every cell, out of it positive.
    const bool into = AngularDistance(f.bearing, bearing(299.5)) < 1.5 * kDeg;
    const bool out = AngularDistance(f.bearing, bearing(339.5)) < 1.5 * kDeg;
    if (!into && !out) continue;
    ++borders;
    for (int k = 0; k < 12; ++k) EXPECT_NEAR(f.appearance[k], into ? -even : even, 0.02f);
  }
  EXPECT_EQ(borders, 2);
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

// An equirectangular 1024 × 512 grey image with a dark block over the wall band's elevations
// (−15°…+25°) at columns 300–339 and another over the lower band's (−45°…−20°) at 600–699.
cv::Mat WallAndLowerBlocks() {
  cv::Mat image(512, 1024, CV_8UC3, cv::Scalar(150, 150, 150));
  const auto row = [](double elevation_deg) {
    return static_cast<int>(std::lround(256 - elevation_deg / 180.0 * 512));
  };
  image(cv::Rect(300, row(25), 40, row(-15) - row(25))).setTo(cv::Scalar(40, 40, 40));
  image(cv::Rect(600, row(-20), 100, row(-45) - row(-20))).setTo(cv::Scalar(40, 40, 40));
  return image;
}

TEST(VisionFeatures, TheLowerBandsFeaturesAreRingOne) {
  const Panorama pano = MakePanorama(WallAndLowerBlocks(), PanoramaOptions(), "blocks");
  const auto bearing = [&](double column) { return pano.geometry.ColumnToBearing(column, 1024); };
  const auto near_any = [&](const Feature& f, std::vector<double> columns) {
    bool near = false;
    for (double c : columns) near |= AngularDistance(f.bearing, bearing(c)) < 1.5 * kDeg;
    return near;
  };
  VisionOptions on;
  on.lower_band = true;
  int wall = 0, lower = 0;
  for (const Feature& f : VisionFeatureExtractor(on, UncertaintyModel()).Extract(pano)) {
    ASSERT_EQ(f.symbol, 'v');
    if (f.ring == 0) {
      ++wall;
      EXPECT_TRUE(near_any(f, {299.5, 339.5})) << f.bearing / kDeg;
    } else {
      ++lower;
      EXPECT_EQ(f.ring, 1);
      EXPECT_TRUE(near_any(f, {599.5, 699.5})) << f.bearing / kDeg;
    }
  }
  EXPECT_EQ(wall, 2);
  EXPECT_EQ(lower, 2);
  // Off (the default): the wall band's edges only.
  for (const Feature& f :
       VisionFeatureExtractor(VisionOptions(), UncertaintyModel()).Extract(pano)) {
    EXPECT_EQ(f.ring, 0);
    EXPECT_TRUE(near_any(f, {299.5, 339.5})) << f.bearing / kDeg;
  }
  // The lower band must lie below the wall band.
  on.lower_band_high_deg = -10.0;
  EXPECT_THROW(VisionFeatureExtractor(on, UncertaintyModel()), Error);
}

// Dark and light blocks at many elevations and bearings, so that every band finds features.
cv::Mat BlocksAtManyElevations() {
  cv::Mat image(512, 1024, CV_8UC3, cv::Scalar(150, 150, 150));
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> x(0, 1000), y(60, 450), size(8, 60), grey(20, 240);
  for (int k = 0; k < 60; ++k) {
    const cv::Rect r(x(rng), y(rng), size(rng), size(rng));
    const int g = grey(rng);
    image(r & cv::Rect(0, 0, 1024, 512)).setTo(cv::Scalar(g, g * 0.8, g * 0.6));
  }
  return image;
}

// The extractor works at work_width whatever the photo's size: a photo with each pixel doubled
// (an area shrink by 2 gives the photo back exactly) has the photo's features, with the
// photos' kind of camera (appearances, the lower band, band layers: every band from the one
// shrunk image).
TEST(VisionFeatures, APhotoWiderThanTheWorkWidthHasTheFeaturesOfItsShrinkToIt) {
  const cv::Mat image = BlocksAtManyElevations();
  cv::Mat doubled;
  cv::resize(image, doubled, cv::Size(2 * image.cols, 2 * image.rows), 0, 0, cv::INTER_NEAREST);
  VisionOptions options;
  options.appearance = true;
  options.lower_band = true;
  options.band_layers = 5;
  options.work_width = image.cols;
  const VisionFeatureExtractor extractor(options, UncertaintyModel());
  const std::vector<Feature> want =
      extractor.Extract(MakePanorama(image, PanoramaOptions(), "photo"));
  ASSERT_GE(want.size(), 20u);
  EXPECT_EQ(extractor.Extract(MakePanorama(doubled, PanoramaOptions(), "doubled")), want);
}

// Rings 2k and 2k + 1 of a camera of band layers are what one layer gives with both bands moved
// by BandLayerOffsetDeg(k): 0, +step, -step, +2 step, -2 step.
TEST(VisionFeatures, EachBandLayerIsTheBandsMovedByItsOffset) {
  EXPECT_EQ(BandLayerOffsetDeg(0, 3.0), 0.0);
  EXPECT_EQ(BandLayerOffsetDeg(1, 3.0), 3.0);
  EXPECT_EQ(BandLayerOffsetDeg(2, 3.0), -3.0);
  EXPECT_EQ(BandLayerOffsetDeg(3, 3.0), 6.0);
  EXPECT_EQ(BandLayerOffsetDeg(4, 3.0), -6.0);
  const Panorama pano = MakePanorama(BlocksAtManyElevations(), PanoramaOptions(), "blocks");
  VisionOptions one;
  one.appearance = true;
  one.lower_band = true;
  VisionOptions layered = one;
  layered.band_layers = 5;
  layered.band_layer_step_deg = 3.0;
  const std::vector<Feature> all =
      VisionFeatureExtractor(layered, UncertaintyModel()).Extract(pano);
  for (int layer = 0; layer < 5; ++layer) {
    VisionOptions moved = one;
    const double shift = BandLayerOffsetDeg(layer, 3.0);
    moved.band_low_deg += shift;
    moved.band_high_deg += shift;
    moved.lower_band_low_deg += shift;
    moved.lower_band_high_deg += shift;
    std::vector<Feature> want = VisionFeatureExtractor(moved, UncertaintyModel()).Extract(pano);
    for (Feature& f : want) f.ring = static_cast<std::uint8_t>(BandRing(layer, f.ring == 1));
    std::vector<Feature> got;
    for (const Feature& f : all) {
      if (RingLayer(f.ring) == layer) got.push_back(f);
    }
    EXPECT_EQ(got, want) << "layer " << layer;
    int wall = 0, lower = 0;
    for (const Feature& f : got) (IsLowerBandRing(f.ring) ? lower : wall) += 1;
    EXPECT_GE(wall, 3) << "layer " << layer;
    EXPECT_GE(lower, 3) << "layer " << layer;
  }
  // The outermost layer must stay inside the image: +4 steps of 20° takes 25° past 90°.
  layered.band_layers = 9;
  layered.band_layer_step_deg = 20.0;
  try {
    VisionFeatureExtractor(layered, UncertaintyModel());
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("band_layers"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("outside (-90, 90)"), std::string::npos) << e.what();
  }
  layered.band_layers = kMaxBandLayers + 1;
  layered.band_layer_step_deg = 1.0;
  EXPECT_THROW(VisionFeatureExtractor(layered, UncertaintyModel()), Error);
}

}  // namespace
}  // namespace fp
