// Topological localization as a POMDP ⟨S, A, T, O⟩ (paper §5, after Cassandra, Kaelbling &
// Kurien 1996): the states are the map's nodes, an action is the odometry driven between two
// place events, and the belief is updated by
//   b'(s') ∝ O(o, s', a) · Σ_s T(s, a, s') · b(s).
// T: from node s the robot either stayed, or drove along one of s's edges, or drove to a place
// that is not in the map yet. A move along an edge is weighted by a Gaussian of how far the
// drive is from the edge's: when both nodes were made in the odometry frame of the drive, of
// the displacement vector (drive − (pose(s') − pose(s))), else of the driven distance (drive −
// the edge's mean distance); staying is the same with an expected move of 0; σ =
// odometry_sigma + odometry_sigma_relative · expected distance. Between two nodes made in the
// drive's odometry frame that no edge joins, the robot may also have moved the way their poses
// say — how a loop closes: the drift between the two poses grows with the distance driven
// between their making, so σ gains drift_per_metre · |driven(s′) − driven(s)|, and the weight,
// `near_move_weight` · exp(−z²/2) · (odometry_sigma/σ)², is a density: a node whose pose says
// little (large σ) shares its weight with the many places that pose could be, up to σ =
// `near_move_max_sigma`, beyond which the pose says nothing the unmodelled move does not (it
// bounds the reach of near moves: with `odometry_sigma_relative` > 0, to
// (near_move_max_sigma − odometry_sigma) / odometry_sigma_relative from the drive's start). A move
// the map does not model (to any node, uniformly: what re-localizes a kidnapped robot and closes
// loops) weighs `unmodelled_move_weight`, a move to a new place `new_place_weight`; the weights of
// s's candidates are normalised. So a drive that an edge explains goes mostly along it, and one
// that nothing explains is shared between a new place and a jump to any node.
// O: the fingerprint likelihood exp(−cost/τ) (matcher.h) times P(place type), which is
// `place_type_agreement` when the observed type equals the node's, else its complement spread
// over the other types. Computed in log space, so large costs do not underflow.
#pragma once

#include <vector>

#include "fp/model/place.h"
#include "fp/slam/node_grid.h"
#include "fp/slam/topo_map.h"

namespace fp {

/// What the observation of a place not in the map is as likely as.
enum class NewPlaceLikelihood {
  /// The mean of the nodes' fingerprint likelihoods: the map's nodes are a sample of places, so
  /// a place not in it looks like an average one. It follows the sensors' own spread of costs
  /// (a camera's fingerprints cost several times what one laser's do, revisit or not). A small
  /// map is a poor sample: the mean also counts `new_place_prior_count` places at the fixed
  /// likelihood below.
  kMapAverage,
  /// A match of dissimilarity [mapping] new_node_dissimilarity (cost per feature).
  kFixed,
};

/// The motion model T: how the drive between two place events moves the belief (above). Keys of
/// INI section [localization] (localization_options.h).
struct MotionModelOptions {
  double unmodelled_move_weight = 0.1;
  double odometry_sigma = 0.5;           ///< metres
  double odometry_sigma_relative = 0.2;  ///< per metre of the candidate move
  /// Weight of "drove to a place not in the map" among a node's moves (0: never).
  double new_place_weight = 0.1;
  /// Weight of a move to a node no edge joins, where the two nodes' poses put it (a revisit).
  double near_move_weight = 0.5;
  /// Odometry drift between two nodes per metre driven between their making (metres/metre).
  double drift_per_metre = 0.015;
  /// A near move whose σ exceeds this (metres) is left out: a pose that vague says no more
  /// than the unmodelled move does, and without the bound every tracked node's near moves
  /// would reach every node of a large map.
  double near_move_max_sigma = 10.0;
};

/// The observation model O: the fingerprint and place type likelihoods, and what the
/// observation of a place not in the map is as likely as. Keys of INI section [localization].
struct ObservationOptions {
  double place_type_agreement = 0.8;
  /// A fingerprint's log-likelihood −cost/τ counts at most this many features' worth: an
  /// event's fingerprint of N features takes τ·max(1, N / this). An alignment's cost sums over
  /// its features, so it, and its spread between a revisit and another place, grow with how
  /// many features the sensors cut the same surroundings into (a camera's edges and patches
  /// beside two lasers' corners), while the evidence of one look at a place does not. 0: off.
  /// 12 is about what a single 180° laser sees, so that its fingerprints keep τ itself.
  double fingerprint_evidence_features = 12.0;
  NewPlaceLikelihood new_place_likelihood = NewPlaceLikelihood::kMapAverage;
  double new_place_prior_count = 5.0;
  /// The map average is taken over at most this many nodes, evenly spaced through the map (all
  /// of a smaller map): a sample of places, whose cost does not grow with the map.
  int new_place_sample = 64;
};

/// H(p) = −Σ p log p (nats), with 0 log 0 = 0.
double Entropy(const std::vector<double>& belief);

/// The uniform belief over n nodes (global localization starts here).
std::vector<double> UniformBelief(std::size_t n);

/// The drive between two place events.
struct Drive {
  double distance = 0.0;  ///< metres
  /// Displacement (dx, dy) in the odometry frame, when known.
  bool has_displacement = false;
  double dx = 0.0;
  double dy = 0.0;
  /// Where the robot stood as the drive began, in the map's frame (topo_slam.h: the odometry
  /// there, as re-anchored on the scans), when known: the moves between nodes whose poses are
  /// comparable with it start there, not at the node's pose. A node is a place a metre or two
  /// wide; a robot that left from its far side is not where a drive from its pose would put it.
  bool has_start = false;
  double start_x = 0.0;
  double start_y = 0.0;
};

/// Σ_s T(s, a, s') b(s) for every node s' and for "a place not in the map".
struct BeliefPrediction {
  std::vector<double> nodes;  ///< with capacity for one more (a caller appends "new place")
  double new_place = 0.0;
  /// What every node got from the moves to anywhere (the unmodelled moves and the pooled mass,
  /// spread uniformly): a node in `nodes` that no move reached holds exactly this.
  double background = 0.0;
  /// The nodes that the belief's own moves reached (stayed at, along an edge, near), each once:
  /// the nodes the motion model makes plausible.
  std::vector<int> reached;
};

/// The prediction step for `drive`. `belief` has one entry per map node; nodes with ids >=
/// `first_same_frame_node` were made in the drive's odometry frame (their poses compare with
/// its displacement). `pooled` is belief mass that no node holds (a sparse belief's pruned
/// nodes, topo_slam.h): the robot may be anywhere with it, so it is spread over every node, as
/// an unmodelled move is. `grid`, when given, holds exactly the nodes from
/// `first_same_frame_node` on (else fp::Error): the near moves then visit only the nodes within
/// their reach (near_move_max_sigma) instead of all; the result is the same, bit for bit.
BeliefPrediction PredictBelief(const TopoMap& map, const std::vector<double>& belief,
                               const Drive& drive, int first_same_frame_node,
                               const MotionModelOptions& options, double pooled = 0.0,
                               const NodeGrid* grid = nullptr);

/// log P(observed type | node type) for one node.
double PlaceTypeLogLikelihood(PlaceType observed, PlaceType node,
                              const ObservationOptions& options);

/// b'(s') ∝ exp(log_likelihood[s']) · prior[s'], normalised. If every product is 0 (the
/// prior excludes every node the observation allows), the normalised likelihood alone. Throws
/// fp::Error when the likelihoods are not finite numbers (no belief can be made of them).
std::vector<double> UpdateBelief(const std::vector<double>& prior,
                                 const std::vector<double>& log_likelihood);

}  // namespace fp
