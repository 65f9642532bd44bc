#include "fp/evaluation/fourier_signature.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "fp/common/error.h"
#include "fp/evaluation/rankers.h"
#include "fp/model/feature.h"
#include "fp/sensors/panorama.h"

namespace fp {
namespace {

// A smooth random 2:1 scene (seeded), so that every band has structure at every azimuth.
cv::Mat RandomScene(int seed) {
  cv::Mat noise(256, 512, CV_8UC3);
  cv::RNG rng(static_cast<uint64_t>(seed));
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  cv::Mat smooth;
  cv::GaussianBlur(noise, smooth, cv::Size(0, 0), 6.0);
  cv::normalize(smooth, smooth, 0, 255, cv::NORM_MINMAX);
  return smooth;
}

// The scene seen after turning the camera: column c of the result is column c − shift of the
// input (circular), i.e. what was at column c is now at column c + shift.
cv::Mat Rolled(const cv::Mat& image, int shift) {
  cv::Mat out;
  const int w = image.cols, s = ((shift % w) + w) % w;
  if (s == 0) return image.clone();
  cv::hconcat(image.colRange(w - s, w), image.colRange(0, w - s), out);
  return out;
}

Panorama Make(const cv::Mat& image, int direction = +1) {
  PanoramaOptions options;
  options.direction = direction;
  return MakePanorama(image, options, "test");
}

TEST(FourierSignature, MagnitudesAreRotationInvariantAndTellPlacesApart) {
  const cv::Mat scene = RandomScene(1);
  const auto a = FourierSignature(Make(scene));
  const FourierSignatureOptions defaults;
  ASSERT_EQ(a.size(), 2u * defaults.bands * defaults.coefficients);
  const auto turned = FourierSignature(Make(Rolled(scene, 137)));
  const auto other = FourierSignature(Make(RandomScene(2)));
  const double same = FourierSignatureDistance(a, turned, defaults.coefficients);
  const double different = FourierSignatureDistance(a, other, defaults.coefficients);
  EXPECT_LT(same, 1e-3 * different);
  EXPECT_GT(different, 0.0);
  EXPECT_EQ(FourierSignatureDistance(a, {}, defaults.coefficients),
            std::numeric_limits<double>::infinity());
  EXPECT_THROW(FourierSignatureDistance(a, std::vector<float>(a.begin(), a.end() - 2), 16), Error);
}

TEST(FourierSignature, PhasesGiveTheHeadingInTheMatchersConvention) {
  // Heading = query phi − reference phi: the turn that moves every bearing of the reference
  // by −heading. With the camera's geometry, a feature at column c of the reference is at
  // column c + shift of the query, so heading = bearing(c) − bearing(c + shift).
  const cv::Mat scene = RandomScene(3);
  for (const int direction : {+1, -1}) {
    const Panorama ref = Make(scene, direction);
    const auto r = FourierSignature(ref);
    for (const int shift : {0, 37, 256, 400, -90}) {
      const Panorama query = Make(Rolled(scene, shift), direction);
      const double expected = query.geometry.ColumnToBearing(100.0, 512) -
                              query.geometry.ColumnToBearing(100.0 + shift, 512);
      const double heading = FourierSignatureHeading(FourierSignature(query), r, 16);
      EXPECT_LT(AngularDistance(heading, expected), 0.5 * M_PI / 180.0)
          << "direction " << direction << " shift " << shift << ": " << heading;
    }
  }
}

TEST(FourierSignature, ItsRankerFillsTheHeadingColumnAsTheMatchersDo) {
  // Two places; each query is its place turned by a known heading, with the poses saying so.
  std::vector<Fingerprint> refs(2), queries(2);
  std::vector<std::vector<float>> ref_sigs, query_sigs;
  const int shifts[2] = {64, -150};
  for (int i = 0; i < 2; ++i) {
    const cv::Mat scene = RandomScene(10 + i);
    const Panorama ref = Make(scene), query = Make(Rolled(scene, shifts[i]));
    refs[i].label = queries[i].label = "place" + std::to_string(i);
    refs[i].pose = Pose2D{0, 0, 0.3};
    queries[i].pose = Pose2D{0, 0,
                             0.3 + ref.geometry.ColumnToBearing(0.0, 512) -
                                 ref.geometry.ColumnToBearing(shifts[i], 512)};
    ref_sigs.push_back(FourierSignature(ref));
    query_sigs.push_back(FourierSignature(query));
  }
  const RecognitionResult r =
      EvaluateRecognition("fourier", refs, queries, FourierSignatureRanker(ref_sigs, query_sigs));
  EXPECT_EQ(r.right, 2);
  EXPECT_EQ(r.heading_samples, 2);
  EXPECT_LT(r.heading_error_mean_deg, 0.5);
}

TEST(FourierSignature, InvalidOptionsAreErrors) {
  const Panorama p = Make(RandomScene(4));
  FourierSignatureOptions o;
  o.bands = 0;
  EXPECT_THROW(FourierSignature(p, o), Error);
  o = {};
  o.coefficients = 1000;
  EXPECT_THROW(FourierSignature(p, o), Error);
  o = {};
  o.low_deg = 10.0;
  o.high_deg = 5.0;
  EXPECT_THROW(FourierSignature(p, o), Error);
}

}  // namespace
}  // namespace fp
