// The one planar pose type of the project: where a fingerprint was taken, an odometry reading,
// a ground-truth record's pose, a simulated robot's pose.
#pragma once

namespace fp {

/// A planar pose (metres, radians) in the frame of the ground truth, of the odometry or of a
/// simulated world.
struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double phi = 0.0;

  friend bool operator==(const Pose2D& a, const Pose2D& b) {
    return a.x == b.x && a.y == b.y && a.phi == b.phi;
  }
};

/// The odometry increment from `a` to `b`, in the frame of `a` (heading difference in [-π, π]).
Pose2D RelativePose(const Pose2D& a, const Pose2D& b);

/// `a` followed by the increment `step` given in the frame of `a` (heading wrapped into
/// [-π, π]): RelativePose's inverse, ComposePose(a, RelativePose(a, b)) == b.
Pose2D ComposePose(const Pose2D& a, const Pose2D& step);

}  // namespace fp
