#include "fp/slam/node_grid.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "fp/common/error.h"

namespace fp {
namespace {

constexpr double kMaxCell = 1e9;  // cell coordinates beyond: the node is "unbounded"

}  // namespace

NodeGrid::NodeGrid(double cell_size) : cell_size_(cell_size) {
  if (!(cell_size > 0.0) || !std::isfinite(cell_size)) {
    throw Error("NodeGrid: the cell size must be positive and finite, not " +
                std::to_string(cell_size));
  }
}

std::uint64_t NodeGrid::Key(std::int64_t cx, std::int64_t cy) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(cx)) << 32) |
         static_cast<std::uint32_t>(cy);
}

void NodeGrid::Reset(const TopoMap& map, int first_node) {
  first_node_ = std::max(first_node, 0);
  size_ = 0;
  cells_.clear();
  index_.clear();
  unbounded_.clear();
  for (int id = first_node_; id < static_cast<int>(map.size()); ++id) Add(map, id);
}

void NodeGrid::Add(const TopoMap& map, int id) {
  const int next = first_node_ + static_cast<int>(size_);
  if (id != next || id >= static_cast<int>(map.size())) {
    throw Error("NodeGrid::Add: node " + std::to_string(id) + " is not the next one (" +
                std::to_string(next) + ")");
  }
  ++size_;
  const Pose2D& p = map.node(id).pose;
  const double cx = std::floor(p.x / cell_size_), cy = std::floor(p.y / cell_size_);
  if (!(std::abs(cx) < kMaxCell && std::abs(cy) < kMaxCell)) {  // NaN too
    unbounded_.push_back(id);
    return;
  }
  const auto [it, added] = index_.emplace(
      Key(static_cast<std::int64_t>(cx), static_cast<std::int64_t>(cy)), cells_.size());
  if (added) cells_.emplace_back();
  cells_[it->second].nodes.push_back(id);
}

void NodeGrid::Within(double x, double y, double radius, std::vector<int>& out) const {
  out.insert(out.end(), unbounded_.begin(), unbounded_.end());
  const double x0 = std::floor((x - radius) / cell_size_),
               x1 = std::floor((x + radius) / cell_size_);
  const double y0 = std::floor((y - radius) / cell_size_),
               y1 = std::floor((y + radius) / cell_size_);
  const double span = (x1 - x0 + 1.0) * (y1 - y0 + 1.0);
  const bool bounded = std::abs(x0) < kMaxCell && std::abs(x1) < kMaxCell &&
                       std::abs(y0) < kMaxCell && std::abs(y1) < kMaxCell;
  if (!bounded || !(span <= static_cast<double>(cells_.size()))) {
    for (const Cell& c : cells_) out.insert(out.end(), c.nodes.begin(), c.nodes.end());
    return;
  }
  for (auto cx = static_cast<std::int64_t>(x0); cx <= static_cast<std::int64_t>(x1); ++cx) {
    for (auto cy = static_cast<std::int64_t>(y0); cy <= static_cast<std::int64_t>(y1); ++cy) {
      const auto it = index_.find(Key(cx, cy));
      if (it == index_.end()) continue;
      const std::vector<int>& nodes = cells_[it->second].nodes;
      out.insert(out.end(), nodes.begin(), nodes.end());
    }
  }
}

}  // namespace fp
