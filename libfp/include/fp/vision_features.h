// Camera features of one place (paper §2.1, DESIGN.md §3): vertical edges 'v' and hue patches
// 'A'..'P' from an unwrapped 360° panorama.
//
// Real photographs (exposure changes, lamps, bright floors, textured ceilings, equipment) flood
// a naive extractor with spurious features, so the rules below are robust by construction:
//  - Wall band: only rows between band_low_deg and band_high_deg of elevation are used; the
//    floor and ceiling are where most texture and lamps are, while the walls' vertical
//    structure and colours are what persists (the paper's camera looks at the horizon band).
//  - Vertical edges: the horizontal Sobel gradient of the LOG intensity (a ratio edge:
//    invariant to a global exposure change; multiplied by 64 to keep grey-level-like units),
//    summed with its SIGN along each column of the band ("integrated along columns", §2.1):
//    a real vertical edge has one sign over its height, texture cancels out. The threshold
//    adapts to the image: median + edge_mad_factor · MAD of the column profile (never below
//    edge_min_threshold); local maxima wider than edge_nms_deg survive; at most edge_max
//    strongest are kept. u: low bound = the threshold, high bound = threshold + mean
//    gradient (paper §3), value = the column gradient.
//  - Hue patches: grey-world white balance of the band (removes the light's colour cast),
//    HSV; a pixel votes for one of 16 hue bins ('A' centred on red) when its saturation is at
//    least hue_min_saturation and its value is in [hue_min_value, hue_max_value] (dark and
//    blown-out pixels have no reliable hue). A column takes its dominant bin when that bin
//    holds at least hue_column_fraction of the band's pixels; runs of columns with one bin,
//    bridged over gaps up to hue_merge_gap_deg, at least hue_min_width_deg wide, are patches.
//    At most hue_max patches (largest first). value = the patch's mean saturation (u per
//    uncertainty.h's hue bounds). A wide patch is reported once, at its centre.
// NaiveVisionOptions() switches all of this off (whole image, fixed threshold, no gating) for
// comparison.
#pragma once

#include <mrpt/config/CLoadableOptions.h>

#include <vector>

#include "fp/feature.h"
#include "fp/panorama.h"
#include "fp/uncertainty.h"

namespace fp {

/// INI section [camera].
struct VisionOptions : public mrpt::config::CLoadableOptions {
  static constexpr const char* kSection = "camera";
  /// Elevation band (degrees, up > 0) the features are extracted from.
  double band_low_deg = -15.0;
  double band_high_deg = 25.0;
  /// Columns are processed at this width (the panorama is resized; 0 = as is).
  int work_width = 512;
  bool vertical_edges = true;
  bool hue_patches = true;
  /// Edges: gradient of log intensity (exposure invariant) instead of grey levels.
  bool log_intensity = true;
  /// Edges: sum the signed gradient along the column (texture cancels) instead of |gradient|.
  bool signed_column_sum = true;
  /// Edges: adaptive threshold median + edge_mad_factor·MAD; false: edge_min_threshold alone.
  bool adaptive_threshold = true;
  double edge_mad_factor = 7.0;
  double edge_min_threshold = 4.0;
  double edge_nms_deg = 3.0;
  int edge_max = 20;
  /// Hues: grey-world white balance before HSV.
  bool white_balance = false;
  double hue_min_saturation = 0.08;
  /// Adaptive saturation gate: a pixel must also reach this multiple of the band's median
  /// saturation (0 = off), so colour that stands out of a grey room counts, a tinted room's
  /// ubiquitous tint does not.
  double hue_relative_saturation = 1.5;
  double hue_min_value = 0.12;
  double hue_max_value = 0.97;
  double hue_column_fraction = 0.2;
  double hue_merge_gap_deg = 2.0;
  double hue_min_width_deg = 4.0;
  int hue_max = 10;

  /// Throws fp::Error naming the key of an invalid value.
  void Validate() const;
  void loadFromConfigFile(const mrpt::config::CConfigFileBase& source,
                          const std::string& section) override;
  void saveToConfigFile(mrpt::config::CConfigFileBase& target,
                        const std::string& section) const override;
};

/// The naive extractor, for comparison: whole image, grey levels, |gradient|, fixed threshold,
/// no white balance, weak gating, no density limits.
VisionOptions NaiveVisionOptions();

class VisionFeatureExtractor {
 public:
  /// Throws fp::Error (from Validate) on invalid options.
  VisionFeatureExtractor(VisionOptions options, UncertaintyModel model);

  /// Edges and hue patches of a panorama, bearings per its geometry, sorted by bearing.
  std::vector<Feature> Extract(const Panorama& panorama) const;
  /// Only the vertical edges.
  std::vector<Feature> ExtractEdges(const Panorama& panorama) const;
  /// Only the hue patches.
  std::vector<Feature> ExtractHues(const Panorama& panorama) const;

  const VisionOptions& options() const { return options_; }

 private:
  /// The band of the panorama at the working width (8-bit BGR).
  cv::Mat Band(const Panorama& panorama) const;

  VisionOptions options_;
  UncertaintyModel model_;
};

}  // namespace fp
