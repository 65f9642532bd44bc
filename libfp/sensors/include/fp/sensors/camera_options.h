// The camera's options (INI sections [panorama] and [camera]), apart from the code that uses
// them so that fp::Config does not pull OpenCV into every tool: how an image becomes a 360°
// panorama (fp/panorama.h) and how edges and hue patches are extracted from it
// (fp/vision_features.h, whose file comment explains every rule).
#pragma once

#include <string>

#include "fp/common/option_table.h"

namespace fp {

enum class PanoramaProjection { kEquirectangular, kCylindrical, kOmni };

/// INI section [panorama].
struct PanoramaOptions : public TableOptions<PanoramaOptions> {
  static constexpr const char* kSection = "panorama";
  /// "equirectangular", "cylindrical" or "omni" (key projection).
  PanoramaProjection projection = PanoramaProjection::kEquirectangular;
  /// Bearing of the centre column (degrees, counter-clockwise from the robot's front).
  double azimuth_offset_deg = 0.0;
  /// +1: columns turn clockwise (ordinary photos); -1: counter-clockwise.
  int direction = +1;
  /// Equirectangular input must be 2:1 within this relative tolerance.
  double aspect_tolerance = 0.02;
  /// Cylindrical: row of the horizon as a fraction of the height (0.5 = middle).
  double horizon_fraction = 0.5;
  /// Omni: mirror centre in pixels (negative: the image centre), radii in pixels, and the
  /// elevations (degrees) the inner and outer radius look at.
  double omni_center_x = -1.0;
  double omni_center_y = -1.0;
  double omni_inner_radius = 40.0;
  double omni_outer_radius = 230.0;
  double omni_inner_elevation_deg = -40.0;
  double omni_outer_elevation_deg = 30.0;
  /// Omni: width of the unwrapped panorama (its height follows from the elevation span).
  int omni_width = 1024;

  /// Throws fp::Error naming the key of an invalid value.
  void Validate() const;
  /// Its INI keys, which TableOptions loads strictly and saves exactly.
  static const OptionTable<PanoramaOptions>& Table();
};

/// INI section [camera].
struct VisionOptions : public TableOptions<VisionOptions> {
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
  /// ... but never more than this (1 = no cap): in a room of coloured walls the median is
  /// high, and a saturation above the cap is colour whatever the room. Off by default: a cap helps
  /// brightly painted rooms but costs the real 360° photos much of their recognition
  /// (docs/results.md "Camera features").
  double hue_saturation_cap = 1.0;
  double hue_min_value = 0.12;
  double hue_max_value = 0.97;
  double hue_column_fraction = 0.2;
  double hue_merge_gap_deg = 2.0;
  double hue_min_width_deg = 4.0;
  int hue_max = 10;
  /// Appearance of each edge (feature.h; matched per cost_model.h): its signed gradient down
  /// the band in appearance_cells runs of rows, scaled to unit length (vision_features.h).
  /// Off by default: on the real photos it helps on average over bands but not at the default band
  /// (docs/results.md "Camera features"; docs/design.md "Features and fingerprints").
  bool appearance = false;
  int appearance_cells = 12;
  /// A second band below the wall band (lower_band_low_deg to lower_band_high_deg, at most
  /// band_low_deg): its edges and hue patches, by the same rules and with the same symbols,
  /// are the fingerprint's ring 1 (feature.h), matched apart from the wall band's ring 0.
  /// Off by default (vision_features.h says what it sees and why).
  bool lower_band = false;
  double lower_band_low_deg = -45.0;
  double lower_band_high_deg = -20.0;
  /// Band layers (1 to kMaxBandLayers, feature.h): the wall band and the lower band are also
  /// read with both moved by ±band_layer_step_deg, ±2·band_layer_step_deg, ... (layer k > 0 is
  /// moved up by ⌈k/2⌉ steps when k is odd, down by k/2 when even), each layer's two bands
  /// rings 2k and 2k+1 of the fingerprint, matched apart and added (ring_matcher.h). 1 (the
  /// default): the bands as given. Why: at one band which features are found depends on that band
  /// (moving it by 1° changes the right share on real photos a lot:
  /// docs/results.md "Camera features"), and a room's walls seen from another spot stand at other
  /// elevations; several layers average that out (docs/design.md "Band layers").
  int band_layers = 1;
  double band_layer_step_deg = 2.0;

  /// Throws fp::Error naming the key of an invalid value.
  void Validate() const;
  /// Its INI keys, which TableOptions loads strictly and saves exactly.
  static const OptionTable<VisionOptions>& Table();
};

/// The naive extractor, for comparison: whole image, grey levels, |gradient|, fixed threshold,
/// no white balance, weak gating, no density limits.
VisionOptions NaiveVisionOptions();

}  // namespace fp
