#include "fp/report/node_truth.h"

namespace fp {

std::optional<Pose2D> NodeTruthPosition(const MapNode& node) {
  if (node.truth_poses.empty()) return std::nullopt;
  Pose2D mean;
  for (const Pose2D& p : node.truth_poses) {
    mean.x += p.x;
    mean.y += p.y;
  }
  mean.x /= static_cast<double>(node.truth_poses.size());
  mean.y /= static_cast<double>(node.truth_poses.size());
  return mean;
}

}  // namespace fp
