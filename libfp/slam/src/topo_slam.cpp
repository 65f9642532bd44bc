#include "fp/slam/topo_slam.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "fp/matching/matcher.h"

namespace fp {
namespace {

// The nodes whose likelihoods the new-place likelihood averages: all of a map of at most
// `size` nodes, else `size` evenly spaced through it.
std::vector<std::size_t> NewPlaceSample(std::size_t nodes, int size) {
  const auto k = static_cast<std::size_t>(std::max(size, 1));
  std::vector<std::size_t> sample;
  if (nodes <= k) {
    for (std::size_t s = 0; s < nodes; ++s) sample.push_back(s);
  } else {
    for (std::size_t j = 0; j < k; ++j) sample.push_back(j * nodes / k);
  }
  return sample;
}

// The map holds the nodes' fingerprints: the matcher keeps only what costs need.
MapMatcherOptions FingerprintlessMatcher() {
  MapMatcherOptions o;
  o.keep_fingerprints = false;
  return o;
}

}  // namespace

TopoSlam::TopoSlam(TopoSlamOptions options, TopoMap initial)
    : options_(std::move(options)),
      matcher_(CostModel(options_.matching), /*with_uncertainty=*/true),
      nodes_by_fingerprint_({}, CostModel(options_.matching), FingerprintlessMatcher()),
      scans_(options_.localization.scan_check, options_.localization.motion),
      map_(std::move(initial)),
      belief_(UniformBelief(map_.size())),
      first_session_node_(static_cast<int>(map_.size())),
      frame_(options_.localization.anchoring, /*anchored=*/map_.empty(), first_session_node_) {
  std::size_t features = 0;
  for (const MapNode& node : map_.nodes()) features += node.fingerprint.size();
  nodes_by_fingerprint_.Reserve(map_.size(), features);
  scans_.Reserve(map_.size());
  for (const MapNode& node : map_.nodes()) {
    scans_.AddNode(node.scan);
    nodes_by_fingerprint_.Add(node.fingerprint.Unpack());
  }
  near_grid_.Reset(map_, frame_.FirstComparableNode());
  for (const MapNode& node : map_.nodes()) poses_as_made_.push_back(node.pose);
  if (options_.mapping && map_.empty() && options_.relaxation.relax) {
    relaxation_.emplace(options_.relaxation);
  }
  options_.relaxation.Validate();
  options_.localization.Validate();
  options_.map_update.Validate();
  options_.matching.Validate();
  if (!map_.empty() && options_.localization.search.align_nodes == NodeAlignment::kPlausible) {
    // Anywhere on the map: all of the uniform belief is pooled (nothing to track yet).
    belief_.assign(map_.size(), 0.0);
    pooled_ = 1.0;
    maybe_lost_ = true;
  }
}

std::vector<double> TopoSlam::belief() const {
  std::vector<double> b = belief_;
  for (double& p : b) p += pooled_ / static_cast<double>(b.size());
  return b;
}

int TopoSlam::CreateNode(const PlaceEvent& e) {
  MapNode node;
  Fingerprint fingerprint = e.fingerprint;
  fingerprint.id = "node_" + std::to_string(map_.size());
  node.fingerprint = PackedFingerprint(fingerprint);
  node.place = e.place;
  node.pose = frame_.MapPose(e.odometry);
  node.scan = e.surroundings.empty() ? e.scan : e.surroundings;
  node.driven_m = driven_;
  scans_.AddNode(node.scan);
  nodes_by_fingerprint_.Add(fingerprint);
  if (e.truth) {
    node.truth_poses.push_back(e.truth->pose);
    node.truth_rooms.push_back(e.truth->room);
  }
  const int id = map_.AddNode(std::move(node));
  poses_as_made_.push_back(map_.nodes().back().pose);
  near_grid_.Add(map_, id);  // this session's nodes always compare with the odometry
  return id;
}

EventOutcome TopoSlam::Process(const PlaceEvent& e) {
  EventOutcome out;
  out.event = events_++;
  out.timestamp = e.timestamp;
  out.odometry = e.odometry;
  out.truth = e.truth;
  const std::optional<Pose2D> last_world = last_odometry_;
  last_odometry_ = e.odometry;
  if (last_world) driven_ += std::hypot(e.odometry.x - last_world->x, e.odometry.y - last_world->y);
  if (map_.empty()) {
    if (options_.mapping) {
      StartMap(e, out);
      RecordForRelaxation(e, out, out.best_node, -1, std::nullopt, {});
    }
    return out;
  }
  // A robot sure of its place at the previous event is near the nodes its motion reaches; so is
  // one unsure between nodes that explained that event at least as well as an average place
  // (the pool did not gain mass). Otherwise (global localization, a kidnapping) it may be
  // anywhere: the whole map's top_k.
  const bool sure_just_before = last_node_ >= 0 && last_node_event_ == out.event - 1;
  const LocalizationOptions& lo = options_.localization;
  const bool lost = !sure_just_before && maybe_lost_;
  maybe_lost_ = false;
  const Localization loc = Localize(e, last_world, lost);
  if (lost && lo.search.align_nodes == NodeAlignment::kPlausible) ++map_searches_;
  searched_nodes_ += loc.searched_nodes;
  fingerprint_alignments_ += static_cast<std::uint64_t>(
      std::count(loc.aligned.begin(), loc.aligned.end(), static_cast<char>(1)));
  const std::optional<int> reframed_on = frame_.Reframe(map_, loc.alignments, e.odometry);
  DropAnchorWhenContradicted(e, loc);
  const bool was_sure =
      last_node_ >= 0 && out.event - last_node_event_ <= lo.gate.max_unsure_events;
  const Pose2D from_last = was_sure ? RelativePose(last_node_odometry_, e.odometry) : Pose2D{};
  out.new_place_belief = loc.new_place;
  if (options_.mapping && loc.new_place > *std::max_element(loc.nodes.begin(), loc.nodes.end())) {
    // No node matches well enough for this drive: a new place.
    AddPlace(e, was_sure, from_last, out);
    RecordForRelaxation(e, out, out.best_node, -1, reframed_on, loc.alignments);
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
  pooled_ = 0.0;
  const auto best =
      static_cast<int>(std::max_element(belief_.begin(), belief_.end()) - belief_.begin());
  out.best_node = best;
  out.best_belief = belief_[static_cast<std::size_t>(best)];
  out.entropy = loc.entropy;
  out.best_cost = loc.aligned[static_cast<std::size_t>(best)]
                      ? loc.costs[static_cast<std::size_t>(best)]
                      : nodes_by_fingerprint_
                            .Cost(static_cast<std::size_t>(best),
                                  nodes_by_fingerprint_.PrepareQuery(e.fingerprint))
                            .cost;
  if (lo.search.align_nodes == NodeAlignment::kPlausible) {
    PoolUnlikelyNodes(loc.aligned);
    // The nodes tracked explained this event worse than an average place when the pool (the
    // nodes not aligned, which take the average's likelihood) holds more of the posterior than
    // it held of the prior.
    maybe_lost_ = pooled_ >= lo.search.lost_pooled_mass && pooled_ > loc.untracked_prior;
  }
  // Sure of a node: the belief's entropy is low and its mass is on that node, not on "a place
  // not in the map" (which, with mapping off, the robot may be sure of too).
  const bool sure = loc.entropy < lo.gate.entropy_threshold &&
                    loc.nodes[static_cast<std::size_t>(best)] > loc.new_place;
  if (options_.mapping && sure) UpdateNode(best, e, was_sure, from_last, out);
  if (sure) {
    RememberSure(best, out.event, e.odometry);
    AnchorOnNode(best, loc, e.odometry);
  }
  if (options_.mapping) {
    RecordForRelaxation(e, out, -1, sure ? best : -1, reframed_on, loc.alignments);
  }
  return out;
}

void TopoSlam::StartMap(const PlaceEvent& e, EventOutcome& out) {
  out.best_node = CreateNode(e);
  belief_ = {1.0};
  pooled_ = 0.0;
  out.best_belief = 1.0;
  out.new_place_belief = 1.0;  // nothing is mapped yet
  out.map_written = out.new_node = true;
  RememberSure(out.best_node, out.event, e.odometry);
}

TopoSlam::Localization TopoSlam::Localize(const PlaceEvent& e,
                                          const std::optional<Pose2D>& last_world,
                                          bool search_all) const {
  // One POMDP step over the nodes and "a place not in the map" (the last state).
  const LocalizationOptions& lo = options_.localization;
  const std::size_t n = map_.size();
  const Pose2D drive = last_world ? RelativePose(*last_world, e.odometry) : Pose2D{};
  Drive d;
  d.distance = std::hypot(drive.x, drive.y);
  if (last_world) {
    // The displacement in the map's frame (the odometry's turned by the anchor).
    const double ox = e.odometry.x - last_world->x, oy = e.odometry.y - last_world->y;
    const double c = std::cos(frame_.heading()), s = std::sin(frame_.heading());
    d.has_displacement = true;
    d.dx = c * ox - s * oy;
    d.dy = s * ox + c * oy;
  }
  if (last_world) {
    // The drive began where the previous event's odometry puts the robot in the map's frame
    // (the odometry as re-anchored on the scans since).
    const Pose2D from = frame_.MapPose(*last_world);
    d.has_start = true;
    d.start_x = from.x;
    d.start_y = from.y;
  }
  BeliefPrediction prediction;
  if (pooled_ > 0.0 &&
      std::all_of(belief_.begin(), belief_.end(), [](double p) { return p == 0; })) {
    // Nothing tracked yet (a global localization's start): the pooled mass moves as the uniform
    // belief it is, as in the dense loop; no node is reached by it (O(nodes + edges), no
    // alignment).
    prediction = PredictBelief(map_, std::vector<double>(n, pooled_ / static_cast<double>(n)), d,
                               frame_.FirstComparableNode(), lo.motion, 0.0, &near_grid_);
    prediction.reached.clear();
  } else {
    prediction = PredictBelief(map_, belief_, d, frame_.FirstComparableNode(), lo.motion, pooled_,
                               &near_grid_);
  }
  std::vector<double> prior = std::move(prediction.nodes);  // room for one more: pomdp.h
  prior.push_back(prediction.new_place);
  const double tau = EventTemperature(e);
  Localization loc;
  loc.costs.assign(n, std::numeric_limits<double>::quiet_NaN());
  loc.rotations.assign(n, 0);
  loc.aligned.assign(n, 0);
  const MapQuery query = nodes_by_fingerprint_.PrepareQuery(e.fingerprint);
  const std::vector<std::size_t> sample = NewPlaceSample(n, lo.observation.new_place_sample);
  if (lo.search.align_nodes == NodeAlignment::kAll) {
    for (std::size_t s = 0; s < n; ++s) AlignNode(s, query, loc);
  } else {
    // The nodes the belief's moves bring at least belief_floor to (a revisit's near moves reach
    // every node of the session, most with next to nothing).
    for (const int s : prediction.reached) {
      const auto i = static_cast<std::size_t>(s);
      if (prior[i] - prediction.background >= lo.search.belief_floor) AlignNode(i, query, loc);
    }
    for (const std::size_t s : sample) AlignNode(s, query, loc);
    if (!e.scan.empty() && lo.scan_check.enabled()) {
      // The scan check's nearest nodes (ScanVerifier::Verify) are weighed with their own
      // likelihood.
      for (const std::size_t s :
           scans_.NearestNodes(map_, frame_.FirstComparableNode(), frame_.MapPose(e.odometry),
                               static_cast<std::size_t>(lo.scan_check.scan_candidates_near))) {
        AlignNode(s, query, loc);
      }
    }
    if (search_all) AlignLowestCosts(query, loc);
  }
  std::vector<double> log_likelihood(n + 1);
  for (std::size_t s = 0; s < n; ++s) {
    if (!loc.aligned[s]) continue;
    log_likelihood[s] =
        -loc.costs[s] / tau +
        PlaceTypeLogLikelihood(e.type_from_part_view ? PlaceType::kUnknown : e.place.type,
                               map_.nodes()[s].place.type, lo.observation);
  }
  log_likelihood[n] = NewPlaceLogLikelihood(e, log_likelihood, sample);
  // A node not aligned is taken to look like an average place, as a place not in the map does.
  for (std::size_t s = 0; s < n; ++s) {
    if (!loc.aligned[s]) log_likelihood[s] = log_likelihood[n];
  }
  loc.alignments = scans_.Verify(ScanQuery(e), prior, loc.aligned, log_likelihood);
  double prior_nodes = 0.0, prior_untracked = 0.0;
  for (std::size_t s = 0; s < n; ++s) {
    prior_nodes += prior[s];
    if (!loc.aligned[s]) prior_untracked += prior[s];
  }
  loc.untracked_prior = prior_nodes > 0.0 ? prior_untracked / prior_nodes : 0.0;
  loc.nodes = UpdateBelief(prior, log_likelihood);
  loc.entropy = Entropy(loc.nodes);
  loc.new_place = loc.nodes[n];
  loc.nodes.pop_back();
  return loc;
}

void TopoSlam::AlignNode(std::size_t s, const MapQuery& query, Localization& loc) const {
  if (loc.aligned[s]) return;
  loc.aligned[s] = 1;
  const MapMatch m = nodes_by_fingerprint_.Cost(s, query);
  loc.costs[s] = m.cost;
  loc.rotations[s] = m.rotation;
}

void TopoSlam::AlignLowestCosts(const MapQuery& query, Localization& loc) const {
  const auto k = static_cast<std::size_t>(options_.localization.search.top_k);
  // The nodes aligned already start the top-k (a low k-th cost from the start prunes more).
  std::vector<MapMatch> known;
  for (std::size_t s = 0; s < loc.aligned.size(); ++s) {
    if (loc.aligned[s]) known.push_back({s, loc.costs[s], loc.rotations[s]});
  }
  const TopKResult top = nodes_by_fingerprint_.TopK(query, k, known);
  for (const MapMatch& m : top.matches) {
    loc.aligned[m.index] = 1;
    loc.costs[m.index] = m.cost;
  }
  loc.searched_nodes = top.stats.nodes;
}

void TopoSlam::PoolUnlikelyNodes(const std::vector<char>& aligned) {
  // A local sum: adding into the member would store and reload it at every node (a chain of
  // dependent memory round trips, most of a tracking event's own cost at 100,000 nodes).
  const double floor = options_.localization.search.belief_floor;
  double pooled = pooled_;
  for (std::size_t s = 0; s < belief_.size(); ++s) {
    if (aligned[s] && belief_[s] >= floor) continue;
    pooled += belief_[s];
    belief_[s] = 0.0;
  }
  pooled_ = pooled;
}

double TopoSlam::EventTemperature(const PlaceEvent& e) const {
  return EvidenceTemperature(options_.matching.probability_temperature, e.fingerprint.size(),
                             options_.localization.observation.fingerprint_evidence_features);
}

double TopoSlam::NewPlaceLogLikelihood(const PlaceEvent& e,
                                       const std::vector<double>& log_likelihood,
                                       const std::vector<std::size_t>& sample) const {
  const ObservationOptions& lo = options_.localization.observation;
  const double fixed = -options_.map_update.new_node_dissimilarity *
                       static_cast<double>(e.fingerprint.size()) / EventTemperature(e);
  if (lo.new_place_likelihood == NewPlaceLikelihood::kFixed || sample.empty()) return fixed;
  // log((m·exp(fixed) + Σ_s exp(ll_s)) / (m + |sample|)), m = new_place_prior_count, shifted by
  // the maximum so that it does not underflow.
  double top = fixed;
  for (const std::size_t s : sample) top = std::max(top, log_likelihood[s]);
  double sum = lo.new_place_prior_count * std::exp(fixed - top);
  for (const std::size_t s : sample) sum += std::exp(log_likelihood[s] - top);
  return top + std::log(sum / (lo.new_place_prior_count + static_cast<double>(sample.size())));
}

ScanCheckQuery TopoSlam::ScanQuery(const PlaceEvent& e) const {
  ScanCheckQuery q;
  q.scan = &e.scan;
  q.map = &map_;
  q.robot = frame_.MapPose(e.odometry);
  q.first_comparable_node = frame_.FirstComparableNode();
  q.first_session_node = first_session_node_;
  q.driven = driven_;
  return q;
}

void TopoSlam::AddPlace(const PlaceEvent& e, bool was_sure, const Pose2D& from_last,
                        EventOutcome& out) {
  const int id = CreateNode(e);
  if (was_sure) map_.AddTraversal(last_node_, id, from_last);
  belief_.assign(map_.size(), 0.0);
  pooled_ = 0.0;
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
  const Fingerprint known = node.fingerprint.Unpack();
  const MatchResult match = matcher_.Match(known, e.fingerprint);
  const Fingerprint updated = UpdateFingerprint(known, e.fingerprint, match, options_.map_update);
  node.fingerprint = PackedFingerprint(updated);
  nodes_by_fingerprint_.Replace(static_cast<std::size_t>(best), updated);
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

void TopoSlam::AnchorOnNode(int node, const Localization& loc, const Pose2D& odometry) {
  const auto v = loc.alignments.find(static_cast<std::size_t>(node));
  if (v == loc.alignments.end()) return;
  const bool was_anchored = frame_.anchored();
  if (!frame_.Anchor(map_, node, v->second, odometry)) return;
  // The first anchor moved this session's nodes: the grid holds every node now, at its pose.
  if (!was_anchored) near_grid_.Reset(map_, frame_.FirstComparableNode());
  // The drift from here on is counted from this node's making (pomdp.h, drift_per_metre).
  driven_ = map_.node(node).driven_m;
}

void TopoSlam::DropAnchorWhenContradicted(const PlaceEvent& e, const Localization& loc) {
  // Three events in a row: one or two may see what the map does not hold (people, a door).
  constexpr int kContradictingEvents = 3;
  // Where the anchor puts the robot this near a node, the robot is on the map's ground: the
  // node's walls should fit. Farther from every node it may just have left the mapped part, so
  // it takes longer for the anchor to be given up there.
  constexpr double kOnMappedGround = 2.0;  // metres
  constexpr int kContradictingEventsOffTheMap = 10;
  const bool loaded_map_only =
      first_session_node_ > 0 && map_.size() == static_cast<std::size_t>(first_session_node_);
  if (!frame_.anchored() || !loaded_map_only) {
    contradicted_events_ = 0;
    contradicted_on_ground_ = 0;
    return;
  }
  bool fits = false;
  for (const auto& [s, v] : loc.alignments) fits = fits || v.evidence > 0.0;
  const bool off_map = loc.new_place > *std::max_element(loc.nodes.begin(), loc.nodes.end());
  const Pose2D robot = frame_.MapPose(e.odometry);
  std::vector<int> near;
  near_grid_.Within(robot.x, robot.y, kOnMappedGround, near);
  const bool on_mapped_ground = std::any_of(near.begin(), near.end(), [&](int s) {
    const Pose2D& p = map_.node(s).pose;
    return std::hypot(p.x - robot.x, p.y - robot.y) <= kOnMappedGround;
  });
  if (fits || !off_map) {
    contradicted_events_ = 0;
    contradicted_on_ground_ = 0;
    return;
  }
  ++contradicted_events_;
  if (on_mapped_ground) ++contradicted_on_ground_;
  if (contradicted_on_ground_ < kContradictingEvents &&
      contradicted_events_ < kContradictingEventsOffTheMap) {
    return;
  }
  frame_.Unanchor();
  near_grid_.Reset(map_, frame_.FirstComparableNode());
  // Lost: anywhere on the map, as at the start.
  belief_.assign(map_.size(), 0.0);
  pooled_ = 1.0;
  maybe_lost_ = true;
  last_node_ = -1;
  contradicted_events_ = 0;
  contradicted_on_ground_ = 0;
}

void TopoSlam::RecordForRelaxation(const PlaceEvent& e, const EventOutcome& out, int made, int at,
                                   std::optional<int> reframed_on,
                                   const ScanVerifications& checked) {
  if (!relaxation_) return;
  relaxation_->AddEvent(e.odometry, frame_.MapPose(e.odometry));
  if (made >= 0) relaxation_->NodeMadeAtLastEvent(made);
  // Where the scans put the robot at node `s`, when they were checked and say it is there.
  const auto scan_fit = [&](int s) -> std::optional<ScanAlignment> {
    const auto v = checked.find(static_cast<std::size_t>(s));
    if (v == checked.end() || !(v->second.evidence > 0.0)) return std::nullopt;
    return v->second.alignment;
  };
  if (at >= 0) relaxation_->LastEventAtNode(at, scan_fit(at));
  if (reframed_on && *reframed_on != at) {
    relaxation_->LastEventAtNode(*reframed_on,
                                 checked.at(static_cast<std::size_t>(*reframed_on)).alignment);
  }
  if (!out.loop_closure) return;
  const auto start = std::chrono::steady_clock::now();
  if (const std::optional<Pose2D> robot = relaxation_->Relax(map_)) {
    frame_.Relocate(*robot, e.odometry);
    near_grid_.Reset(map_, frame_.FirstComparableNode());
  }
  relaxation_seconds_ +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void TopoSlam::RememberSure(int node, int event, const Pose2D& odometry) {
  last_node_ = node;
  last_node_event_ = event;
  last_node_odometry_ = odometry;
}

}  // namespace fp
