// The scan check of the SLAM loop (topo_slam.h): the fingerprint of one 180° laser tells few
// places apart, so the most probable nodes are also checked by aligning the event's scan with the
// scans the node was made from (its surroundings; matching/scan_alignment.h). The ICP fit and how
// near the node it puts the robot weigh in the observation's log-likelihood:
//   += scan_weight · max(−1, overlap − scan_overlap_neutral − d²/(2 r² scan_weight)),
// d the aligned distance from the node, r = scan_place_radius. The candidates are
// `scan_candidates` nodes (half the most probable from the drive, half from the drive and the
// fingerprint) and the `scan_candidates_near` nodes nearest where the odometry puts the robot; a
// node not checked, or whose fit the odometry rules out, counts as −1 ("not here"), so that no
// node is favoured for having escaped the check, unless the odometry may have drifted several
// places since the node was made and the node lies within that drift of the robot: then it
// counts as 0, as a node not checked of another session does. 0 candidates: off.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "fp/matching/scan_alignment.h"
#include "fp/model/place_scan.h"
#include "fp/slam/pomdp.h"
#include "fp/slam/topo_map.h"

namespace fp {

/// The scan check's keys of INI section [localization] (localization_options.h).
struct ScanCheckOptions {
  int scan_candidates = 8;
  /// The nodes nearest the robot's position in the map's frame (poses comparable with the
  /// odometry's: this session's, or a map's once anchored on it).
  int scan_candidates_near = 2;
  double scan_weight = 15.0;
  double scan_overlap_neutral = 0.5;
  double scan_place_radius = 0.75;  ///< metres
  /// On a map of another session (--map-in): a fit against one of its nodes also speaks for
  /// its other nodes, as if fitted there, with their distance from where it puts the robot:
  /// the node nearest the robot gets the evidence of the view the robot shares best, wherever
  /// that view was taken.
  bool share_map_scan_fits = true;

  /// Whether an event with a scan is checked at all.
  bool enabled() const { return scan_candidates > 0 && scan_weight > 0.0; }
};

/// A node's scan checked against an event's: where it puts the robot and its evidence (the
/// log-likelihood term / scan_weight; > 0: the robot is at the node).
struct ScanVerification {
  ScanAlignment alignment;
  double evidence = 0.0;
};
/// The nodes whose scans an event checked, in node order (a few of the map's: a dense per-node
/// array would be most of a tracking event's cost at 100,000 nodes).
using ScanVerifications = std::map<std::size_t, ScanVerification>;

/// Where the event's scan is checked: the map, where the odometry puts the robot in the map's
/// frame, and which nodes' poses compare with it.
struct ScanCheckQuery {
  const PlaceScan* scan = nullptr;  ///< the event's (robot frame)
  const TopoMap* map = nullptr;
  Pose2D robot;  ///< the odometry's pose in the map's frame
  /// Nodes from here on have poses comparable with `robot` (odometry_frame.h).
  int first_comparable_node = 0;
  /// Nodes below this one are of the loaded map (another session).
  int first_session_node = 0;
  double driven = 0.0;  ///< metres driven this session (MapNode::driven_m's count)
};

class ScanVerifier {
 public:
  /// `motion`: the odometry's drift (odometry_sigma, drift_per_metre) bounds how far a fit may
  /// move the robot from where the odometry puts it.
  ScanVerifier(const ScanCheckOptions& options, const MotionModelOptions& motion);
  ~ScanVerifier();
  ScanVerifier(const ScanVerifier&) = delete;
  ScanVerifier& operator=(const ScanVerifier&) = delete;

  /// Prepares the scan of the next node (nodes are added in id order).
  void AddNode(const PlaceScan& scan);
  void Reserve(std::size_t nodes) { node_scans_.reserve(nodes); }
  /// Whether node `s` has a scan to check against.
  bool HasScan(std::size_t s) const { return !node_scans_[s]->empty(); }
  /// ICP alignments run so far (each start of each check counts one).
  std::uint64_t alignments() const { return alignments_; }

  /// The nodes with scans whose poses are comparable with the odometry's (ids from
  /// `first_comparable_node`), at most `count`, nearest `robot` first.
  std::vector<std::size_t> NearestNodes(const TopoMap& map, int first_comparable_node,
                                        const Pose2D& robot, std::size_t count) const;

  /// Checks the candidates among the nodes `aligned` (fingerprint aligned) with a prior above 0,
  /// ranked by log(prior) and log(prior) + log_likelihood, and the nearest nodes; adds
  /// scan_weight · evidence to every node's `log_likelihood` (−1 for the nodes not checked).
  /// Returns the checks. Nothing when the event has no scan or the check is off.
  ScanVerifications Verify(const ScanCheckQuery& query, const std::vector<double>& prior,
                           const std::vector<char>& aligned,
                           std::vector<double>& log_likelihood) const;

 private:
  // Each scan fit against a node of the loaded map also speaks for the map's `eligible` nodes
  // near where it puts the robot, with the evidence of its overlap at their distance, where
  // that is better (share_map_scan_fits).
  void ShareScanFits(const ScanCheckQuery& q, const std::vector<std::size_t>& eligible,
                     ScanVerifications& verified, std::vector<double>& evidence) const;
  // ICP of the event's scan against node `s` (of a comparable pose) from the odometry's guess
  // (and, where the drift may exceed a place, from around it): the best fit the drift allows.
  std::optional<ScanAlignment> AlignWithinDrift(const ScanCheckQuery& q, std::size_t s,
                                                const PreparedScan& scan,
                                                const Pose2D& guess) const;
  // The odometry's drift (a standard deviation, metres) between node's making and now.
  double DriftSigma(const ScanCheckQuery& q, const MapNode& node) const;
  // A fit's evidence that the robot is at a node: its overlap, less a Gaussian term in the
  // distance from the node where it puts the robot.
  double Evidence(double overlap, double distance) const;

  ScanCheckOptions options_;
  MotionModelOptions motion_;
  ScanAligner aligner_;
  std::vector<std::unique_ptr<PreparedScan>> node_scans_;  ///< per node, ready to align
  mutable std::uint64_t alignments_ = 0;
};

}  // namespace fp
