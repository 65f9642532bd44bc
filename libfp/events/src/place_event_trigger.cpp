#include "fp/events/place_event_trigger.h"

#include <cmath>

#include "fp/common/error.h"

namespace fp {

const OptionTable<PlaceEventOptions>& PlaceEventOptions::Table() {
  using O = PlaceEventOptions;
  static const OptionTable<O> table{{
      RealKey("travel_distance", &O::travel_distance, Above(0)),
      RealKey("min_travel", &O::min_travel, AtLeast(0)),
      BoolKey("on_type_change", &O::on_type_change),
      RealKey("dissimilarity", &O::dissimilarity, AtLeast(0)),
  }};
  return table;
}

void PlaceEventOptions::Validate() const {
  Table().Validate(*this);
  Table().RequireAtMost(*this, "min_travel", "travel_distance");
}

bool PlaceEventTrigger::Decide(const std::optional<Pose2D>& odometry, PlaceType type,
                               bool* needs_fingerprint) {
  *needs_fingerprint = false;
  if (!any_ || !odometry || !last_pose_) return true;
  const double travelled = std::hypot(odometry->x - last_pose_->x, odometry->y - last_pose_->y);
  if (travelled >= options_.travel_distance) return true;
  if (travelled < options_.min_travel) return false;
  if (options_.on_type_change && type != PlaceType::kUnknown && type != last_type_) return true;
  *needs_fingerprint = options_.dissimilarity > 0.0 && last_fingerprint_.has_value();
  return false;
}

bool PlaceEventTrigger::IsDissimilar(const Fingerprint& fingerprint) const {
  if (!last_fingerprint_) return true;
  const double cost = matcher_.Cost(*last_fingerprint_, fingerprint);
  return Dissimilarity(cost, last_fingerprint_->size(), fingerprint.size()) >
         options_.dissimilarity;
}

void PlaceEventTrigger::Accept(const std::optional<Pose2D>& odometry, PlaceType type,
                               const Fingerprint& fp) {
  any_ = true;
  last_pose_ = odometry;
  last_type_ = type;
  if (options_.dissimilarity > 0.0) last_fingerprint_ = fp;
}

}  // namespace fp
