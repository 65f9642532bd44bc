// Aligning the laser scans of two places by ICP (mrpt::slam::CICP), to check a hypothesis
// "the robot is back at this node": where a fingerprint from one 180° laser matches many
// look-alike places, the scan's geometry tells them apart better
// (docs/results.md "Scan verification"). The result is where the query robot stands in the
// reference place's frame and the share of its points that then lie near a reference point: the
// observation topo-slam weighs (pomdp.h).
#pragma once

#include <memory>

#include "fp/common/pose.h"
#include "fp/model/place_scan.h"

namespace fp {

struct ScanAlignmentOptions {
  /// ICP's initial correspondence distance (metres; it halves down to 0.1 m).
  double max_correspondence_m = 1.0;
  int max_iterations = 60;
  /// A query point is an inlier when a reference point lies this close after alignment.
  double inlier_distance_m = 0.15;
  /// Inliers are counted over every `overlap_stride`-th query point (speed).
  int overlap_stride = 2;
};

/// A scan ready to be aligned against (its points and their k-d tree), built once per scan.
class PreparedScan {
 public:
  explicit PreparedScan(const PlaceScan& scan);
  ~PreparedScan();
  PreparedScan(const PreparedScan&) = delete;
  PreparedScan& operator=(const PreparedScan&) = delete;
  bool empty() const { return empty_; }

 private:
  friend class ScanAligner;
  struct Points;  // MRPT's point map, out of this header
  std::unique_ptr<Points> points_;
  bool empty_ = true;
};

struct ScanAlignment {
  /// The query robot's pose in the reference robot's frame.
  Pose2D pose;
  /// Share of the query's points within inlier_distance_m of a reference point, in [0, 1]; 0
  /// when either scan is empty.
  double overlap = 0.0;
};

class ScanAligner {
 public:
  explicit ScanAligner(ScanAlignmentOptions options = ScanAlignmentOptions());
  ~ScanAligner();
  ScanAligner(const ScanAligner&) = delete;
  ScanAligner& operator=(const ScanAligner&) = delete;

  /// ICP from `guess` (the query's pose in the reference frame).
  ScanAlignment Align(const PreparedScan& reference, const PreparedScan& query,
                      const Pose2D& guess) const;

 private:
  struct Icp;
  ScanAlignmentOptions options_;
  std::unique_ptr<Icp> icp_;
};

}  // namespace fp
