// Where a node of the map truly is, for evaluation only: the mean true position of the places
// merged into it (MapNode::truth_poses; localization never reads them).
#pragma once

#include <optional>

#include "fp/slam/topo_map.h"

namespace fp {

/// Mean true position of a node's merged places; std::nullopt when it has none.
std::optional<Pose2D> NodeTruthPosition(const MapNode& node);

}  // namespace fp
