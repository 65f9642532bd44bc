// The map's nodes of comparable poses (those of the odometry's frame, pomdp.h) by square cells
// of the plane: what lets the prediction's near moves, whose reach near_move_max_sigma bounds,
// visit the nodes within that reach instead of every node of the map (README,
// "slam/predict_comparable").
// A hash of cell coordinates rather than a k-d tree (nanoflann, as MRPT's point maps use): nodes
// arrive one at a time as the map grows, and the query is "every node within R", of a few cells.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "fp/slam/topo_map.h"

namespace fp {

class NodeGrid {
 public:
  /// Cells of `cell_size` metres (> 0, finite; else fp::Error).
  explicit NodeGrid(double cell_size = 16.0);

  /// The nodes of `map` with ids >= `first_node`, from scratch (their poses moved, or the first
  /// comparable node changed).
  void Reset(const TopoMap& map, int first_node);
  /// Appends node `id` of `map`, the next one: first_node() + size() (else fp::Error).
  void Add(const TopoMap& map, int id);

  int first_node() const { return first_node_; }
  /// Nodes held: ids first_node() .. first_node() + size() − 1.
  std::size_t size() const { return size_; }

  /// Appends to `out` every node held whose pose lies within `radius` of (x, y), and maybe a
  /// few more (those of the cells the disc touches; every node when a pose is not finite or
  /// when the disc covers more cells than the grid has), in no particular order.
  void Within(double x, double y, double radius, std::vector<int>& out) const;

 private:
  struct Cell {
    std::vector<int> nodes;
  };
  static std::uint64_t Key(std::int64_t cx, std::int64_t cy);

  double cell_size_;
  int first_node_ = 0;
  std::size_t size_ = 0;
  std::vector<Cell> cells_;
  std::unordered_map<std::uint64_t, std::size_t> index_;  // (cx, cy) → cells_ index
  std::vector<int> unbounded_;  // nodes whose pose is not finite or beyond ±10⁹ cells
};

}  // namespace fp
