#include "fp/evaluation/appearance_histogram.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "fp/test/synthetic_panoramas.h"

namespace fp {
namespace {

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
