#include "fp/slam/topo_slam.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fp/matching/matcher.h"

namespace fp {
namespace {

// Headings ICP starts from against a node of another session (topo_slam.h).
constexpr int kGlobalHeadings = 8;
// The largest heading correction a scan alignment may make against the odometry (radians).
constexpr double kMaxHeadingCorrection = 0.5;
// The scan evidence's floor (a share of points, pomdp.h): no overlap, or the fit far from the
// node; an unbounded distance penalty would make a checked node worse than an unchecked one.
constexpr double kWorstScanEvidence = -1.0;
// How far (in drift sigmas, pomdp.h) a scan fit may move the robot from where the odometry
// puts it.
constexpr double kPlausibleDriftSigmas = 5.0;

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

// A scan fit's evidence that the robot is at a node (pomdp.h, scan_candidates): the fit's
// overlap, less a Gaussian term in the distance from the node where it puts the robot.
double ScanEvidence(double overlap, double distance, const LocalizationOptions& lo) {
  const double z = distance / lo.scan_place_radius;
  return std::max(kWorstScanEvidence,
                  overlap - lo.scan_overlap_neutral - 0.5 * z * z / lo.scan_weight);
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
      map_(std::move(initial)),
      belief_(UniformBelief(map_.size())),
      first_session_node_(static_cast<int>(map_.size())),
      anchored_(map_.empty()) {
  std::size_t features = 0;
  for (const MapNode& node : map_.nodes()) features += node.fingerprint.size();
  nodes_by_fingerprint_.Reserve(map_.size(), features);
  node_scans_.reserve(map_.size());
  for (const MapNode& node : map_.nodes()) {
    node_scans_.push_back(std::make_unique<PreparedScan>(node.scan));
    nodes_by_fingerprint_.Add(node.fingerprint.Unpack());
  }
  near_grid_.Reset(map_, FirstComparableNode());
  options_.localization.Validate();
  options_.map_update.Validate();
  options_.matching.Validate();
  if (!map_.empty() && options_.localization.align_nodes == NodeAlignment::kPlausible) {
    // Anywhere on the map: all of the uniform belief is pooled (nothing to track yet).
    belief_.assign(map_.size(), 0.0);
    pooled_ = 1.0;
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
  node.pose = MapPose(e.odometry);
  node.scan = e.surroundings.empty() ? e.scan : e.surroundings;
  node.driven_m = driven_;
  node_scans_.push_back(std::make_unique<PreparedScan>(node.scan));
  nodes_by_fingerprint_.Add(fingerprint);
  if (e.truth) {
    node.truth_poses.push_back(e.truth->pose);
    node.truth_rooms.push_back(e.truth->room);
  }
  const int id = map_.AddNode(std::move(node));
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
    if (options_.mapping) StartMap(e, out);
    return out;
  }
  // A robot sure of its place at the previous event is near the nodes its motion reaches; so is
  // one unsure between nodes that explained that event well (little of the belief pooled).
  // Otherwise (global localization, a kidnapping) it may be anywhere: the whole map's top_k.
  const bool sure_just_before = last_node_ >= 0 && last_node_event_ == out.event - 1;
  const bool lost = !sure_just_before && pooled_ >= options_.localization.lost_pooled_mass;
  const Localization loc = Localize(e, last_world, lost);
  if (lost && options_.localization.align_nodes == NodeAlignment::kPlausible) ++map_searches_;
  fingerprint_alignments_ += static_cast<std::uint64_t>(
      std::count(loc.aligned.begin(), loc.aligned.end(), static_cast<char>(1)));
  Reframe(e, loc);
  const bool was_sure =
      last_node_ >= 0 && out.event - last_node_event_ <= options_.localization.max_unsure_events;
  const Pose2D from_last = was_sure ? RelativePose(last_node_odometry_, e.odometry) : Pose2D{};
  out.new_place_belief = loc.new_place;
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
  if (options_.localization.align_nodes == NodeAlignment::kPlausible) {
    PoolUnlikelyNodes(loc.aligned);
  }
  // Sure of a node: the belief's entropy is low and its mass is on that node, not on "a place
  // not in the map" (which, with mapping off, the robot may be sure of too).
  const bool sure = loc.entropy < options_.localization.entropy_threshold &&
                    loc.nodes[static_cast<std::size_t>(best)] > loc.new_place;
  if (options_.mapping && sure) UpdateNode(best, e, was_sure, from_last, out);
  if (sure) {
    RememberSure(best, out.event, e.odometry);
    const auto v = loc.alignments.find(static_cast<std::size_t>(best));
    if (v != loc.alignments.end()) {
      const ScanAlignment& at_best = v->second.alignment;
      const bool trusted =
          anchored_ || at_best.overlap >= options_.localization.first_anchor_overlap;
      if (v->second.evidence > 0.0 && trusted) Anchor(best, at_best, e.odometry);
    }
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
    const double c = std::cos(map_from_odometry_.phi), s = std::sin(map_from_odometry_.phi);
    d.has_displacement = true;
    d.dx = c * ox - s * oy;
    d.dy = s * ox + c * oy;
  }
  if (last_world) {
    // The drive began where the previous event's odometry puts the robot in the map's frame
    // (the odometry as re-anchored on the scans since).
    const Pose2D from = MapPose(*last_world);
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
                               FirstComparableNode(), lo, 0.0, &near_grid_);
    prediction.reached.clear();
  } else {
    prediction = PredictBelief(map_, belief_, d, FirstComparableNode(), lo, pooled_, &near_grid_);
  }
  std::vector<double> prior = std::move(prediction.nodes);  // room for one more: pomdp.h
  prior.push_back(prediction.new_place);
  const double tau = EventTemperature(e);
  Localization loc;
  loc.costs.assign(n, std::numeric_limits<double>::quiet_NaN());
  loc.rotations.assign(n, 0);
  loc.aligned.assign(n, 0);
  const MapQuery query = nodes_by_fingerprint_.PrepareQuery(e.fingerprint);
  const std::vector<std::size_t> sample = NewPlaceSample(n, lo.new_place_sample);
  if (lo.align_nodes == NodeAlignment::kAll) {
    for (std::size_t s = 0; s < n; ++s) AlignNode(s, query, loc);
  } else {
    // The nodes the belief's moves bring at least belief_floor to (a revisit's near moves reach
    // every node of the session, most with next to nothing).
    for (const int s : prediction.reached) {
      const auto i = static_cast<std::size_t>(s);
      if (prior[i] - prediction.background >= lo.belief_floor) AlignNode(i, query, loc);
    }
    for (const std::size_t s : sample) AlignNode(s, query, loc);
    if (!e.scan.empty() && lo.scan_candidates > 0 && lo.scan_weight > 0.0) {
      // The scan check's nearest nodes (VerifyByScans) are weighed with their own likelihood.
      for (const std::size_t s :
           NearestNodes(MapPose(e.odometry), static_cast<std::size_t>(lo.scan_candidates_near))) {
        AlignNode(s, query, loc);
      }
    }
    if (search_all) AlignLowestCosts(query, loc);
  }
  std::vector<double> log_likelihood(n + 1);
  for (std::size_t s = 0; s < n; ++s) {
    if (!loc.aligned[s]) continue;
    log_likelihood[s] =
        -loc.costs[s] / tau + PlaceTypeLogLikelihood(e.place.type, map_.nodes()[s].place.type, lo);
  }
  log_likelihood[n] = NewPlaceLogLikelihood(e, log_likelihood, sample);
  // A node not aligned is taken to look like an average place, as a place not in the map does.
  for (std::size_t s = 0; s < n; ++s) {
    if (!loc.aligned[s]) log_likelihood[s] = log_likelihood[n];
  }
  loc.alignments = VerifyByScans(e, prior, loc.aligned, log_likelihood);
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
  const auto k = static_cast<std::size_t>(options_.localization.top_k);
  // The nodes aligned already start the top-k (a low k-th cost from the start prunes more).
  std::vector<MapMatch> known;
  for (std::size_t s = 0; s < loc.aligned.size(); ++s) {
    if (loc.aligned[s]) known.push_back({s, loc.costs[s], loc.rotations[s]});
  }
  for (const MapMatch& m : nodes_by_fingerprint_.TopK(query, k, known).matches) {
    loc.aligned[m.index] = 1;
    loc.costs[m.index] = m.cost;
  }
}

std::vector<std::size_t> TopoSlam::NearestNodes(const Pose2D& robot, std::size_t count) const {
  std::vector<std::pair<double, std::size_t>> by_distance;
  for (std::size_t s = static_cast<std::size_t>(FirstComparableNode()); s < map_.size(); ++s) {
    if (node_scans_[s]->empty()) continue;
    const Pose2D& p = map_.nodes()[s].pose;
    by_distance.emplace_back(-std::hypot(p.x - robot.x, p.y - robot.y), s);
  }
  count = std::min(count, by_distance.size());
  std::partial_sort(by_distance.begin(), by_distance.begin() + static_cast<std::ptrdiff_t>(count),
                    by_distance.end(), std::greater<>());
  std::vector<std::size_t> nearest;
  for (std::size_t i = 0; i < count; ++i) nearest.push_back(by_distance[i].second);
  return nearest;
}

void TopoSlam::PoolUnlikelyNodes(const std::vector<char>& aligned) {
  // A local sum: adding into the member would store and reload it at every node (a chain of
  // dependent memory round trips, most of a tracking event's own cost at 100,000 nodes).
  const double floor = options_.localization.belief_floor;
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
                             options_.localization.fingerprint_evidence_features);
}

double TopoSlam::NewPlaceLogLikelihood(const PlaceEvent& e,
                                       const std::vector<double>& log_likelihood,
                                       const std::vector<std::size_t>& sample) const {
  const LocalizationOptions& lo = options_.localization;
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

std::optional<ScanAlignment> TopoSlam::AlignWithinDrift(std::size_t s, const PreparedScan& query,
                                                        const Pose2D& guess) const {
  const LocalizationOptions& lo = options_.localization;
  const double drift =
      lo.odometry_sigma + lo.drift_per_metre * std::abs(driven_ - map_.nodes()[s].driven_m);
  // ICP reaches about its first correspondence distance; where the odometry may have drifted
  // farther than a place is wide, it also starts a drift sigma away on either axis.
  std::vector<Pose2D> seeds{guess};
  if (drift > lo.scan_place_radius) {
    for (const auto& [dx, dy] : {std::pair{1.0, 0.0}, {-1.0, 0.0}, {0.0, 1.0}, {0.0, -1.0}}) {
      seeds.push_back({guess.x + dx * drift, guess.y + dy * drift, guess.phi});
    }
  }
  std::optional<ScanAlignment> best;
  for (const Pose2D& seed : seeds) {
    const ScanAlignment a = scans_.Align(*node_scans_[s], query, seed);
    // ICP may slide far from its start (along a corridor, or into a turned fit of sparse
    // points); a fit the odometry cannot have drifted to is not this place.
    const bool plausible =
        std::hypot(a.pose.x - guess.x, a.pose.y - guess.y) <= kPlausibleDriftSigmas * drift &&
        std::abs(std::remainder(a.pose.phi - guess.phi, 2.0 * M_PI)) <= kMaxHeadingCorrection;
    if (plausible && (!best || a.overlap > best->overlap)) best = a;
  }
  return best;
}

TopoSlam::Verifications TopoSlam::VerifyByScans(const PlaceEvent& e,
                                                const std::vector<double>& prior,
                                                const std::vector<char>& aligned,
                                                std::vector<double>& log_likelihood) const {
  const LocalizationOptions& lo = options_.localization;
  const std::size_t n = map_.size();
  Verifications verified;
  if (e.scan.empty() || lo.scan_candidates == 0 || lo.scan_weight == 0.0) return verified;
  // The candidates: the nodes nearest where the odometry puts the robot (poses comparable with
  // it; the belief may lag a node behind along a corridor), and of the nodes aligned, those most
  // probable from the drive alone and those most probable from the drive and the fingerprint.
  std::vector<std::pair<double, std::size_t>> by_drive, by_both;
  std::vector<std::size_t> eligible;  // the nodes whose belief the scans may speak for
  for (std::size_t s = 0; s < n; ++s) {
    if (node_scans_[s]->empty() || !aligned[s] || prior[s] <= 0.0) continue;
    eligible.push_back(s);
    by_drive.emplace_back(std::log(prior[s]), s);
    by_both.emplace_back(std::log(prior[s]) + log_likelihood[s], s);
  }
  std::vector<std::size_t> candidates =
      NearestNodes(MapPose(e.odometry), static_cast<std::size_t>(lo.scan_candidates_near));
  const auto take_best = [&](std::vector<std::pair<double, std::size_t>>& ranked, std::size_t k) {
    k = std::min(k, ranked.size());
    std::partial_sort(ranked.begin(), ranked.begin() + static_cast<std::ptrdiff_t>(k), ranked.end(),
                      std::greater<>());
    for (std::size_t i = 0; i < k; ++i) {
      if (std::find(candidates.begin(), candidates.end(), ranked[i].second) == candidates.end()) {
        candidates.push_back(ranked[i].second);
      }
    }
  };
  const auto k = static_cast<std::size_t>(lo.scan_candidates);
  take_best(by_drive, (k + 1) / 2);
  take_best(by_both, k - (k + 1) / 2);
  // A node not verified (or whose fit the odometry rules out) counts as the worst a scan can
  // say, "not here", so that a node is never favoured for having escaped the check; one
  // without a scan (no lasers) is left out.
  std::vector<double> evidence(n, 0.0);
  for (std::size_t s = 0; s < n; ++s) {
    if (!node_scans_[s]->empty()) evidence[s] = kWorstScanEvidence;
  }
  const PreparedScan query(e.scan);
  for (const std::size_t s : candidates) {
    const MapNode& node = map_.nodes()[s];
    // ICP from where the odometry puts the robot in the node's frame (nodes of this session):
    // it converges to the nearest fit, and in a corridor, where every spot along it fits, only
    // the odometry tells them apart.
    const bool same_frame = static_cast<int>(s) >= FirstComparableNode();
    ScanAlignment a;
    bool plausible = true;
    if (same_frame) {
      const std::optional<ScanAlignment> fit =
          AlignWithinDrift(s, query, RelativePose(node.pose, MapPose(e.odometry)));
      plausible = fit.has_value();
      if (fit) a = *fit;
    } else {
      // A node of another session: no odometry relates the frames, so ICP starts at the node's
      // spot from every heading (its reach in rotation is a few tens of degrees).
      for (int k = 0; k < kGlobalHeadings; ++k) {
        const ScanAlignment b = scans_.Align(*node_scans_[s], query,
                                             Pose2D{0.0, 0.0, 2.0 * M_PI * k / kGlobalHeadings});
        if (k == 0 || b.overlap > a.overlap) a = b;
      }
    }
    if (!plausible) continue;  // as if not verified
    // Scans that align say where the robot is; it is at the node's place only when that is
    // near the node (two places an event apart align too).
    evidence[s] = ScanEvidence(a.overlap, std::hypot(a.pose.x, a.pose.y), lo);
    verified[s] = Verification{a, evidence[s]};
  }
  if (lo.share_map_scan_fits) ShareScanFits(eligible, verified, evidence);
  for (std::size_t s = 0; s < n; ++s) {
    log_likelihood[s] += lo.scan_weight * evidence[s];
  }
  return verified;
}

void TopoSlam::ShareScanFits(const std::vector<std::size_t>& eligible, Verifications& verified,
                             std::vector<double>& evidence) const {
  const LocalizationOptions& lo = options_.localization;
  // A fit against a node of the loaded map says where the robot stands in that map's frame; the
  // place there is the map's node nearest that spot, which need not be the node fitted: from
  // between two nodes the robot often shares more of the farther one's 180° view (a corridor
  // seen along its length) than of the nearer one's. Only the loaded map's nodes: this
  // session's nearest nodes are checked from the odometry's guess already (scan_candidates_near),
  // and sharing there merged events into nodes 3–7 m away on a long-range simulated log
  // (README, "topo-slam on real logs and plans").
  const auto loaded = [&](std::size_t s) { return static_cast<int>(s) < first_session_node_; };
  // The nodes' own fits, copied: verified[] takes shared ones below, and every own fit is
  // shared whatever the order.
  std::vector<std::pair<std::size_t, ScanAlignment>> fits;
  for (const auto& [s, v] : verified) {
    if (loaded(s)) fits.emplace_back(s, v.alignment);
  }
  for (const auto& [s, fit] : fits) {
    const Pose2D robot = ComposePose(map_.nodes()[s].pose, fit.pose);
    for (const std::size_t t : eligible) {
      if (t == s || !loaded(t)) continue;
      const Pose2D& p = map_.nodes()[t].pose;
      const double e = ScanEvidence(fit.overlap, std::hypot(robot.x - p.x, robot.y - p.y), lo);
      if (e <= evidence[t]) continue;
      evidence[t] = e;
      ScanAlignment at_t = fit;
      at_t.pose = RelativePose(p, robot);
      verified[t] = Verification{at_t, e};
    }
  }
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

void TopoSlam::Anchor(int node_id, const ScanAlignment& at_node, const Pose2D& odometry) {
  const MapNode& node = map_.node(node_id);
  // The robot stands at node ⊕ alignment in the map's frame: the anchor maps this odometry
  // reading there.
  const Pose2D robot = ComposePose(node.pose, at_node.pose);
  const Pose2D anchor = ComposePose(robot, RelativePose(odometry, Pose2D{}));
  if (!anchored_) {
    // The first anchor onto a map of another session: this session's nodes, made in the
    // odometry's frame, move into the map's.
    for (std::size_t s = static_cast<std::size_t>(first_session_node_); s < map_.size(); ++s) {
      MapNode& mine = map_.node(static_cast<int>(s));
      mine.pose = ComposePose(anchor, RelativePose(map_from_odometry_, mine.pose));
    }
    anchored_ = true;
    near_grid_.Reset(map_, FirstComparableNode());  // every node now, at its moved pose
  }
  map_from_odometry_ = anchor;
  // The drift from here on is counted from this node's making (pomdp.h, drift_per_metre).
  driven_ = node.driven_m;
}

void TopoSlam::Reframe(const PlaceEvent& e, const Localization& loc) {
  // The best fit among the nodes checked whose poses are comparable with the odometry's.
  const Verification* fit = nullptr;
  int fit_node = -1;
  for (auto v = loc.alignments.lower_bound(static_cast<std::size_t>(FirstComparableNode()));
       v != loc.alignments.end(); ++v) {
    if (!fit || v->second.alignment.overlap > fit->alignment.overlap) {
      fit = &v->second;
      fit_node = static_cast<int>(v->first);
    }
  }
  if (!fit || fit->alignment.overlap < options_.localization.reframe_overlap) return;
  // The robot stands at node ⊕ alignment; unlike Anchor, the drift's count is left alone: the
  // robot need not be at that node's place (only see its walls).
  const Pose2D robot = ComposePose(map_.node(fit_node).pose, fit->alignment.pose);
  map_from_odometry_ = ComposePose(robot, RelativePose(e.odometry, Pose2D{}));
}

void TopoSlam::RememberSure(int node, int event, const Pose2D& odometry) {
  last_node_ = node;
  last_node_event_ = event;
  last_node_odometry_ = odometry;
}

}  // namespace fp
