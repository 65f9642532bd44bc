#include "fp/sensors/panorama.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "fp/common/error.h"
#include "fp/model/feature.h"

namespace fp {
namespace {

constexpr double kDeg = M_PI / 180.0;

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

// Shrinking keeps what each row looks at: a horizontal line at +20° of elevation is at the
// row of +20° in the shrunk image too, equirectangular or cylindrical.
TEST(Panorama, ShrunkItKeepsEveryElevationsRow) {
  for (const PanoramaProjection projection :
       {PanoramaProjection::kEquirectangular, PanoramaProjection::kCylindrical}) {
    PanoramaOptions options;
    options.projection = projection;
    cv::Mat image(600, 1200, CV_8UC3, cv::Scalar(40, 40, 40));
    const Panorama big = MakePanorama(image, options, "big");
    const int line = static_cast<int>(std::lround(big.ElevationToRow(20.0 * kDeg)));
    image.rowRange(line - 3, line + 3).setTo(cv::Scalar(220, 220, 220));
    const Panorama small = ShrinkPanorama(MakePanorama(image, options, "big"), 300);
    ASSERT_EQ(small.image.cols, 300);
    ASSERT_EQ(small.image.rows, 150);
    EXPECT_NEAR(small.ElevationToRow(20.0 * kDeg), big.ElevationToRow(20.0 * kDeg) / 4.0, 1e-9);
    cv::Mat grey;
    cv::cvtColor(small.image, grey, cv::COLOR_BGR2GRAY);
    cv::Point brightest;
    cv::minMaxLoc(grey.col(100), nullptr, nullptr, nullptr, &brightest);
    EXPECT_NEAR(brightest.y + 0.5, small.ElevationToRow(20.0 * kDeg), 1.0);
  }
  // Not wider than the width, or no width: the panorama as it is, never enlarged.
  const Panorama p =
      MakePanorama(cv::Mat(100, 200, CV_8UC3, cv::Scalar(1, 2, 3)), PanoramaOptions(), "p");
  EXPECT_EQ(ShrinkPanorama(p, 200).image.data, p.image.data);
  EXPECT_EQ(ShrinkPanorama(p, 0).image.data, p.image.data);
  EXPECT_EQ(ShrinkPanorama(p, 400).image.cols, 200);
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

}  // namespace
}  // namespace fp
