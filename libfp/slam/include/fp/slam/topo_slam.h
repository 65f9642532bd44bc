// The topological SLAM loop of paper §5 on place events: at each new place the robot has a
// fingerprint, a place description, its laser scan and the odometry driven since the last
// place; one POMDP step (pomdp.h) updates the belief over the map's nodes and over one more
// state, "a place not in the map". That state's prior is the share of the drive that the
// map's moves do not explain; its likelihood is the mean of the nodes' fingerprint likelihoods
// (or a match of dissimilarity `new_node_dissimilarity`: pomdp.h, new_place_likelihood). The
// fingerprint of one 180° laser tells few places apart, so the most probable nodes are also
// checked by aligning the event's scan with the scans the node was made from (its surroundings,
// scan_alignment.h): the ICP fit and how near the node it puts the robot weigh in the
// likelihood. A place is new when no node matches well enough for the drive. Then:
//   - "new place" is the most probable state: a new node (when mapping), joined by an edge to
//     the previous node when the robot was sure of that one (at most max_unsure_events
//     events ago); the robot is now at it;
//   - otherwise, H(b) < α (entropy over all states, nats): the believed node's fingerprint is
//     updated (fingerprint_update.h) and the drive from the previous node is recorded; a new
//     edge between two known nodes closes a loop;
//   - otherwise no map write: the robot keeps localizing.
// Sure means H(b) < α with the mass on the node, not on "a place not in the map". Whenever a
// checked node's scan fits the event's almost exactly, the odometry's frame is re-anchored where
// the fit puts the robot (Reframe), so that new nodes are placed where the walls are.
// At scale (align_nodes = plausible, pomdp.h): an event aligns its fingerprint exactly only with
// the nodes the motion model reaches from the belief, an even sample of the map (which the
// new-place likelihood averages), the nodes nearest the robot and, when the robot may be lost
// (not sure at the previous event, with lost_pooled_mass of its belief pooled), the top_k of
// lowest cost (MapMatcher::TopK, map_matcher.h). Every other node is taken to look like an
// average place (the new-place likelihood) and its posterior mass is
// pooled with that of nodes below belief_floor: kept, and spread over every node at the next
// prediction, as an unmodelled move is. The dense loop (align_nodes = all) is the reference.
// With an initial map and mapping off this is global localization from a uniform belief;
// nodes of an initial map were made in another odometry frame, so their poses are not compared
// with this session's drives (only the driven distance is), and their scans, when the map file
// has them, are aligned from the node's own spot.
#pragma once

#include <cstdint>

#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "fp/common/truth_io.h"
#include "fp/matching/all_rotation_alignment.h"
#include "fp/matching/cost_model.h"
#include "fp/matching/global_alignment.h"
#include "fp/matching/map_matcher.h"
#include "fp/matching/scan_alignment.h"
#include "fp/slam/fingerprint_update.h"
#include "fp/slam/node_grid.h"
#include "fp/slam/pomdp.h"
#include "fp/slam/topo_map.h"

namespace fp {

/// What the robot has at one place.
struct PlaceEvent {
  double timestamp = 0.0;
  /// Odometry-integrated pose at the event (odometry frame).
  Pose2D odometry;
  Fingerprint fingerprint;
  PlaceDescription place;
  /// The merged laser scan at the event (robot frame); empty without lasers.
  PlaceScan scan;
  /// The scans of the last few metres driven, in the same frame (scan_odometry.h): what a new
  /// node keeps to verify later visits; empty: the scan.
  PlaceScan surroundings;
  /// Ground truth, for evaluation only (never used by the loop's decisions).
  std::optional<TruthRecord> truth;
};

struct TopoSlamOptions {
  bool mapping = true;  ///< false: localization only, the map is never written
  LocalizationOptions localization;
  MapUpdateOptions map_update;
  CostOptions matching;
};

/// One line of the trace.
struct EventOutcome {
  int event = 0;
  double timestamp = 0.0;
  Pose2D odometry;
  int best_node = -1;        ///< argmax of the belief after the event (-1: empty map)
  double best_belief = 0.0;  ///< its probability
  /// The probability of "a place not in the map" after the event (the POMDP's extra state),
  /// before best_belief is normalised over the nodes: with mapping, above every node's it makes
  /// a new node; without, the robot believes itself off the map, whatever best_belief says.
  double new_place_belief = 0.0;
  double entropy = 0.0;    ///< H(b) after the event, nats
  double best_cost = 0.0;  ///< matching cost against the best node (0 for a new node)
  bool map_written = false;
  bool new_node = false;
  bool loop_closure = false;
  std::optional<TruthRecord> truth;
};

class TopoSlam {
 public:
  /// Starts from `initial` (may be empty); a non-empty initial map starts from a uniform belief.
  explicit TopoSlam(TopoSlamOptions options, TopoMap initial = TopoMap());

  TopoSlam(const TopoSlam&) = delete;
  TopoSlam& operator=(const TopoSlam&) = delete;

  /// One place event: a POMDP step, then the gated map write. Returns the trace line.
  EventOutcome Process(const PlaceEvent& event);

  const TopoMap& map() const { return map_; }
  /// The belief over the nodes, the pooled mass spread over all (sums to 1 on a non-empty map).
  std::vector<double> belief() const;
  int loop_closures() const { return loop_closures_; }
  /// Exact fingerprint alignments computed so far, over all events (the scale benchmark's
  /// share_exact; with align_nodes = all, every node at every event).
  std::uint64_t fingerprint_alignments() const { return fingerprint_alignments_; }
  /// Events that searched the whole map for its top_k (align_nodes = plausible: the robot may
  /// have been lost).
  std::uint64_t map_searches() const { return map_searches_; }

 private:
  /// A node's scan checked against an event's: where it puts the robot and its evidence
  /// (the log-likelihood term / scan_weight; > 0: the robot is at the node).
  struct Verification {
    ScanAlignment alignment;
    double evidence = 0.0;
  };
  /// The nodes whose scans an event checked, in node order (a few of the map's: a dense
  /// per-node array would be most of a tracking event's cost at 100,000 nodes).
  using Verifications = std::map<std::size_t, Verification>;
  /// The POMDP step of one event: the posterior over the nodes and over "a place not in the
  /// map", its entropy (over both), each node's matching cost and scan verification.
  struct Localization {
    std::vector<double> nodes;
    double new_place = 0.0;
    double entropy = 0.0;
    std::vector<double> costs;   ///< of the nodes aligned (NaN elsewhere)
    std::vector<int> rotations;  ///< their best rotations
    std::vector<char> aligned;   ///< whether each node's fingerprint was aligned exactly
    Verifications alignments;
  };
  /// `search_all`: also align the top_k nodes of lowest cost (align_nodes = plausible): the
  /// robot may be lost.
  Localization Localize(const PlaceEvent& event, const std::optional<Pose2D>& last_odometry,
                        bool search_all) const;
  // Aligns node `s`'s fingerprint with the query into `loc` (once).
  void AlignNode(std::size_t s, const MapQuery& query, Localization& loc) const;
  // Aligns the top_k nodes of lowest cost (MapMatcher::TopK: nodes skipped by lower bounds).
  void AlignLowestCosts(const MapQuery& query, Localization& loc) const;
  // The nodes with scans whose poses are comparable with the odometry's, nearest `robot`.
  std::vector<std::size_t> NearestNodes(const Pose2D& robot, std::size_t count) const;
  // After an event, align_nodes = plausible: the mass of the nodes not aligned or below
  // belief_floor moves to the pool.
  void PoolUnlikelyNodes(const std::vector<char>& aligned);
  // The map's first node (an empty map, mapping on).
  void StartMap(const PlaceEvent& event, EventOutcome& out);
  // A new node for a place not in the map, joined to the last sure node.
  void AddPlace(const PlaceEvent& event, bool was_sure, const Pose2D& from_last, EventOutcome& out);
  // The sure node `best` updated with what is seen, and the edge from the last sure node.
  void UpdateNode(int best, const PlaceEvent& event, bool was_sure, const Pose2D& from_last,
                  EventOutcome& out);
  void RememberSure(int node, int event, const Pose2D& odometry);
  int CreateNode(const PlaceEvent& event);
  // The temperature of this event's fingerprint likelihoods (pomdp.h,
  // fingerprint_evidence_features).
  double EventTemperature(const PlaceEvent& event) const;
  // log P(observation | a place not in the map), from the fingerprint likelihoods of the
  // nodes in `sample` (pomdp.h, new_place_likelihood).
  double NewPlaceLogLikelihood(const PlaceEvent& event, const std::vector<double>& log_likelihood,
                               const std::vector<std::size_t>& sample) const;
  // Adds to `log_likelihood` the scan verification of the most probable aligned nodes (pomdp.h).
  Verifications VerifyByScans(const PlaceEvent& event, const std::vector<double>& prior,
                              const std::vector<char>& aligned,
                              std::vector<double>& log_likelihood) const;
  // Each scan fit against a node of the loaded map also speaks for the map's `eligible` nodes
  // near where it puts the robot, with the evidence of its overlap at their distance, where
  // that is better (share_map_scan_fits).
  void ShareScanFits(const std::vector<std::size_t>& eligible, Verifications& verified,
                     std::vector<double>& evidence) const;
  // ICP of the event's scan against node `s` (of a comparable pose) from the odometry's guess
  // (and, where the drift may exceed a place, from around it): the best fit the drift allows.
  std::optional<ScanAlignment> AlignWithinDrift(std::size_t s, const PreparedScan& query,
                                                const Pose2D& guess) const;
  // The robot is sure it is at `node`, where the scans put it: the odometry's frame is
  // re-anchored there, so the drift since is forgotten (and, the first time on a map of another
  // session, the map's poses become comparable with the odometry's).
  void Anchor(int node, const ScanAlignment& at_node, const Pose2D& odometry);
  // Where one of the checked nodes' scans fits the event's almost exactly
  // (reframe_overlap), the odometry's frame is re-anchored there, whatever the belief: the
  // metric part of the map then stays consistent even through places that become new nodes.
  void Reframe(const PlaceEvent& event, const Localization& loc);
  // An odometry reading in the map's frame.
  Pose2D MapPose(const Pose2D& odometry) const { return ComposePose(map_from_odometry_, odometry); }
  // Nodes from here on have poses comparable with MapPose: all once anchored, else this
  // session's.
  int FirstComparableNode() const { return anchored_ ? 0 : first_session_node_; }

  TopoSlamOptions options_;
  GlobalAlignment matcher_;  ///< paths for the map update
  /// The nodes' fingerprints, prepared for exact costs and the top-k (the same costs, fast;
  /// the fingerprints themselves are the map's, not copied).
  MapMatcher nodes_by_fingerprint_;
  ScanAligner scans_;  ///< ICP of an event's scan against a node's
  std::vector<std::unique_ptr<PreparedScan>> node_scans_;  ///< per node, ready to align
  /// The nodes from FirstComparableNode() on, by cell: the prediction's near moves (pomdp.h).
  NodeGrid near_grid_;
  double driven_ = 0.0;  ///< metres driven between this session's events
  TopoMap map_;
  std::vector<double> belief_;
  double pooled_ = 0.0;  ///< belief mass no node holds (align_nodes = plausible), spread over all
  int events_ = 0;
  int loop_closures_ = 0;
  std::uint64_t fingerprint_alignments_ = 0;
  std::uint64_t map_searches_ = 0;
  std::optional<Pose2D> last_odometry_;
  int last_node_ = -1;          ///< node of the previous event when the robot was sure of it
  int first_session_node_ = 0;  ///< nodes from here on were made in this session
  /// map pose = map_from_odometry_ ⊕ odometry; identity until the first anchor.
  Pose2D map_from_odometry_;
  bool anchored_ = true;       ///< false on a map of another session until the robot is sure on it
  int last_node_event_ = -1;   ///< the event at which the robot was last sure (of last_node_)
  Pose2D last_node_odometry_;  ///< and its odometry then
};

}  // namespace fp
