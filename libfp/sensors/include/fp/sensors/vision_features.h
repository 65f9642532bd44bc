// Camera features of one place (paper §2.1; docs/design.md "Features and fingerprints"): vertical
// edges 'v' and hue patches 'A'..'P' from an unwrapped 360° panorama.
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
//  - Appearance (appearance, off by default): each edge carries its signed gradient down the
//    band in appearance_cells equal runs of rows (over its column and the two beside it),
//    scaled to unit length: where along its height the edge is strong and its sign, which the
//    alignment's appearance term (cost_model.h) compares. Hue patches carry none (a mean Lab colour
//    makes real photos recognised worse: docs/results.md "Camera features";
//    docs/design.md "Features and fingerprints").
//  - Lower band (lower_band, off by default; on in apps/fp-extract/photos.ini): the same edges
//    and hue patches, by the same rules, from a second band below the walls (lower_band_low_deg
//    to lower_band_high_deg, −45° to −20°: furniture, the floor's edge and its colours). They are
//    ring 1 of the fingerprint (feature.h), matched apart from the wall band's ring 0
//    (ring_matcher.h): two bands' features at nearly one bearing come in either order, and one
//    string would make the alignment rely on that order (docs/design.md "The lower band";
//    docs/results.md "Camera features").
//  - Band layers (band_layers, 1 by default; 5 in apps/fp-extract/photos.ini): both bands read
//    again moved up and down by band_layer_step_deg steps, each layer's features rings 2k
//    (wall) and 2k+1 (lower) of the fingerprint (feature.h). Which edges a band finds depends
//    on where its edges lie; the layers' costs added are steadier under a change of camera or
//    room than any one band (docs/design.md "Band layers").
// NaiveVisionOptions() switches all of this off (whole image, fixed threshold, no gating) for
// comparison.
#pragma once

#include <memory>
#include <vector>

#include "fp/model/feature.h"
#include "fp/model/uncertainty.h"
#include "fp/sensors/camera_options.h"
#include "fp/sensors/panorama.h"

namespace fp {

class VisionFeatureExtractor {
 public:
  /// Throws fp::Error (from Validate) on invalid options.
  VisionFeatureExtractor(VisionOptions options, UncertaintyModel model);

  /// Edges and hue patches of a panorama, bearings per its geometry, sorted by bearing. With
  /// several bands (lower_band, band_layers) a panorama wider than work_width is shrunk to it
  /// once (ShrinkPanorama) and every band read from that; one band shrinks its own rows.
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
  /// The lower band's extractor (options_.lower_band), shared by copies of this one.
  std::shared_ptr<const VisionFeatureExtractor> lower_;
  /// The extractors of band layers 1, 2, ... (options_.band_layers), each of one layer.
  std::vector<std::shared_ptr<const VisionFeatureExtractor>> layers_;
};

/// How far band layer `layer` moves the bands, in degrees (camera_options.h band_layers): 0 for
/// layer 0, then +step, -step, +2·step, -2·step, ...
double BandLayerOffsetDeg(int layer, double step_deg);

}  // namespace fp
