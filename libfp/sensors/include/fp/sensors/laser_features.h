// Laser features of one place (paper §2.1; docs/design.md "Features and fingerprints"): corners
// 'c', segment ends 'e' and beacons 'b' from the 2D range scans of one sensory frame.
//
// All scans are merged into one point set in the robot frame (each scan's sensorPose), so one
// laser or two, 180° or 360°, either rightToLeft, give one view around the robot. Invalid
// rays, NaN/inf, non-positive and max-range returns are dropped. Each scan's points, in their
// angular order around that sensor (not around the robot: with the sensor off the robot's
// centre, near and far objects would interleave), are cut into runs at depth jumps and angular
// gaps (a 360° scan wraps around); each run is split into
// line segments (split-and-merge: iterative end-point fit, then a least-squares line per
// segment, collinear neighbours merged), which is fast, deterministic and needs no random
// seed, unlike RANSAC.
//  - 'c': two consecutive segments of one run whose lines meet at an angle in
//    [corner_min_angle, 180° − corner_min_angle]; the corner is the lines' intersection
//    (checked to lie near both segments' facing ends).
//  - 'e': the free end of a segment at a depth jump where the segment is the NEAR side (an
//    occluding edge: a physical extremity, e.g. a door frame or a pillar). The far side of a
//    jump is not reported: where a wall disappears behind an obstacle moves with the robot.
//    Ends at the border of the field of view are not reported either.
//  - 'b': clusters of returns with intensity >= max(beacon_min_intensity,
//    beacon_relative_intensity × the scan's median intensity) (scans with intensity): intensity
//    scales differ between lasers (reflectivity levels 0..3, 8-bit, 16-bit counts), and a
//    reflector is what stands out of its own scan, not a fixed number.
// Extraction value: distance from the robot (m) for 'c' and 'e' (paper §3), mean intensity for
// 'b'; u from the UncertaintyModel.
#pragma once

#include <mrpt/obs/obs_frwds.h>

#include <memory>
#include <vector>

#include "fp/common/option_table.h"
#include "fp/model/feature.h"
#include "fp/model/uncertainty.h"

namespace fp {

/// INI section [laser].
struct LaserOptions : public TableOptions<LaserOptions> {
  static constexpr const char* kSection = "laser";
  /// Field of view to use instead of each scan's `aperture` (degrees; 0 = trust the scan). For
  /// logs with wrong metadata, e.g. carmen2rawlog writes 90° for the 180° lasers of the CARMEN
  /// logs (key aperture_override_deg).
  double aperture_override_deg = 0.0;
  /// Returns at or beyond this fraction of the scan's maxRange are "no return" (key
  /// max_range_fraction).
  double max_range_fraction = 0.99;
  /// Two bearing-consecutive points farther apart than jump_distance_m + jump_relative·range
  /// belong to different runs (a depth jump).
  double jump_distance_m = 0.3;
  double jump_relative = 0.05;
  /// A bearing gap larger than this (degrees) also ends a run (no data in between).
  double max_bearing_gap_deg = 3.0;
  /// Split threshold: a point farther than split_distance_m + split_relative·range from the
  /// chord of its run is where the run is split.
  double split_distance_m = 0.05;
  double split_relative = 0.01;
  /// Neighbouring segments whose lines differ by less than this (degrees) are merged.
  double merge_angle_deg = 8.0;
  /// A segment needs this many points and this length (m).
  int min_segment_points = 6;
  double min_segment_length_m = 0.3;
  /// Corners: the angle between the two lines must be in [min, 180 − min] degrees.
  double corner_min_angle_deg = 45.0;
  /// Corners: the intersection must lie within this distance (m) of both segments' ends.
  double corner_max_distance_m = 0.4;
  /// Report free segment ends at occluding depth jumps as 'e'.
  bool segment_ends = true;
  /// Beacons: intensity threshold (scan units), threshold relative to the scan's median
  /// intensity, and clustering distance (m).
  double beacon_min_intensity = 1.0;
  double beacon_relative_intensity = 3.0;
  double beacon_cluster_distance_m = 0.2;
  /// Features of one symbol closer in bearing than this (degrees) are reported once.
  double duplicate_bearing_deg = 1.0;

  /// Throws fp::Error naming the key of an invalid value.
  void Validate() const;
  /// Its INI keys, which TableOptions loads strictly and saves exactly.
  static const OptionTable<LaserOptions>& Table();
};

/// One valid laser return in the robot frame.
struct LaserPoint {
  double x = 0.0;
  double y = 0.0;
  double bearing = 0.0;  ///< atan2(y, x) wrapped into [0, 2π)
  double range = 0.0;    ///< distance from the robot origin
  double intensity = 0.0;
  bool has_intensity = false;
  int scan = 0;               ///< which scan of the frame it comes from
  double sensor_angle = 0.0;  ///< ray angle in the sensor frame, increasing counter-clockwise
  bool full_circle = false;   ///< its scan covers 360° (its last ray neighbours its first)
};

/// A fitted line segment (robot frame), endpoints in bearing order.
struct LaserSegment {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  int run = 0;    ///< which run (see Runs) it belongs to
  int first = 0;  ///< position of its first point in the run
  int last = 0;   ///< position of its last point in the run (inclusive)
};

/// The valid returns of all scans in the robot frame: scan by scan, each in counter-clockwise
/// ray order.
std::vector<LaserPoint> MergeScans(
    const std::vector<std::shared_ptr<const mrpt::obs::CObservation2DRangeScan>>& scans,
    const LaserOptions& options);

/// Extracts features from merged points (see the file comment); bearings in [0, 2π).
class LaserFeatureExtractor {
 public:
  /// Throws fp::Error (from Validate) on invalid options.
  LaserFeatureExtractor(LaserOptions options, UncertaintyModel model);

  /// Features of the scans of one frame; none for no scans or no valid returns.
  std::vector<Feature> Extract(
      const std::vector<std::shared_ptr<const mrpt::obs::CObservation2DRangeScan>>& scans) const;
  /// Features of points already merged (as MergeScans orders them).
  std::vector<Feature> ExtractFromPoints(const std::vector<LaserPoint>& points) const;
  /// The line segments of the points (for tests and visualisation).
  std::vector<LaserSegment> Segments(const std::vector<LaserPoint>& points) const;

  const LaserOptions& options() const { return options_; }

  /// Runs of consecutive points of one scan without depth jumps or angular gaps, as indices
  /// into `points` (a run of a 360° scan may wrap around).
  std::vector<std::vector<int>> Runs(const std::vector<LaserPoint>& points) const;

 private:
  bool IsJump(const LaserPoint& a, const LaserPoint& b) const;
  bool IsGap(const LaserPoint& a, const LaserPoint& b) const;
  std::vector<LaserSegment> SegmentRun(const std::vector<LaserPoint>& points,
                                       const std::vector<int>& run, int run_index) const;
  /// Appends the corners 'c' and (options_.segment_ends) segment ends 'e' of one run.
  void AddRunFeatures(const std::vector<LaserPoint>& points, const std::vector<int>& run,
                      int run_index, std::vector<Feature>& features) const;

  LaserOptions options_;
  UncertaintyModel model_;
};

}  // namespace fp
