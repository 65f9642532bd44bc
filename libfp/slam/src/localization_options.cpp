#include "fp/slam/localization_options.h"

namespace fp {

const OptionTable<LocalizationOptions>& LocalizationOptions::Table() {
  using O = LocalizationOptions;
  using Motion = MotionModelOptions;
  using Observation = ObservationOptions;
  using Search = NodeSearchOptions;
  using Scan = ScanCheckOptions;
  using Anchor = AnchoringOptions;
  using Gate = MapWriteGateOptions;
  // The keys in the order of apps/topo-slam/topo-slam.ini (FormatConfig writes them so).
  static const OptionTable<O> table{{
      RealKey("unmodelled_move_weight", &O::motion, &Motion::unmodelled_move_weight, AtLeast(0)),
      RealKey("odometry_sigma", &O::motion, &Motion::odometry_sigma, Above(0)),
      RealKey("odometry_sigma_relative", &O::motion, &Motion::odometry_sigma_relative, AtLeast(0)),
      RealKey("place_type_agreement", &O::observation, &Observation::place_type_agreement,
              Interval('[', 0, 1, ']')),
      RealKey("fingerprint_evidence_features", &O::observation,
              &Observation::fingerprint_evidence_features, AtLeast(0)),
      RealKey("new_place_weight", &O::motion, &Motion::new_place_weight, AtLeast(0)),
      RealKey("near_move_weight", &O::motion, &Motion::near_move_weight, AtLeast(0)),
      RealKey("drift_per_metre", &O::motion, &Motion::drift_per_metre, AtLeast(0)),
      RealKey("near_move_max_sigma", &O::motion, &Motion::near_move_max_sigma, Above(0)),
      EnumerationKey("new_place_likelihood", &O::observation, &Observation::new_place_likelihood,
                     {{"map_average", NewPlaceLikelihood::kMapAverage},
                      {"fixed", NewPlaceLikelihood::kFixed}}),
      RealKey("new_place_prior_count", &O::observation, &Observation::new_place_prior_count,
              AtLeast(0)),
      IntegerKey("new_place_sample", &O::observation, &Observation::new_place_sample, AtLeast(1)),
      EnumerationKey("align_nodes", &O::search, &Search::align_nodes,
                     {{"all", NodeAlignment::kAll}, {"plausible", NodeAlignment::kPlausible}}),
      IntegerKey("top_k", &O::search, &Search::top_k, AtLeast(0)),
      RealKey("lost_pooled_mass", &O::search, &Search::lost_pooled_mass, Interval('[', 0, 1, ']')),
      RealKey("belief_floor", &O::search, &Search::belief_floor, Interval('[', 0, 1, ')')),
      IntegerKey("scan_candidates", &O::scan_check, &Scan::scan_candidates, AtLeast(0)),
      IntegerKey("scan_candidates_near", &O::scan_check, &Scan::scan_candidates_near, AtLeast(0)),
      RealKey("scan_weight", &O::scan_check, &Scan::scan_weight, AtLeast(0)),
      RealKey("scan_overlap_neutral", &O::scan_check, &Scan::scan_overlap_neutral,
              Interval('[', 0, 1, ']')),
      RealKey("scan_place_radius", &O::scan_check, &Scan::scan_place_radius, Above(0)),
      BoolKey("share_map_scan_fits", &O::scan_check, &Scan::share_map_scan_fits),
      RealKey("reframe_overlap", &O::anchoring, &Anchor::reframe_overlap, AtLeast(0)),
      RealKey("first_anchor_overlap", &O::anchoring, &Anchor::first_anchor_overlap,
              Interval('[', 0, 1, ']')),
      RealKey("entropy_threshold", &O::gate, &Gate::entropy_threshold, AtLeast(0)),
      IntegerKey("max_unsure_events", &O::gate, &Gate::max_unsure_events, AtLeast(0)),
  }};
  return table;
}

void LocalizationOptions::Validate() const {
  Table().Validate(*this);
}

}  // namespace fp
