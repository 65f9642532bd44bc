#include "fp/slam/topo_map.h"

#include <cmath>
#include <string>

#include "fp/common/error.h"

namespace fp {

int TopoMap::AddNode(MapNode node) {
  node.id = static_cast<int>(nodes_.size());
  nodes_.push_back(std::move(node));
  incident_.emplace_back();
  return nodes_.back().id;
}

std::optional<std::size_t> TopoMap::FindEdge(int a, int b) const {
  if (a < 0 || static_cast<std::size_t>(a) >= incident_.size()) return std::nullopt;
  for (std::size_t e : incident_[static_cast<std::size_t>(a)]) {
    const MapEdge& edge = edges_[e];
    if ((edge.from == a && edge.to == b) || (edge.from == b && edge.to == a)) return e;
  }
  return std::nullopt;
}

void TopoMap::AddEdge(const MapEdge& edge) {
  const auto valid = [&](int id) {
    return id >= 0 && static_cast<std::size_t>(id) < nodes_.size();
  };
  if (!valid(edge.from) || !valid(edge.to) || edge.from == edge.to) {
    throw Error("topological map: edge " + std::to_string(edge.from) + " -> " +
                std::to_string(edge.to) + " does not join two distinct nodes of the map");
  }
  edges_.push_back(edge);
  incident_[static_cast<std::size_t>(edge.from)].push_back(edges_.size() - 1);
  incident_[static_cast<std::size_t>(edge.to)].push_back(edges_.size() - 1);
}

bool TopoMap::AddTraversal(int from, int to, const Pose2D& odometry) {
  const double d = std::hypot(odometry.x, odometry.y);
  if (const auto e = FindEdge(from, to)) {
    MapEdge& edge = edges_[*e];
    edge.distance = (edge.distance * edge.traversals + d) / (edge.traversals + 1);
    ++edge.traversals;
    return false;
  }
  AddEdge(MapEdge{from, to, odometry, d, 1});
  return true;
}

const std::vector<std::size_t>& TopoMap::EdgesOf(int node) const {
  return incident_.at(static_cast<std::size_t>(node));
}

}  // namespace fp
