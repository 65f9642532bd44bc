// When topo-slam takes a fingerprint (paper §5; docs/design.md "Localization and mapping"): the
// robot reaches a new place when it has driven `travel_distance` since the last place event, or —
// once it has driven at least `min_travel` — when the place type seen by the lasers changes or the
// fingerprint has become dissimilar (Dissimilarity() above `dissimilarity`) from the last event's.
// Frames without odometry (e.g. a places-mode rawlog) are all place events.
#pragma once

#include <optional>

#include "fp/common/option_table.h"
#include "fp/matching/cost_model.h"
#include "fp/matching/global_alignment.h"
#include "fp/model/fingerprint.h"
#include "fp/model/place.h"

namespace fp {

/// INI section [events].
struct PlaceEventOptions : public TableOptions<PlaceEventOptions> {
  static constexpr const char* kSection = "events";
  double travel_distance = 1.5;  ///< metres
  double min_travel = 0.5;       ///< metres, before a type change or dissimilarity counts
  bool on_type_change = true;
  /// 0 disables the dissimilarity trigger (it needs a fingerprint at every frame).
  double dissimilarity = 0.0;

  void Validate() const;
  /// Its INI keys, which TableOptions loads strictly and saves exactly.
  static const OptionTable<PlaceEventOptions>& Table();
};

class PlaceEventTrigger {
 public:
  PlaceEventTrigger(const PlaceEventOptions& options, const CostOptions& costs)
      : options_(options), matcher_(CostModel(costs), /*with_uncertainty=*/true) {}

  /// Whether the frame is a place event, before any fingerprint is needed: the decision of
  /// distance and place type. `needs_fingerprint` is set when only the dissimilarity test is
  /// left (call IsDissimilar with the frame's fingerprint).
  bool Decide(const std::optional<Pose2D>& odometry, PlaceType type, bool* needs_fingerprint);

  /// The dissimilarity test against the last event's fingerprint (global alignment with
  /// uncertainty).
  bool IsDissimilar(const Fingerprint& fingerprint) const;

  /// Records that the frame became a place event.
  void Accept(const std::optional<Pose2D>& odometry, PlaceType type, const Fingerprint& fp);

 private:
  PlaceEventOptions options_;
  GlobalAlignment matcher_;
  std::optional<Pose2D> last_pose_;
  PlaceType last_type_ = PlaceType::kUnknown;
  std::optional<Fingerprint> last_fingerprint_;
  bool any_ = false;
};

}  // namespace fp
