// The map as an MRPT graph of 2D poses (mrpt::graphs::CNetworkOfPoses2D, the text format of
// MRPT's graph-slam tools: VERTEX2 / EDGE2 lines): one vertex per node at its pose in the map's
// (odometry) frame, one edge per map edge with the odometry of its first drive (the pose of
// `to` in the frame of `from`). A pose graph that `graph-slam --view` shows, or that an MRPT
// optimiser can relax.
#pragma once

#include <string>

#include "fp/slam/topo_map.h"

namespace fp {

/// `map`'s pose graph as MRPT's text (CNetworkOfPoses2D::writeAsText).
std::string MapGraphText(const TopoMap& map);

/// Writes MapGraphText to `path` atomically (temp file + rename; every write, flush and close
/// checked). Throws fp::Error naming the path when it cannot be written.
void WriteMapGraph(const std::string& path, const TopoMap& map);

}  // namespace fp
