// The uncertainty model of paper §3: u, the probability that a perceived feature is there again
// when the robot passes by, from the value the feature was extracted with.
//
// For edges, hues and corners (and segment ends, which share the corners' bounds) u is
// piecewise linear in the extraction value:
//   u = min                                               if value <= low_bound
//   u = min + (value - low)/(high - low) * (max - min)    if low_bound < value < high_bound
//   u = max                                               if value >= high_bound
// with min = 0.6 and max = 0.99 by default (paper §3). Beacons get a fixed high u (they are
// "detected all the times"); a virtual feature 'f' gets the mean of its corner's and its
// edge's u; an empty-space feature 'n' gets a u proportional to the angular gap it fills.
// Bounds can be set per extraction (edges: low = the gradient threshold, high = threshold +
// mean gradient) or fitted from experience by fp-calibrate.
#pragma once

#include <string>

#include "fp/common/option_table.h"
#include "fp/model/feature.h"

namespace fp {

/// The bounds of one feature type's piecewise-linear u(value).
struct UncertaintyBounds {
  double low_bound = 0.0;
  double high_bound = 1.0;
  double min_u = 0.6;
  double max_u = 0.99;

  /// u for an extraction value (see the file comment). Precondition: IsValid().
  double Evaluate(double value) const;

  /// low < high, 0 <= min <= max <= 1, all finite.
  bool IsValid() const;

  friend bool operator==(const UncertaintyBounds& a, const UncertaintyBounds& b) {
    return a.low_bound == b.low_bound && a.high_bound == b.high_bound && a.min_u == b.min_u &&
           a.max_u == b.max_u;
  }
};

/// All feature types' uncertainty parameters; loads from and saves to the INI section
/// [uncertainty] (keys: edge_low_bound, edge_high_bound, edge_min, edge_max, the same with
/// hue_ and corner_, beacon_u, empty_gap_for_max_deg, empty_max_u). See apps/*/sample config files.
class UncertaintyModel : public TableOptions<UncertaintyModel> {
 public:
  static constexpr const char* kSection = "uncertainty";

  /// Vertical edges: extraction value = horizontal gradient (grey levels per pixel).
  UncertaintyBounds edge{20.0, 60.0, 0.6, 0.99};
  /// Hue patches: extraction value = mean saturation of the patch, in [0, 1].
  UncertaintyBounds hue{0.3, 0.7, 0.6, 0.99};
  /// Corners and segment ends: extraction value = distance from the robot (m), as in §3.
  UncertaintyBounds corner{0.5, 3.0, 0.6, 0.99};
  /// Beacons: fixed.
  double beacon_u = 0.99;
  /// Empty space: u = empty_max_u * min(1, gap / empty_gap_for_max_deg), where gap is the whole
  /// angular gap (degrees) between the two features that the 'n' features fill. A small gap is
  /// uncertain because bearing noise of a few degrees adds or removes its 'n'.
  double empty_gap_for_max_deg = 90.0;
  double empty_max_u = 0.99;

  /// u of a feature of symbol `symbol` extracted with `value`. For 'n', `value` is the gap in
  /// radians. Throws fp::Error for 'f' (use Virtual()) and for invalid symbols.
  double ForFeature(char symbol, double value) const;

  /// u of a virtual feature: the mean of its corner's and its edge's u (§3).
  static double Virtual(double u_corner, double u_edge) { return 0.5 * (u_corner + u_edge); }

  /// u of an empty-space feature filling an angular gap of `gap_radians`.
  double Empty(double gap_radians) const;

  /// The bounds used for a type with a piecewise-linear u (edge, hue, corner, segment end);
  /// nullptr for the others.
  const UncertaintyBounds* BoundsFor(FeatureType type) const;
  UncertaintyBounds* BoundsFor(FeatureType type);

  /// Throws fp::Error naming the INI key of the first invalid parameter.
  void Validate() const;

  /// Its INI keys, which TableOptions loads strictly and saves exactly.
  static const OptionTable<UncertaintyModel>& Table();

  friend bool operator==(const UncertaintyModel& a, const UncertaintyModel& b) {
    return a.edge == b.edge && a.hue == b.hue && a.corner == b.corner && a.beacon_u == b.beacon_u &&
           a.empty_gap_for_max_deg == b.empty_gap_for_max_deg && a.empty_max_u == b.empty_max_u;
  }
};

}  // namespace fp
