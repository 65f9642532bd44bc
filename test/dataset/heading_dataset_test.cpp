// Headings on real photos (label "dataset"): a 360° photo whose columns are rolled by a known
// angle is the same place seen with the robot turned by that angle, so global alignment with
// uncertainty of the rolled photo's fingerprint against the photo's own must give that angle
// back as its heading. Over every shared real photo (docs/design.md "Data and evaluation")
// and several angles, the median error must stay below 3°, with the robot camera's defaults and
// with the photos' profile (what fp-extract --images uses). Skipped when the photos are absent.
#include <gtest/gtest.h>
#include <mrpt/system/filesystem.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>

#include "fp/matching/matcher.h"
#include "fp/pipeline/config.h"
#include "fp/sensors/image_list.h"
#include "fp/sensors/panorama.h"
#include "fp/sensors/place_extractor.h"

namespace fp {
namespace {

constexpr double kDeg = M_PI / 180.0;
const std::string kPanoramas = std::string(FP_SHARED_DIR) + "/datasets/panoramas/labels.csv";

// The image with its columns moved `shift` columns to the right (circularly): what a camera
// turned by that many columns sees.
cv::Mat RollColumns(const cv::Mat& image, int shift) {
  if (shift == 0) return image.clone();
  cv::Mat rolled;
  cv::hconcat(image.colRange(image.cols - shift, image.cols), image.colRange(0, image.cols - shift),
              rolled);
  return rolled;
}

// Every shared photo rolled by four angles, fingerprinted with `cfg`: the median heading error.
void ExpectTurnsBack(const Config& cfg, const char* name) {
  const PlaceExtractor extractor(cfg.Extraction());
  const auto matcher = MakeMatcher(MatcherKind::kGlobalAlignmentWithUncertainty, cfg.matching);
  std::vector<double> errors_deg;
  for (const ImageListEntry& e : ReadImageList(kPanoramas)) {
    const cv::Mat image = LoadImageFile(e.path);
    const Panorama original = MakePanorama(image, cfg.panorama, e.path);
    const Fingerprint reference = extractor.FromPanorama(original);
    for (double angle_deg : {37.0, 90.0, 180.0, 271.0}) {
      const int w = image.cols;
      const int shift = static_cast<int>(std::lround(angle_deg / 360.0 * w)) % w;
      const Panorama turned = MakePanorama(RollColumns(image, shift), cfg.panorama, e.path);
      // A feature at column c of the photo is at column c + shift of the rolled one; the
      // heading is bearing(reference) - bearing(query), the same for every column.
      const double truth = WrapBearing(original.geometry.ColumnToBearing(0.0, w) -
                                       original.geometry.ColumnToBearing(shift, w));
      const MatchResult m = matcher->Match(reference, extractor.FromPanorama(turned));
      errors_deg.push_back(AngularDistance(m.heading, truth) / kDeg);
    }
  }
  ASSERT_EQ(errors_deg.size(), 48u * 4u);
  std::sort(errors_deg.begin(), errors_deg.end());
  const double median = errors_deg[errors_deg.size() / 2];
  const auto within = [&](double deg) {
    return std::count_if(errors_deg.begin(), errors_deg.end(), [&](double x) { return x < deg; });
  };
  std::printf(
      "%s: headings of %zu rolled photos: median error %.2f°, %ld within 3°, %ld within 10°, "
      "largest %.1f°\n",
      name, errors_deg.size(), median, static_cast<long>(within(3.0)),
      static_cast<long>(within(10.0)), errors_deg.back());
  EXPECT_LT(median, 3.0) << name;
}

TEST(RealPhotoHeadings, RolledPhotosGiveTheirTurnBack) {
  if (!mrpt::system::fileExists(kPanoramas)) GTEST_SKIP() << kPanoramas << " not available";
  ExpectTurnsBack(Config(), "robot camera's defaults");
}

// What fp-extract --images gives: two rings, the heading from ring 0's alignment.
TEST(RealPhotoHeadings, RolledPhotosGiveTheirTurnBackWithThePhotosProfile) {
  if (!mrpt::system::fileExists(kPanoramas)) GTEST_SKIP() << kPanoramas << " not available";
  ASSERT_TRUE(PhotosProfile().camera.lower_band);
  ExpectTurnsBack(PhotosProfile(), "photos' profile");
}

}  // namespace
}  // namespace fp
