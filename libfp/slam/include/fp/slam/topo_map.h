// The topological map (paper §5): nodes are places, each with the place's mean fingerprint, its
// place type and doors; edges join places the robot drove between, with the odometry of the
// drive. Node ids are dense indices 0..N-1 and nodes are never removed, so a belief over the
// map is a plain vector indexed by node id. (MRPT's hmtslam classes are broken in Debian's
// MRPT 2.5.8 and a graph this small needs nothing of CDirectedGraph;
// docs/design.md "MRPT pitfalls".)
#pragma once

#include <optional>
#include <vector>

#include "fp/model/packed_fingerprint.h"
#include "fp/model/place.h"
#include "fp/model/place_scan.h"

namespace fp {

struct MapNode {
  int id = -1;
  /// The place's fingerprint, in the frame of the robot when the node was created; updated
  /// by FingerprintUpdate while the robot is sure it is here. Packed (packed_fingerprint.h):
  /// read it with fingerprint.Unpack(), set it with PackedFingerprint(f).
  PackedFingerprint fingerprint;
  PlaceDescription place;
  /// Where the node was created, in the map's frame: the odometry's, re-anchored each time
  /// the robot was sure of a node (topo_slam.h).
  Pose2D pose;
  /// Place events merged into this node (its creation counts as one).
  int visits = 1;
  /// The laser scan the node was made from (robot frame at `pose`), to verify a revisit by
  /// aligning scans (scan_alignment.h); empty without lasers.
  PlaceScan scan;
  /// Distance driven when the node was made (metres), counted from the node the robot was last
  /// anchored on (topo_slam.h): it bounds the odometry drift between two nodes' poses (pomdp.h).
  double driven_m = 0.0;
  /// Evaluation only: the true positions and rooms of the places merged into this node, when
  /// a ground truth was given (room -1 = unknown). Never used by localization.
  std::vector<Pose2D> truth_poses;
  std::vector<int> truth_rooms;
};

struct MapEdge {
  int from = -1;
  int to = -1;
  /// Odometry of the first drive from `from` to `to`, in the robot frame at `from`.
  Pose2D odometry;
  /// Mean driven distance over all traversals (either direction), metres.
  double distance = 0.0;
  int traversals = 1;
};

class TopoMap {
 public:
  /// Adds a node; its id is set to the next index, which is returned.
  int AddNode(MapNode node);

  /// Records a drive from `from` to `to` (ids, distinct) with `odometry`: a new edge, or the
  /// existing one between the two (either direction) with its distance averaged in. Returns
  /// true when the edge is new. Throws fp::Error for unknown ids.
  bool AddTraversal(int from, int to, const Pose2D& odometry);

  /// The edge between a and b in either direction, if any.
  std::optional<std::size_t> FindEdge(int a, int b) const;

  /// Indices of the edges that touch `node`.
  const std::vector<std::size_t>& EdgesOf(int node) const;

  std::size_t size() const { return nodes_.size(); }
  bool empty() const { return nodes_.empty(); }
  const std::vector<MapNode>& nodes() const { return nodes_; }
  const std::vector<MapEdge>& edges() const { return edges_; }
  const MapNode& node(int id) const { return nodes_.at(static_cast<std::size_t>(id)); }
  MapNode& node(int id) { return nodes_.at(static_cast<std::size_t>(id)); }

  /// Appends an edge as read from a file (no merging). Throws fp::Error for unknown ids.
  void AddEdge(const MapEdge& edge);

 private:
  std::vector<MapNode> nodes_;
  std::vector<MapEdge> edges_;
  std::vector<std::vector<std::size_t>> incident_;
};

}  // namespace fp
