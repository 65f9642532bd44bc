// Odometry refined by laser scan matching. Wheel odometry drifts with the distance driven
// (docs/results.md "Scan odometry"), and a topological map that compares where nodes were made
// needs a drive estimate that stays close over a loop. Each frame's merged scan is aligned with the
// previous frame's by ICP (mrpt::slam::CICP), seeded with the wheel odometry's increment; the
// aligned increment is accumulated instead of the wheel's. A frame without a scan, or whose
// alignment matches too few points (goodness below `min_goodness`: a sensor blinded, or a scene
// that changed), keeps the wheel increment, so the estimate never stops. The scans of the last few
// metres, placed by these poses, are a frame's surroundings (Surroundings()). A frame without wheel
// odometry has no known motion: the pose stays and its scan is not aligned (such a log may be a set
// of unrelated places, a places-mode rawlog), as the wheel odometry alone would leave it. The
// estimate starts at the first wheel pose, in the wheel odometry's frame.
//
// Wheel odometry that never moves (a log whose odometry fields are all alike: zeros, or a
// converter that filled them so) is no odometry: while the wheels have not moved, each scan is
// aligned from the motion the last alignment found (a robot keeps going as it went), and the
// aligned pose is the drive. Once the scans have moved the robot 1 m from where it started with
// the wheels still, wheels_still() says so: the caller then takes the place events' distances
// from this estimate too (topo_slam_run.cpp), and warns.
//
// Each scan is aligned with a keyframe, the last scan kept, rather than with the previous frame's:
// a new keyframe is taken once the robot is `keyframe_distance_m` or `keyframe_angle_deg` away from
// the last one. Why: between two frames a few centimetres apart (a robot logging at 10–40 Hz), each
// point's nearest neighbour in the other scan is mostly the one of the same ray, so point-to-point
// ICP is drawn towards no motion, and the shortfall adds up frame after frame
// (docs/results.md "Scan odometry"). Against a keyframe the motion is large against the points'
// spacing, and its error does not grow with the frames between two keyframes. Frames farther apart
// than that (the CARMEN replays) are each a keyframe.
#pragma once

#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "fp/common/option_table.h"
#include "fp/common/pose.h"
#include "fp/model/place_scan.h"
#include "fp/sensors/laser_features.h"
#include "fp/sensors/rawlog_io.h"

namespace fp {

/// INI section [scan_odometry].
struct ScanOdometryOptions : public TableOptions<ScanOdometryOptions> {
  static constexpr const char* kSection = "scan_odometry";
  /// false: the wheel odometry as it is.
  bool enabled = true;
  /// ICP's initial correspondence distance (metres); it halves down to 0.1 m as ICP converges.
  double max_correspondence_m = 0.5;
  int max_iterations = 60;
  /// Share of matched points below which an alignment is not trusted.
  double min_goodness = 0.3;
  /// A frame becomes the keyframe the next ones are aligned with once it is this far (metres)
  /// or this turned (degrees) from the last keyframe; either 0: every frame (frame to frame).
  double keyframe_distance_m = 0.5;
  double keyframe_angle_deg = 10.0;
  /// The surroundings of a frame (Surroundings()) gather the scans of the frames over the last
  /// `surroundings_m` metres driven, on a grid of `surroundings_cell_m` (one point per cell).
  double surroundings_m = 8.0;
  double surroundings_cell_m = 0.05;

  void Validate() const;
  /// Its INI keys, which TableOptions loads strictly and saves exactly.
  static const OptionTable<ScanOdometryOptions>& Table();
};

class ScanOdometry {
 public:
  ScanOdometry(const ScanOdometryOptions& options, const LaserOptions& laser);
  ~ScanOdometry();
  ScanOdometry(const ScanOdometry&) = delete;
  ScanOdometry& operator=(const ScanOdometry&) = delete;

  /// The refined pose at `frame` (fed in rawlog order, every frame), in the wheel odometry's
  /// frame (the origin before the first frame with odometry).
  Pose2D Update(const SensorFrame& frame);
  /// The merged scan of the last frame Update saw (robot frame).
  const std::vector<LaserPoint>& last_scan() const { return scan_; }
  /// The scans of the frames over the last surroundings_m metres driven, this one's included,
  /// in the robot frame at the last frame: what a place looked like on the way to it, so that a
  /// later visit in the opposite direction, whose 180° laser sees what was behind, still finds
  /// the place's walls.
  PlaceScan Surroundings() const;
  /// Frames whose alignment was not trusted (the wheel increment was kept).
  int untrusted_frames() const { return untrusted_; }
  /// True when the scans have moved the robot 1 m from where it started while the wheel
  /// odometry stayed exactly where it was (see above).
  bool wheels_still() const { return wheels_still_; }

 private:
  struct Icp;  // MRPT's ICP and the previous scan's point map, out of this header
  ScanOdometryOptions options_;
  LaserOptions laser_;
  std::unique_ptr<Icp> icp_;
  std::vector<LaserPoint> scan_;
  struct PastScan {
    Pose2D pose;
    double driven = 0.0;  ///< metres driven when it was taken
    std::vector<LaserPoint> points;
  };
  std::deque<PastScan> past_;  ///< the scans of the last surroundings_m metres
  double driven_ = 0.0;
  std::optional<Pose2D> last_wheel_;
  Pose2D pose_;
  int untrusted_ = 0;
  bool wheels_moved_ = false;  ///< the wheel odometry has changed once
  bool wheels_still_ = false;
  Pose2D last_motion_;  ///< the last frame's aligned motion, while the wheels have not moved
  Pose2D start_;        ///< the first wheel reading
};

}  // namespace fp
