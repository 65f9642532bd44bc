#include "fp/slam/map_graph.h"

#include <mrpt/graphs/CNetworkOfPoses.h>
#include <mrpt/poses/CPose2D.h>

#include <sstream>

#include "fp/common/atomic_file.h"

namespace fp {

std::string MapGraphText(const TopoMap& map) {
  mrpt::graphs::CNetworkOfPoses2D graph;
  for (const MapNode& n : map.nodes()) {
    graph.nodes[static_cast<mrpt::graphs::TNodeID>(n.id)] =
        mrpt::poses::CPose2D(n.pose.x, n.pose.y, n.pose.phi);
  }
  for (const MapEdge& e : map.edges()) {
    graph.insertEdge(static_cast<mrpt::graphs::TNodeID>(e.from),
                     static_cast<mrpt::graphs::TNodeID>(e.to),
                     mrpt::poses::CPose2D(e.odometry.x, e.odometry.y, e.odometry.phi));
  }
  // In memory, then through our checked writer: saveToTextFile's stream leaves a failed write
  // unreported (a transient EIO would commit a short graph with exit status 0).
  std::ostringstream text;
  graph.writeAsText(text);
  return text.str();
}

void WriteMapGraph(const std::string& path, const TopoMap& map) {
  WriteFileAtomically(path, MapGraphText(map));
}

}  // namespace fp
