#include "fp/evaluation/appearance_histogram.h"

#include <opencv2/imgproc.hpp>

#include "fp/common/error.h"

namespace fp {

cv::Mat AppearanceHistogram(const cv::Mat& bgr, const AppearanceHistogramOptions& options) {
  if (bgr.empty() || bgr.type() != CV_8UC3)
    throw Error("appearance histogram: need an 8-bit BGR image");
  if (options.hue_bins < 1 || options.saturation_bins < 1) {
    throw Error("appearance histogram: bin counts must be >= 1");
  }
  cv::Mat hsv;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);  // 8-bit: H in [0, 180), S, V in [0, 256)
  cv::Mat mask;
  cv::inRange(hsv, cv::Scalar(0, 0, options.min_value), cv::Scalar(180, 256, 256), mask);
  const int channels[] = {0, 1};
  const int sizes[] = {options.hue_bins, options.saturation_bins};
  const float hue_range[] = {0.f, 180.f};
  const float sat_range[] = {0.f, 256.f};
  const float* ranges[] = {hue_range, sat_range};
  cv::Mat hist;
  cv::calcHist(&hsv, 1, channels, mask, hist, 2, sizes, ranges);
  const double total = cv::sum(hist)[0];
  if (total > 0) hist /= total;
  return hist;
}

double HistogramDissimilarity(const cv::Mat& a, const cv::Mat& b, HistogramDistance distance) {
  if (distance == HistogramDistance::kIntersection) {
    return 1.0 - cv::compareHist(a, b, cv::HISTCMP_INTERSECT);
  }
  return cv::compareHist(a, b, cv::HISTCMP_CHISQR_ALT);
}

}  // namespace fp
