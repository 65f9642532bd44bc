#include "fp/slam/topo_slam.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fp {

Pose2D RelativePose(const Pose2D& a, const Pose2D& b) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double c = std::cos(a.phi);
  const double s = std::sin(a.phi);
  double dphi = std::remainder(b.phi - a.phi, 2.0 * M_PI);
  return {c * dx + s * dy, -s * dx + c * dy, dphi};
}

TopoSlam::TopoSlam(TopoSlamOptions options, TopoMap initial)
    : options_(std::move(options)),
      matcher_(CostModel(options_.matching), /*with_uncertainty=*/true),
      engine_(CostModel(options_.matching), AllRotationOptions{/*with_uncertainty=*/true}),
      map_(std::move(initial)),
      belief_(UniformBelief(map_.size())),
      first_session_node_(static_cast<int>(map_.size())) {
  options_.localization.Validate();
  options_.map_update.Validate();
  options_.matching.Validate();
}

int TopoSlam::CreateNode(const PlaceEvent& e) {
  MapNode node;
  node.fingerprint = e.fingerprint;
  node.fingerprint.id = "node_" + std::to_string(map_.size());
  node.place = e.place;
  node.pose = e.odometry;
  if (e.truth) {
    node.truth_poses.push_back({e.truth->x, e.truth->y, e.truth->phi});
    node.truth_rooms.push_back(e.truth->room);
  }
  return map_.AddNode(std::move(node));
}

EventOutcome TopoSlam::Process(const PlaceEvent& e) {
  EventOutcome out;
  out.event = events_++;
  out.timestamp = e.timestamp;
  out.odometry = e.odometry;
  out.truth = e.truth;
  const Pose2D drive = last_odometry_ ? RelativePose(*last_odometry_, e.odometry) : Pose2D{};
  const double driven = std::hypot(drive.x, drive.y);
  const std::optional<Pose2D> last_world = last_odometry_;
  last_odometry_ = e.odometry;
  const LocalizationOptions& lo = options_.localization;

  if (map_.empty()) {
    if (options_.mapping) {
      out.best_node = CreateNode(e);
      belief_ = {1.0};
      out.best_belief = 1.0;
      out.map_written = out.new_node = true;
      last_node_ = out.best_node;
      last_node_event_ = out.event;
      last_node_odometry_ = e.odometry;
    }
    return out;
  }

  // One POMDP step over the nodes and "a place not in the map" (the last state).
  Drive d;
  d.distance = driven;
  if (last_world) {
    d.has_displacement = true;
    d.dx = e.odometry.x - last_world->x;
    d.dy = e.odometry.y - last_world->y;
  }
  const BeliefPrediction prediction = PredictBelief(map_, belief_, d, first_session_node_, lo);
  std::vector<double> prior = prediction.nodes;
  prior.push_back(prediction.new_place);
  const double tau = options_.matching.probability_temperature;
  const std::size_t n = map_.size();
  std::vector<double> costs(n);
  std::vector<double> log_likelihood(n + 1);
  const PreparedQuery query = engine_.PrepareQuery(e.fingerprint);
  for (std::size_t s = 0; s < n; ++s) {
    const MapNode& node = map_.nodes()[s];
    costs[s] = engine_
                   .BestWithin(engine_.PrepareReference(node.fingerprint), query,
                               std::numeric_limits<double>::infinity())
                   ->cost;
    log_likelihood[s] = -costs[s] / tau + PlaceTypeLogLikelihood(e.place.type, node.place.type, lo);
  }
  log_likelihood[n] =
      -options_.map_update.new_node_dissimilarity * static_cast<double>(e.fingerprint.size()) / tau;
  std::vector<double> posterior = UpdateBelief(prior, log_likelihood);
  const double entropy = Entropy(posterior);
  const double p_new = posterior[n];
  posterior.pop_back();
  // The last node the robot was sure of, if that was at most kMaxUnsureEvents events ago: the
  // drive from there is recorded when the robot is sure again (so a loop closes even when the
  // first sight of the known place was not yet sure enough).
  constexpr int kMaxUnsureEvents = 3;
  const bool was_sure = last_node_ >= 0 && out.event - last_node_event_ <= kMaxUnsureEvents;
  const Pose2D from_last = was_sure ? RelativePose(last_node_odometry_, e.odometry) : Pose2D{};

  if (options_.mapping && p_new > *std::max_element(posterior.begin(), posterior.end())) {
    // No node matches well enough for this drive: a new place.
    const int id = CreateNode(e);
    if (was_sure) map_.AddTraversal(last_node_, id, from_last);
    belief_.assign(map_.size(), 0.0);
    belief_[static_cast<std::size_t>(id)] = 1.0;
    out.best_node = id;
    out.best_belief = 1.0;
    out.entropy = 0.0;
    out.map_written = out.new_node = true;
    last_node_ = id;
    last_node_event_ = out.event;
    last_node_odometry_ = e.odometry;
    return out;
  }

  // Off the map (localization only) or not: the belief over the known nodes.
  double known = 0.0;
  for (double p : posterior) known += p;
  if (known > 0.0) {
    for (double& p : posterior) p /= known;
  }
  belief_ = std::move(posterior);
  const auto best =
      static_cast<int>(std::max_element(belief_.begin(), belief_.end()) - belief_.begin());
  out.best_node = best;
  out.best_belief = belief_[static_cast<std::size_t>(best)];
  out.entropy = entropy;
  out.best_cost = costs[static_cast<std::size_t>(best)];
  const bool sure = entropy < lo.entropy_threshold;
  if (options_.mapping && sure) {
    MapNode& node = map_.node(best);
    const MatchResult match = matcher_.Match(node.fingerprint, e.fingerprint);
    node.fingerprint =
        UpdateFingerprint(node.fingerprint, e.fingerprint, match, options_.map_update);
    ++node.visits;
    if (e.truth) {
      node.truth_poses.push_back({e.truth->x, e.truth->y, e.truth->phi});
      node.truth_rooms.push_back(e.truth->room);
    }
    if (was_sure && last_node_ != best) {
      // A new edge between two nodes already in the (connected) map closes a loop.
      if (map_.AddTraversal(last_node_, best, from_last)) {
        ++loop_closures_;
        out.loop_closure = true;
      }
    }
    out.map_written = true;
  }
  if (sure) {
    last_node_ = best;
    last_node_event_ = out.event;
    last_node_odometry_ = e.odometry;
  }
  return out;
}

}  // namespace fp
