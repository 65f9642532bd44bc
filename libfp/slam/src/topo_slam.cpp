#include "fp/slam/topo_slam.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fp {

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
    node.truth_poses.push_back(e.truth->pose);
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
  const std::optional<Pose2D> last_world = last_odometry_;
  last_odometry_ = e.odometry;
  if (map_.empty()) {
    if (options_.mapping) StartMap(e, out);
    return out;
  }
  const Localization loc = Localize(e, last_world);
  const bool was_sure =
      last_node_ >= 0 && out.event - last_node_event_ <= options_.localization.max_unsure_events;
  const Pose2D from_last = was_sure ? RelativePose(last_node_odometry_, e.odometry) : Pose2D{};
  if (options_.mapping && loc.new_place > *std::max_element(loc.nodes.begin(), loc.nodes.end())) {
    // No node matches well enough for this drive: a new place.
    AddPlace(e, was_sure, from_last, out);
    return out;
  }
  // Off the map (localization only) or not: the belief over the known nodes.
  std::vector<double> posterior = loc.nodes;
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
  out.entropy = loc.entropy;
  out.best_cost = loc.costs[static_cast<std::size_t>(best)];
  const bool sure = loc.entropy < options_.localization.entropy_threshold;
  if (options_.mapping && sure) UpdateNode(best, e, was_sure, from_last, out);
  if (sure) RememberSure(best, out.event, e.odometry);
  return out;
}

void TopoSlam::StartMap(const PlaceEvent& e, EventOutcome& out) {
  out.best_node = CreateNode(e);
  belief_ = {1.0};
  out.best_belief = 1.0;
  out.map_written = out.new_node = true;
  RememberSure(out.best_node, out.event, e.odometry);
}

TopoSlam::Localization TopoSlam::Localize(const PlaceEvent& e,
                                          const std::optional<Pose2D>& last_world) const {
  // One POMDP step over the nodes and "a place not in the map" (the last state).
  const LocalizationOptions& lo = options_.localization;
  const Pose2D drive = last_world ? RelativePose(*last_world, e.odometry) : Pose2D{};
  Drive d;
  d.distance = std::hypot(drive.x, drive.y);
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
  Localization loc;
  loc.costs.resize(n);
  std::vector<double> log_likelihood(n + 1);
  const PreparedQuery query = engine_.PrepareQuery(e.fingerprint);
  for (std::size_t s = 0; s < n; ++s) {
    const MapNode& node = map_.nodes()[s];
    loc.costs[s] = engine_
                       .BestWithin(engine_.PrepareReference(node.fingerprint), query,
                                   std::numeric_limits<double>::infinity())
                       ->cost;
    log_likelihood[s] =
        -loc.costs[s] / tau + PlaceTypeLogLikelihood(e.place.type, node.place.type, lo);
  }
  log_likelihood[n] =
      -options_.map_update.new_node_dissimilarity * static_cast<double>(e.fingerprint.size()) / tau;
  loc.nodes = UpdateBelief(prior, log_likelihood);
  loc.entropy = Entropy(loc.nodes);
  loc.new_place = loc.nodes[n];
  loc.nodes.pop_back();
  return loc;
}

void TopoSlam::AddPlace(const PlaceEvent& e, bool was_sure, const Pose2D& from_last,
                        EventOutcome& out) {
  const int id = CreateNode(e);
  if (was_sure) map_.AddTraversal(last_node_, id, from_last);
  belief_.assign(map_.size(), 0.0);
  belief_[static_cast<std::size_t>(id)] = 1.0;
  out.best_node = id;
  out.best_belief = 1.0;
  out.entropy = 0.0;
  out.map_written = out.new_node = true;
  RememberSure(id, out.event, e.odometry);
}

void TopoSlam::UpdateNode(int best, const PlaceEvent& e, bool was_sure, const Pose2D& from_last,
                          EventOutcome& out) {
  MapNode& node = map_.node(best);
  const MatchResult match = matcher_.Match(node.fingerprint, e.fingerprint);
  node.fingerprint = UpdateFingerprint(node.fingerprint, e.fingerprint, match, options_.map_update);
  ++node.visits;
  if (e.truth) {
    node.truth_poses.push_back(e.truth->pose);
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

void TopoSlam::RememberSure(int node, int event, const Pose2D& odometry) {
  last_node_ = node;
  last_node_event_ = event;
  last_node_odometry_ = odometry;
}

}  // namespace fp
