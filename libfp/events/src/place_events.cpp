#include "fp/events/place_events.h"

#include <mrpt/config/CConfigFileBase.h>

#include <cmath>

#include "fp/common/error.h"
#include "fp/common/ini_value.h"

namespace fp {

void PlaceEventOptions::Validate() const {
  if (!(travel_distance > 0.0)) throw Error("[events] travel_distance: must be > 0");
  if (!(min_travel >= 0.0 && min_travel <= travel_distance)) {
    throw Error("[events] min_travel: must be in [0, travel_distance]");
  }
  if (!(dissimilarity >= 0.0)) throw Error("[events] dissimilarity: must be >= 0");
}

void PlaceEventOptions::loadFromConfigFile(const mrpt::config::CConfigFileBase& c,
                                           const std::string& s) {
  travel_distance = c.read_double(s, "travel_distance", travel_distance);
  min_travel = c.read_double(s, "min_travel", min_travel);
  on_type_change = c.read_bool(s, "on_type_change", on_type_change);
  dissimilarity = c.read_double(s, "dissimilarity", dissimilarity);
  Validate();
}

void PlaceEventOptions::saveToConfigFile(mrpt::config::CConfigFileBase& c,
                                         const std::string& s) const {
  WriteExactDouble(c, s, "travel_distance", travel_distance);
  WriteExactDouble(c, s, "min_travel", min_travel);
  c.write(s, "on_type_change", on_type_change ? "true" : "false");
  WriteExactDouble(c, s, "dissimilarity", dissimilarity);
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
