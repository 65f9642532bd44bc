// Where this session's odometry lies in the map's frame: map pose = map_from_odometry ⊕
// odometry. The odometry drifts; the scans of the nodes do not. So whenever the robot is sure
// it is at a node and its scan fits the node's, the odometry's frame is re-anchored where the fit
// puts the robot (Anchor), and the drift since is forgotten; and whenever a checked node's scan
// fits the event's almost exactly (reframe_overlap), whatever the belief, it is re-anchored there
// too (Reframe), so that new nodes are placed where the walls are. On a map of another session
// (--map-in) the map's poses are not comparable with the odometry until the first anchor; that
// one's heading comes from a search over all headings, so it must fit well
// (first_anchor_overlap), and it moves the nodes this session made so far into the map's frame.
#pragma once

#include <optional>

#include "fp/common/pose.h"
#include "fp/slam/scan_verification.h"
#include "fp/slam/topo_map.h"

namespace fp {

/// The re-anchoring keys of INI section [localization] (localization_options.h).
struct AnchoringOptions {
  /// A scan fit this good (overlap) against a node whose pose is comparable with the odometry's
  /// re-anchors the odometry's frame where the fit puts the robot, sure of a place or not.
  /// 1 = only exact fits; values above 1 turn it off.
  double reframe_overlap = 0.95;
  /// On a map of another session, the first anchor's fit must be this good (overlap): its
  /// heading comes from a search over all headings, and a wrong first anchor is never undone.
  double first_anchor_overlap = 0.85;
};

class OdometryFrame {
 public:
  /// On `map` as the session starts: an empty map is made in this session's frame (anchored);
  /// a loaded one is of another session, whose nodes are those below `first_session_node`.
  OdometryFrame(const AnchoringOptions& options, bool anchored, int first_session_node)
      : options_(options), anchored_(anchored), first_session_node_(first_session_node) {}

  /// An odometry reading in the map's frame.
  Pose2D MapPose(const Pose2D& odometry) const { return ComposePose(map_from_odometry_, odometry); }
  /// Nodes from here on have poses comparable with MapPose: all once anchored, else this
  /// session's.
  int FirstComparableNode() const { return anchored_ ? 0 : first_session_node_; }
  bool anchored() const { return anchored_; }
  /// The turn from the odometry's frame to the map's (radians).
  double heading() const { return map_from_odometry_.phi; }

  /// The robot is sure it is at `node` and its scan fits the node's (`at_node`, with evidence
  /// > 0): the frame is re-anchored where the fit puts the robot, unless this would be the
  /// first anchor on a map of another session and the fit is not good enough. The first anchor
  /// moves this session's nodes into the map's frame. Returns whether it anchored.
  bool Anchor(TopoMap& map, int node, const ScanVerification& at_node, const Pose2D& odometry);

  /// Where one of the `checked` nodes of comparable pose fits the event's scan almost exactly
  /// (reframe_overlap), the frame is re-anchored there (this session's nodes stay where they
  /// are; the robot need not be at that node's place, only see its walls).
  /// Returns the node it re-anchored on, if any.
  std::optional<int> Reframe(const TopoMap& map, const ScanVerifications& checked,
                             const Pose2D& odometry);

  /// The anchor onto a map of another session is dropped: its poses are not compared with the
  /// odometry's again until the robot anchors anew (a wrong anchor, or a robot carried off).
  /// Only while this session has made no node (they would be in the dropped frame).
  void Unanchor() { anchored_ = false; }

  /// The robot stands at `robot` in the map's frame with odometry reading `odometry` (where a
  /// relaxed map puts it, map_relaxation.h): the frame is re-anchored there.
  void Relocate(const Pose2D& robot, const Pose2D& odometry) {
    map_from_odometry_ = ComposePose(robot, RelativePose(odometry, Pose2D{}));
  }

 private:
  AnchoringOptions options_;
  /// Identity until the first anchor or reframe.
  Pose2D map_from_odometry_;
  bool anchored_;
  int first_session_node_;
};

}  // namespace fp
