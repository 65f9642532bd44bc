#include "fp/slam/scan_verification.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>

namespace fp {
namespace {

// Headings ICP starts from against a node of another session.
constexpr int kGlobalHeadings = 8;
// The largest heading correction a scan alignment may make against the odometry (radians).
constexpr double kMaxHeadingCorrection = 0.5;
// The scan evidence's floor (a share of points): no overlap, or the fit far from the node; an
// unbounded distance penalty would make a checked node worse than an unchecked one.
constexpr double kWorstScanEvidence = -1.0;
// How far (in drift sigmas) a scan fit may move the robot from where the odometry puts it.
constexpr double kPlausibleDriftSigmas = 5.0;
// Where the odometry may have drifted more than this many place radii since a node was made, the
// nodes checked (the nearest to a guess that may be places off) do not rule that node out when
// it lies within kUncheckedReachSigmas drift sigmas of the guess.
constexpr double kUncertainDriftRadii = 2.0;
constexpr double kUncheckedReachSigmas = 2.0;

}  // namespace

ScanVerifier::ScanVerifier(const ScanCheckOptions& options, const MotionModelOptions& motion)
    : options_(options), motion_(motion) {}

ScanVerifier::~ScanVerifier() = default;

void ScanVerifier::AddNode(const PlaceScan& scan) {
  node_scans_.push_back(std::make_unique<PreparedScan>(scan));
}

double ScanVerifier::DriftSigma(const ScanCheckQuery& q, const MapNode& node) const {
  return motion_.odometry_sigma + motion_.drift_per_metre * std::abs(q.driven - node.driven_m);
}

double ScanVerifier::Evidence(double overlap, double distance) const {
  const double z = distance / options_.scan_place_radius;
  return std::max(kWorstScanEvidence,
                  overlap - options_.scan_overlap_neutral - 0.5 * z * z / options_.scan_weight);
}

std::vector<std::size_t> ScanVerifier::NearestNodes(const TopoMap& map, int first_comparable_node,
                                                    const Pose2D& robot, std::size_t count) const {
  std::vector<std::pair<double, std::size_t>> by_distance;
  for (std::size_t s = static_cast<std::size_t>(first_comparable_node); s < map.size(); ++s) {
    if (node_scans_[s]->empty()) continue;
    const Pose2D& p = map.nodes()[s].pose;
    by_distance.emplace_back(-std::hypot(p.x - robot.x, p.y - robot.y), s);
  }
  count = std::min(count, by_distance.size());
  std::partial_sort(by_distance.begin(), by_distance.begin() + static_cast<std::ptrdiff_t>(count),
                    by_distance.end(), std::greater<>());
  std::vector<std::size_t> nearest;
  for (std::size_t i = 0; i < count; ++i) nearest.push_back(by_distance[i].second);
  return nearest;
}

std::optional<ScanAlignment> ScanVerifier::AlignWithinDrift(const ScanCheckQuery& q, std::size_t s,
                                                            const PreparedScan& scan,
                                                            const Pose2D& guess) const {
  const double drift = DriftSigma(q, q.map->nodes()[s]);
  // ICP reaches about its first correspondence distance; where the odometry may have drifted
  // farther than a place is wide, it also starts a drift sigma away on either axis.
  std::vector<Pose2D> seeds{guess};
  if (drift > options_.scan_place_radius) {
    for (const auto& [dx, dy] : {std::pair{1.0, 0.0}, {-1.0, 0.0}, {0.0, 1.0}, {0.0, -1.0}}) {
      seeds.push_back({guess.x + dx * drift, guess.y + dy * drift, guess.phi});
    }
  }
  std::optional<ScanAlignment> best;
  for (const Pose2D& seed : seeds) {
    const ScanAlignment a = aligner_.Align(*node_scans_[s], scan, seed);
    ++alignments_;
    // ICP may slide far from its start (along a corridor, or into a turned fit of sparse
    // points); a fit the odometry cannot have drifted to is not this place.
    const bool plausible =
        std::hypot(a.pose.x - guess.x, a.pose.y - guess.y) <= kPlausibleDriftSigmas * drift &&
        std::abs(std::remainder(a.pose.phi - guess.phi, 2.0 * M_PI)) <= kMaxHeadingCorrection;
    if (plausible && (!best || a.overlap > best->overlap)) best = a;
  }
  return best;
}

ScanVerifications ScanVerifier::Verify(const ScanCheckQuery& q, const std::vector<double>& prior,
                                       const std::vector<char>& aligned,
                                       std::vector<double>& log_likelihood) const {
  const TopoMap& map = *q.map;
  const std::size_t n = map.size();
  ScanVerifications verified;
  if (q.scan->empty() || options_.scan_candidates == 0 || options_.scan_weight == 0.0) {
    return verified;
  }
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
      NearestNodes(map, q.first_comparable_node, q.robot,
                   static_cast<std::size_t>(options_.scan_candidates_near));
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
  const auto k = static_cast<std::size_t>(options_.scan_candidates);
  take_best(by_drive, (k + 1) / 2);
  take_best(by_both, k - (k + 1) / 2);
  // A node not verified (or whose fit the odometry rules out) counts as the worst a scan can
  // say, "not here"; one without a scan (no lasers) is left out.
  // That holds for the nodes whose poses compare with the odometry's: the nearest of them are
  // always checked, so one left out lies away from where the odometry puts the robot. A node of
  // a loaded map not yet anchored on is not placed by the odometry at all: unchecked, nothing is
  // known of it, and it is left neutral (as the new-place state is), so that a robot put down in
  // the map does not rule out all but the few nodes it checked, nor find itself "off the map".
  // A node of comparable pose is left neutral too where the odometry may have drifted farther
  // since its making than the few places the checked nodes cover, and it lies within that drift
  // of the robot: it may be the robot's place as well as any checked one (a corridor of
  // look-alike doors after a long drive), and the look-alikes nearest a drifted guess must not
  // win for having been checked.
  std::vector<double> evidence(n, 0.0);
  for (std::size_t s = static_cast<std::size_t>(q.first_comparable_node); s < n; ++s) {
    if (!node_scans_[s]->empty()) evidence[s] = kWorstScanEvidence;
  }
  for (const std::size_t s : eligible) {
    if (static_cast<int>(s) < q.first_comparable_node) continue;
    const MapNode& node = map.nodes()[s];
    const double drift = DriftSigma(q, node);
    if (drift > kUncertainDriftRadii * options_.scan_place_radius &&
        std::hypot(node.pose.x - q.robot.x, node.pose.y - q.robot.y) <=
            kUncheckedReachSigmas * drift) {
      evidence[s] = 0.0;
    }
  }
  const PreparedScan scan(*q.scan);
  for (const std::size_t s : candidates) {
    const MapNode& node = map.nodes()[s];
    // ICP from where the odometry puts the robot in the node's frame (nodes of comparable
    // poses): it converges to the nearest fit, and in a corridor, where every spot along it
    // fits, only the odometry tells them apart.
    const bool same_frame = static_cast<int>(s) >= q.first_comparable_node;
    ScanAlignment a;
    bool plausible = true;
    if (same_frame) {
      const std::optional<ScanAlignment> fit =
          AlignWithinDrift(q, s, scan, RelativePose(node.pose, q.robot));
      plausible = fit.has_value();
      if (fit) a = *fit;
    } else {
      // A node of another session: no odometry relates the frames, so ICP starts at the node's
      // spot from every heading (its reach in rotation is a few tens of degrees).
      for (int h = 0; h < kGlobalHeadings; ++h) {
        const ScanAlignment b = aligner_.Align(*node_scans_[s], scan,
                                               Pose2D{0.0, 0.0, 2.0 * M_PI * h / kGlobalHeadings});
        ++alignments_;
        if (h == 0 || b.overlap > a.overlap) a = b;
      }
    }
    if (!plausible) continue;  // as if not verified
    // Scans that align say where the robot is; it is at the node's place only when that is
    // near the node (two places an event apart align too).
    evidence[s] = Evidence(a.overlap, std::hypot(a.pose.x, a.pose.y));
    verified[s] = ScanVerification{a, evidence[s]};
  }
  if (options_.share_map_scan_fits) ShareScanFits(q, eligible, verified, evidence);
  for (std::size_t s = 0; s < n; ++s) {
    log_likelihood[s] += options_.scan_weight * evidence[s];
  }
  return verified;
}

void ScanVerifier::ShareScanFits(const ScanCheckQuery& q, const std::vector<std::size_t>& eligible,
                                 ScanVerifications& verified, std::vector<double>& evidence) const {
  // A fit against a node of the loaded map says where the robot stands in that map's frame; the
  // place there is the map's node nearest that spot, which need not be the node fitted: from
  // between two nodes the robot often shares more of the farther one's 180° view (a corridor
  // seen along its length) than of the nearer one's. Only the loaded map's nodes: this
  // session's nearest nodes are checked from the odometry's guess already
  // (scan_candidates_near), and sharing there would merge events into nodes several metres
  // away where the scans reach far.
  const TopoMap& map = *q.map;
  const auto loaded = [&](std::size_t s) { return static_cast<int>(s) < q.first_session_node; };
  // The nodes' own fits, copied: verified[] takes shared ones below, and every own fit is
  // shared whatever the order.
  std::vector<std::pair<std::size_t, ScanAlignment>> fits;
  for (const auto& [s, v] : verified) {
    if (loaded(s)) fits.emplace_back(s, v.alignment);
  }
  for (const auto& [s, fit] : fits) {
    const Pose2D robot = ComposePose(map.nodes()[s].pose, fit.pose);
    for (const std::size_t t : eligible) {
      if (t == s || !loaded(t)) continue;
      const Pose2D& p = map.nodes()[t].pose;
      const double e = Evidence(fit.overlap, std::hypot(robot.x - p.x, robot.y - p.y));
      if (e <= evidence[t]) continue;
      evidence[t] = e;
      ScanAlignment at_t = fit;
      at_t.pose = RelativePose(p, robot);
      verified[t] = ScanVerification{at_t, e};
    }
  }
}

}  // namespace fp
