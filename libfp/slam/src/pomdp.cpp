#include "fp/slam/pomdp.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <string>

#include "fp/common/error.h"

namespace fp {

double Entropy(const std::vector<double>& belief) {
  double h = 0.0;
  // Runs of equal probabilities (the nodes a sparse loop did not align, topo_slam.h) share one
  // logarithm: at 100,000 nodes the logarithms would be most of an event's cost.
  double last_p = -1.0, last_term = 0.0;
  for (double p : belief) {
    if (p != last_p) {
      last_p = p;
      last_term = p > 0.0 ? p * std::log(p) : 0.0;
    }
    h -= last_term;
  }
  return h;
}

std::vector<double> UniformBelief(std::size_t n) {
  return std::vector<double>(n, n ? 1.0 / static_cast<double>(n) : 0.0);
}

BeliefPrediction PredictBelief(const TopoMap& map, const std::vector<double>& belief,
                               const Drive& drive, int first_same_frame_node,
                               const MotionModelOptions& o, double pooled, const NodeGrid* grid) {
  const std::size_t n = map.size();
  if (belief.size() != n) throw Error("PredictBelief: belief size differs from the map's");
  const int first_near = std::max(first_same_frame_node, 0);
  if (grid &&
      (grid->first_node() != first_near || static_cast<std::size_t>(first_near) + grid->size() !=
                                               std::max(n, static_cast<std::size_t>(first_near)))) {
    throw Error("PredictBelief: the node grid does not hold the map's nodes from " +
                std::to_string(first_near));
  }
  BeliefPrediction out;
  out.nodes.reserve(n + 1);  // a caller appends the new-place state without a copy
  out.nodes.assign(n, 0.0);
  if (n == 0) {
    out.new_place = 1.0;
    return out;
  }
  const auto gaussian = [&](double miss, double expected_distance) {
    const double z = miss / (o.odometry_sigma + o.odometry_sigma_relative * expected_distance);
    return std::exp(-0.5 * z * z);
  };
  // Where a drive from node `s` began, in the map's frame.
  const auto start_of = [&](int s, double& x, double& y) {
    if (drive.has_start) {
      x = drive.start_x, y = drive.start_y;
    } else {
      x = map.node(s).pose.x, y = map.node(s).pose.y;
    }
  };
  // Weight of moving from `s` to `t` (t == s: staying).
  const auto move_weight = [&](int s, int t, double edge_distance) {
    const bool same_frame =
        drive.has_displacement && s >= first_same_frame_node && t >= first_same_frame_node;
    if (same_frame) {
      double x, y;
      start_of(s, x, y);
      const Pose2D& b = map.node(t).pose;
      const double ex = b.x - x, ey = b.y - y;
      return gaussian(std::hypot(drive.dx - ex, drive.dy - ey), std::hypot(ex, ey));
    }
    if (s == t) return gaussian(drive.distance, 0.0);
    return gaussian(drive.distance - edge_distance, edge_distance);
  };
  // A move from `s` to `t` that no edge records, where their poses put it; the drift between
  // the poses grows with the distance driven between their making.
  const auto near_move = [&](int s, int t) {
    double x, y;
    start_of(s, x, y);
    const MapNode& a = map.node(s);
    const MapNode& c = map.node(t);
    const double ex = c.pose.x - x, ey = c.pose.y - y;
    const double sigma = o.odometry_sigma + o.odometry_sigma_relative * std::hypot(ex, ey) +
                         o.drift_per_metre * std::abs(c.driven_m - a.driven_m);
    if (sigma > o.near_move_max_sigma) return 0.0;  // as vague as the unmodelled move
    const double z = std::hypot(drive.dx - ex, drive.dy - ey) / sigma;
    if (z > 6.0) return 0.0;  // exp(−18): nothing next to the other moves
    const double ratio = o.odometry_sigma / sigma;
    return o.near_move_weight * std::exp(-0.5 * z * z) * ratio * ratio;
  };
  double uniform_mass = pooled;
  std::vector<std::pair<int, double>> candidates;
  std::vector<char> joined(n, 0);   // by an edge to the node s at hand, or s itself
  std::vector<char> reached(n, 0);  // by a move of any node so far
  std::vector<int> within;          // a node's near-move reach in the grid
  for (std::size_t s = 0; s < n; ++s) {
    const double b = belief[s];
    if (b <= 0.0) continue;
    const int si = static_cast<int>(s);
    candidates.clear();
    candidates.emplace_back(si, move_weight(si, si, 0.0));
    joined[s] = 1;
    for (std::size_t e : map.EdgesOf(si)) {
      const MapEdge& edge = map.edges()[e];
      const int other = edge.from == si ? edge.to : edge.from;
      candidates.emplace_back(other, move_weight(si, other, edge.distance));
      joined[static_cast<std::size_t>(other)] = 1;
    }
    if (drive.has_displacement && si >= first_same_frame_node && o.near_move_weight > 0.0 &&
        b > 1e-9) {  // the near moves of a node the belief all but excludes change nothing
      const auto offer = [&](int t) {
        if (joined[static_cast<std::size_t>(t)]) return;
        const double w = near_move(si, t);
        if (w > 0.0) candidates.emplace_back(t, w);
      };
      if (!grid) {
        for (int t = first_near; t < static_cast<int>(n); ++t) offer(t);
      } else {
        // Only the nodes within reach, in id order as above (the same sums, bit for bit). A near
        // move has σ <= near_move_max_sigma, so the node lies within (max − σ0) / relative of
        // the drive's start, and z <= 6 puts it within 6 · max of where the drive ends.
        double x, y;
        start_of(si, x, y);
        double reach = std::hypot(drive.dx, drive.dy) + 6.0 * o.near_move_max_sigma;
        if (o.odometry_sigma_relative > 0.0) {
          reach = std::min(reach,
                           (o.near_move_max_sigma - o.odometry_sigma) / o.odometry_sigma_relative);
        }
        reach = std::max(reach, 0.0) * (1.0 + 1e-9) + 1e-9;  // rounding: never a node short
        within.clear();
        grid->Within(x, y, reach, within);
        std::sort(within.begin(), within.end());
        for (const int t : within) offer(t);
      }
    }
    for (const auto& c : candidates) joined[static_cast<std::size_t>(c.first)] = 0;
    double total = o.new_place_weight + o.unmodelled_move_weight;
    for (const auto& c : candidates) total += c.second;
    if (total < 1e-300) {  // all weights 0: nothing at all explains this drive from s
      uniform_mass += b;
      continue;
    }
    for (const auto& c : candidates) {
      out.nodes[c.first] += b * c.second / total;
      if (!reached[static_cast<std::size_t>(c.first)]) {
        reached[static_cast<std::size_t>(c.first)] = 1;
        out.reached.push_back(c.first);
      }
    }
    out.new_place += b * o.new_place_weight / total;
    uniform_mass += b * o.unmodelled_move_weight / total;
  }
  out.background = uniform_mass / static_cast<double>(n);
  for (double& p : out.nodes) p += out.background;
  return out;
}

double PlaceTypeLogLikelihood(PlaceType observed, PlaceType node, const ObservationOptions& o) {
  // "unknown" on either side tells nothing.
  if (observed == PlaceType::kUnknown || node == PlaceType::kUnknown) return 0.0;
  // A disagreement spreads what agreement leaves over the other known types.
  const double p = observed == node ? o.place_type_agreement
                                    : (1.0 - o.place_type_agreement) / (kKnownPlaceTypes - 1);
  return std::log(std::max(p, 1e-12));
}

std::vector<double> UpdateBelief(const std::vector<double>& prior,
                                 const std::vector<double>& log_likelihood) {
  if (prior.size() != log_likelihood.size()) {
    throw Error("UpdateBelief: prior and likelihood sizes differ");
  }
  const std::size_t n = prior.size();
  std::vector<double> out(n, 0.0);
  if (n == 0) return out;
  const double max_ll = *std::max_element(log_likelihood.begin(), log_likelihood.end());
  double total = 0.0;
  // Runs of equal log-likelihoods (the nodes a sparse loop did not align) share one exp.
  double last_ll = std::numeric_limits<double>::quiet_NaN(), last_factor = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(log_likelihood[i] == last_ll)) {
      last_ll = log_likelihood[i];
      last_factor = std::exp(last_ll - max_ll);
    }
    out[i] = prior[i] * last_factor;
    total += out[i];
  }
  if (total <= 0.0) {
    for (std::size_t i = 0; i < n; ++i) out[i] = std::exp(log_likelihood[i] - max_ll);
    total = 0.0;
    for (double p : out) total += p;
  }
  // A NaN in the belief is an error, never a figure in the trace (a likelihood not finite).
  if (!(total > 0.0 && total < std::numeric_limits<double>::infinity())) {
    throw Error("belief update: the likelihoods are not finite numbers");
  }
  for (double& p : out) p /= total;
  return out;
}

}  // namespace fp
