#include "fp/events/place_event_detector.h"

#include <cmath>

namespace fp {

bool PlaceEventDetector::IsPlace(const std::optional<Pose2D>& odometry) {
  if (every_frame_) return true;
  if (!odometry) return true;
  if (first_ || !last_ || std::hypot(odometry->x - last_->x, odometry->y - last_->y) >= distance_) {
    first_ = false;
    last_ = odometry;
    return true;
  }
  return false;
}

}  // namespace fp
