// Which frames are places when they are not topo-slam's place events (fp-extract's and
// fp-calibrate's [extract] place_mode "frame" and "distance"): every frame, or the first frame
// and then each frame whose odometry moved `distance` metres from the last place. Frames without
// odometry (e.g. a rawlog of places) are all places.
#pragma once

#include <optional>

#include "fp/common/pose.h"

namespace fp {

/// Decides which frames are places (stateful: feed frames in order).
class PlaceEventDetector {
 public:
  /// `every_frame`: every frame is a place; otherwise one each `distance` metres.
  PlaceEventDetector(bool every_frame, double distance)
      : every_frame_(every_frame), distance_(distance) {}
  /// True when the frame with this odometry (if any) is a place.
  bool IsPlace(const std::optional<Pose2D>& odometry);

 private:
  bool every_frame_;
  double distance_;
  std::optional<Pose2D> last_;
  bool first_ = true;
};

}  // namespace fp
