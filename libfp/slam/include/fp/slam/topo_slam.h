// The topological SLAM loop of paper §5 on place events (events/place_event.h): at each new place
// the robot has a fingerprint, a place description, its laser scan and the odometry driven since
// the last place; one POMDP step (pomdp.h) updates the belief over the map's nodes and over one
// more state, "a place not in the map". That state's prior is the share of the drive that the
// map's moves do not explain; its likelihood is the mean of the nodes' fingerprint likelihoods
// (or a match of dissimilarity `new_node_dissimilarity`: pomdp.h, new_place_likelihood). The most
// probable nodes are also checked by their scans (scan_verification.h). A place is new when no
// node matches well enough for the drive. Then:
//   - "new place" is the most probable state: a new node (when mapping), joined by an edge to
//     the previous node when the robot was sure of that one (at most max_unsure_events
//     events ago); the robot is now at it;
//   - otherwise, H(b) < α (entropy over all states, nats): the believed node's fingerprint is
//     updated (fingerprint_update.h) and the drive from the previous node is recorded; a new
//     edge between two known nodes closes a loop;
//   - otherwise no map write: the robot keeps localizing.
// Sure means H(b) < α with the mass on the node, not on "a place not in the map". The odometry's
// frame is re-anchored on the scans (odometry_frame.h), so that new nodes are placed where the
// walls are.
// At scale (align_nodes = plausible, localization_options.h): an event aligns its fingerprint
// exactly only with the nodes the motion model reaches from the belief, an even sample of the map
// (which the new-place likelihood averages), the nodes nearest the robot and, when the robot may
// be lost (not sure at the previous event, with lost_pooled_mass of its belief pooled), the top_k
// of lowest cost (MapMatcher::TopK, map_matcher.h). Every other node is taken to look like an
// average place (the new-place likelihood) and its posterior mass is pooled with that of nodes
// below belief_floor: kept, and spread over every node at the next prediction, as an unmodelled
// move is. The dense loop (align_nodes = all) is the reference.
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
#include "fp/events/place_event.h"
#include "fp/matching/cost_model.h"
#include "fp/matching/global_alignment.h"
#include "fp/matching/map_matcher.h"
#include "fp/slam/fingerprint_update.h"
#include "fp/slam/localization_options.h"
#include "fp/slam/map_relaxation.h"
#include "fp/slam/node_grid.h"
#include "fp/slam/odometry_frame.h"
#include "fp/slam/pomdp.h"
#include "fp/slam/scan_verification.h"
#include "fp/slam/topo_map.h"

namespace fp {

struct TopoSlamOptions {
  bool mapping = true;  ///< false: localization only, the map is never written
  LocalizationOptions localization;
  MapUpdateOptions map_update;
  CostOptions matching;
  MapRelaxationOptions relaxation;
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
  /// Nodes the whole-map searches looked at so far, by their bounds or exactly: the searches'
  /// work, which grows with the map.
  std::uint64_t searched_nodes() const { return searched_nodes_; }
  /// ICP alignments of the event's scan against the nodes' so far (the scan check's work).
  std::uint64_t scan_alignments() const { return scans_.alignments(); }
  /// Each node's pose when it was made (the map's poses before any relaxation moved them).
  const std::vector<Pose2D>& poses_as_made() const { return poses_as_made_; }
  /// Relaxations of the map (map_relaxation.h) so far, and the seconds they took.
  int relaxations() const { return relaxation_ ? relaxation_->relaxations() : 0; }
  double relaxation_seconds() const { return relaxation_seconds_; }

 private:
  /// The POMDP step of one event: the posterior over the nodes and over "a place not in the
  /// map", its entropy (over both), each node's matching cost and scan verification.
  struct Localization {
    std::vector<double> nodes;
    double new_place = 0.0;
    double entropy = 0.0;
    std::vector<double> costs;   ///< of the nodes aligned (NaN elsewhere)
    std::vector<int> rotations;  ///< their best rotations
    std::vector<char> aligned;   ///< whether each node's fingerprint was aligned exactly
    ScanVerifications alignments;
    /// The share of the prior over the nodes that the nodes not aligned held.
    double untracked_prior = 0.0;
    /// Nodes a search of the whole map looked at (bounds or exact costs; 0 without a search).
    std::size_t searched_nodes = 0;
  };
  /// `search_all`: also align the top_k nodes of lowest cost (align_nodes = plausible): the
  /// robot may be lost.
  Localization Localize(const PlaceEvent& event, const std::optional<Pose2D>& last_odometry,
                        bool search_all) const;
  // Aligns node `s`'s fingerprint with the query into `loc` (once).
  void AlignNode(std::size_t s, const MapQuery& query, Localization& loc) const;
  // Aligns the top_k nodes of lowest cost (MapMatcher::TopK: nodes skipped by lower bounds).
  void AlignLowestCosts(const MapQuery& query, Localization& loc) const;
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
  // The scan check's view of this event (scan_verification.h).
  ScanCheckQuery ScanQuery(const PlaceEvent& event) const;
  // The robot is sure it is at `node`: where the node's scan fit puts it, the odometry's frame
  // is re-anchored (odometry_frame.h) and the drift is counted from the node's making.
  void AnchorOnNode(int node, const Localization& loc, const Pose2D& odometry);
  // On a map of another session, after anchoring and before this session made a node: no
  // checked node's scan fits and the robot believes itself off the map, event after event (a
  // few where the anchor puts it near a node, more elsewhere), so the anchor is wrong (or the
  // robot was carried off): it is dropped and the robot is lost again (odometry_frame.h,
  // Unanchor).
  void DropAnchorWhenContradicted(const PlaceEvent& event, const Localization& loc);
  // The event's vertex and edges in the pose graph (map_relaxation.h): made node `made`, or at
  // node `at` (sure of it) and `reframed_on` (its scan fits almost exactly); a loop closed:
  // the map is relaxed and the odometry's frame re-anchored where it puts the robot.
  void RecordForRelaxation(const PlaceEvent& event, const EventOutcome& out, int made, int at,
                           std::optional<int> reframed_on, const ScanVerifications& checked);

  TopoSlamOptions options_;
  GlobalAlignment matcher_;  ///< paths for the map update
  /// The nodes' fingerprints, prepared for exact costs and the top-k (the same costs, fast;
  /// the fingerprints themselves are the map's, not copied).
  MapMatcher nodes_by_fingerprint_;
  ScanVerifier scans_;  ///< the nodes' scans, checked against an event's
  /// The nodes from FirstComparableNode() on, by cell: the prediction's near moves (pomdp.h).
  NodeGrid near_grid_;
  double driven_ = 0.0;  ///< metres driven between this session's events
  TopoMap map_;
  std::vector<double> belief_;
  double pooled_ = 0.0;  ///< belief mass no node holds (align_nodes = plausible), spread over all
  /// The nodes tracked explained the last event worse than an average place (Process).
  bool maybe_lost_ = false;
  int events_ = 0;
  int loop_closures_ = 0;
  std::uint64_t fingerprint_alignments_ = 0;
  std::uint64_t map_searches_ = 0;
  std::uint64_t searched_nodes_ = 0;
  std::optional<Pose2D> last_odometry_;
  int last_node_ = -1;              ///< node of the previous event when the robot was sure of it
  int first_session_node_ = 0;      ///< nodes from here on were made in this session
  OdometryFrame frame_;             ///< where the odometry lies in the map's frame
  int contradicted_events_ = 0;     ///< events in a row that contradicted the anchor
  int contradicted_on_ground_ = 0;  ///< of them, where it put the robot near a node
  /// The pose graph of this session's events (a map begun in this session, mapping on).
  std::optional<MapRelaxation> relaxation_;
  double relaxation_seconds_ = 0.0;
  std::vector<Pose2D> poses_as_made_;
  int last_node_event_ = -1;   ///< the event at which the robot was last sure (of last_node_)
  Pose2D last_node_odometry_;  ///< and its odometry then
};

}  // namespace fp
