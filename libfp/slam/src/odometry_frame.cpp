#include "fp/slam/odometry_frame.h"

namespace fp {

bool OdometryFrame::Anchor(TopoMap& map, int node_id, const ScanVerification& at_node,
                           const Pose2D& odometry) {
  const bool trusted = anchored_ || at_node.alignment.overlap >= options_.first_anchor_overlap;
  if (!(at_node.evidence > 0.0) || !trusted) return false;
  const MapNode& node = map.node(node_id);
  // The robot stands at node ⊕ alignment in the map's frame: the anchor maps this odometry
  // reading there.
  const Pose2D robot = ComposePose(node.pose, at_node.alignment.pose);
  const Pose2D anchor = ComposePose(robot, RelativePose(odometry, Pose2D{}));
  if (!anchored_) {
    // The first anchor onto a map of another session: this session's nodes, made in the
    // odometry's frame, move into the map's.
    for (std::size_t s = static_cast<std::size_t>(first_session_node_); s < map.size(); ++s) {
      MapNode& mine = map.node(static_cast<int>(s));
      mine.pose = ComposePose(anchor, RelativePose(map_from_odometry_, mine.pose));
    }
    anchored_ = true;
  }
  map_from_odometry_ = anchor;
  return true;
}

std::optional<int> OdometryFrame::Reframe(const TopoMap& map, const ScanVerifications& checked,
                                          const Pose2D& odometry) {
  // The best fit among the nodes checked whose poses are comparable with the odometry's.
  const ScanVerification* fit = nullptr;
  int fit_node = -1;
  for (auto v = checked.lower_bound(static_cast<std::size_t>(FirstComparableNode()));
       v != checked.end(); ++v) {
    if (!fit || v->second.alignment.overlap > fit->alignment.overlap) {
      fit = &v->second;
      fit_node = static_cast<int>(v->first);
    }
  }
  if (!fit || fit->alignment.overlap < options_.reframe_overlap) return std::nullopt;
  // The robot stands at node ⊕ alignment.
  Relocate(ComposePose(map.node(fit_node).pose, fit->alignment.pose), odometry);
  return fit_node;
}

}  // namespace fp
