// Map update of one node's fingerprint from an observation (paper §5, after Tomatis et al.
// 2003), applied only while the robot is sure where it is. The observation is aligned with the
// node's fingerprint (global alignment with uncertainty, best rotation); along the path:
//   - a map feature aligned with an observed feature of the same symbol is re-observed: its u
//     becomes the mean of both u, its value the mean of both values, its bearing the circular
//     mean of both (the observed one turned into the node's frame by the match heading);
//   - a map feature skipped, or aligned with a different symbol, was expected but not seen:
//     its u decreases by `unseen_u_decrease`; below `min_u` it is deleted;
//   - an observed feature skipped, or aligned with a different symbol, is new: it is added at
//     its bearing turned into the node's frame, with its own u.
// The result is re-sorted by bearing.
#pragma once

#include "fp/common/option_table.h"
#include "fp/matching/matcher.h"
#include "fp/model/fingerprint.h"

namespace fp {

/// INI section [mapping].
struct MapUpdateOptions : public TableOptions<MapUpdateOptions> {
  static constexpr const char* kSection = "mapping";
  double unseen_u_decrease = 0.1;
  double min_u = 0.3;
  /// "A place not in the map" is as likely as a match of this cost per feature of the event,
  /// exp(−d·n/τ) (topo_slam.cpp NewPlaceLogLikelihood; pomdp.h NewPlaceLikelihood): alone with
  /// `fixed`, as new_place_prior_count places of the map average with `map_average`. In the
  /// costs' unit, so fp-calibrate fits it with them (new_place_fit.h). 0.2 lies between what a
  /// revisit and another place cost per feature on synthetic fingerprints
  /// (docs/results.md "Localization").
  double new_node_dissimilarity = 0.2;

  void Validate() const;
  /// Its INI keys, which TableOptions loads strictly and saves exactly.
  static const OptionTable<MapUpdateOptions>& Table();
};

/// What an update did, for reports and tests.
struct FingerprintUpdateStats {
  int reobserved = 0;
  int unseen = 0;
  int deleted = 0;
  int added = 0;
};

/// The node fingerprint `map_fp` updated with `observed`, given `match` =
/// GlobalAlignment(with uncertainty).Match(map_fp, observed). Metadata of `map_fp` is kept.
Fingerprint UpdateFingerprint(const Fingerprint& map_fp, const Fingerprint& observed,
                              const MatchResult& match, const MapUpdateOptions& options,
                              FingerprintUpdateStats* stats = nullptr);

}  // namespace fp
