// The appearance baseline the fingerprints are measured against: a rotation-invariant
// hue–saturation histogram of the whole panorama (Ulrich & Nourbakhsh, "Appearance-based place
// recognition for topological localization", ICRA 2000). A histogram ignores where colours
// are, so it is invariant to the robot's heading, as a fingerprint matched over all rotations
// is; it has no geometry, which is what fingerprints add. Built with cv::calcHist, compared
// with cv::compareHist.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace fp {

struct AppearanceHistogramOptions {
  int hue_bins = 16;
  int saturation_bins = 8;
  /// Pixels darker than this value (0..255) have no reliable hue and are left out.
  int min_value = 20;
};

enum class HistogramDistance { kIntersection, kChiSquare };

/// The normalised (sum 1) H×S histogram of an 8-bit BGR image. Throws fp::Error for an empty
/// image or invalid bin counts.
cv::Mat AppearanceHistogram(const cv::Mat& bgr, const AppearanceHistogramOptions& options = {});

/// Dissimilarity of two histograms, lower = more alike: 1 − intersection (in [0, 1]) or the
/// symmetric χ² (cv::HISTCMP_CHISQR_ALT).
double HistogramDissimilarity(const cv::Mat& a, const cv::Mat& b, HistogramDistance distance);

}  // namespace fp
