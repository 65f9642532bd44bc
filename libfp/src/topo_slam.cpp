#include "fp/topo_slam.h"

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
      map_(std::move(initial)),
      belief_(UniformBelief(map_.size())) {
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
  last_odometry_ = e.odometry;
  const LocalizationOptions& lo = options_.localization;

  if (map_.empty()) {
    if (options_.mapping) {
      out.best_node = CreateNode(e);
      belief_ = {1.0};
      out.best_belief = 1.0;
      out.map_written = out.new_node = true;
      last_node_ = out.best_node;
    }
    return out;
  }

  // One POMDP step: prediction by the drive, correction by the observation.
  const std::vector<double> prior = PredictBelief(map_, belief_, driven, lo);
  const double tau = options_.matching.probability_temperature;
  std::vector<double> costs(map_.size());
  std::vector<double> log_likelihood(map_.size());
  double best_dissimilarity = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < map_.size(); ++s) {
    const MapNode& node = map_.nodes()[s];
    costs[s] = matcher_.Cost(node.fingerprint, e.fingerprint);
    log_likelihood[s] = -costs[s] / tau + PlaceTypeLogLikelihood(e.place.type, node.place.type, lo);
    best_dissimilarity = std::min(
        best_dissimilarity, Dissimilarity(costs[s], node.fingerprint.size(), e.fingerprint.size()));
  }
  std::vector<double> posterior = UpdateBelief(prior, log_likelihood);
  const double entropy = Entropy(posterior);
  const bool was_sure = last_node_ >= 0;

  if (options_.mapping && best_dissimilarity > options_.map_update.new_node_dissimilarity) {
    // Nowhere known looks like this: a new place.
    const int id = CreateNode(e);
    if (was_sure) map_.AddTraversal(last_node_, id, drive);
    belief_.assign(map_.size(), 0.0);
    belief_[static_cast<std::size_t>(id)] = 1.0;
    out.best_node = id;
    out.best_belief = 1.0;
    out.entropy = 0.0;
    out.map_written = out.new_node = true;
    last_node_ = id;
    return out;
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
      if (map_.AddTraversal(last_node_, best, drive)) {
        ++loop_closures_;
        out.loop_closure = true;
      }
    }
    out.map_written = true;
  }
  last_node_ = sure ? best : -1;
  return out;
}

}  // namespace fp
