#include "fp/matching/matcher.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "fp/common/error.h"
#include "fp/matching/all_rotation_alignment.h"
#include "fp/matching/global_alignment.h"
#include "fp/matching/min_energy.h"
#include "fp/matching/ring_matcher.h"

namespace fp {

std::string_view MatcherName(MatcherKind kind) {
  switch (kind) {
    case MatcherKind::kMinimumEnergy:
      return "min_energy";
    case MatcherKind::kGlobalAlignment:
      return "global_alignment";
    case MatcherKind::kGlobalAlignmentWithUncertainty:
      break;
  }
  return "global_alignment_uncertainty";
}

std::optional<MatcherKind> ParseMatcherName(std::string_view name) {
  for (MatcherKind k : AllMatcherKinds()) {
    if (MatcherName(k) == name) return k;
  }
  return std::nullopt;
}

std::vector<MatcherKind> AllMatcherKinds() {
  return {MatcherKind::kMinimumEnergy, MatcherKind::kGlobalAlignment,
          MatcherKind::kGlobalAlignmentWithUncertainty};
}

std::vector<MatcherKind> ParseMatcherList(const std::string& list, const std::string& option) {
  if (list == "all") return AllMatcherKinds();
  std::vector<MatcherKind> kinds;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = list.find(',', start);
    const std::string name =
        list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto kind = ParseMatcherName(name);
    if (!kind) {
      throw Error(option + ": unknown matcher '" + name +
                  "' (use all, min_energy, global_alignment, global_alignment_uncertainty)");
    }
    kinds.push_back(*kind);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return kinds;
}

namespace {
// The matcher of one ring (one circular string): what RingMatcher matches each ring with.
std::unique_ptr<Matcher> MakeOneRingMatcher(MatcherKind kind, const CostOptions& options) {
  switch (kind) {
    case MatcherKind::kMinimumEnergy:
      return std::make_unique<MinimumEnergy>(options);
    case MatcherKind::kGlobalAlignment:
      return std::make_unique<GlobalAlignment>(CostModel(options), false);
    case MatcherKind::kGlobalAlignmentWithUncertainty:
      break;
  }
  return std::make_unique<GlobalAlignment>(CostModel(options), true);
}
}  // namespace

std::unique_ptr<Matcher> MakeMatcher(MatcherKind kind, const CostOptions& options) {
  CostOptions ringed = options;
  ringed.occlusion_cost = options.ringed_occlusion_cost;
  return std::make_unique<RingMatcher>(MakeOneRingMatcher(kind, options), options.lower_ring_weight,
                                       MakeOneRingMatcher(kind, ringed));
}

double MatchLikelihood(double cost, double temperature) {
  return std::exp(-cost / temperature);
}

double EvidenceTemperature(double temperature, std::size_t features, double evidence_features) {
  if (evidence_features <= 0.0) return temperature;
  return temperature * std::max(1.0, static_cast<double>(features) / evidence_features);
}

std::vector<RankedReference> RankReferences(const Matcher& matcher,
                                            const std::vector<Fingerprint>& references,
                                            const Fingerprint& query, double temperature) {
  std::vector<RankedReference> ranked(references.size());
  double total = 0.0;
  // Global alignment: the all-rotation engine finds each reference's exact cost and best
  // rotation (the reference's bits), and the reference implementation then traces only that
  // rotation's path, O(m·n) instead of O(m·n²). Same MatchResult as matcher.Match.
  // A RingMatcher on fingerprints of one ring is its inner matcher (ring_matcher.h), which may
  // be a global alignment.
  const Matcher* one_ring = &matcher;
  if (const auto* rings = dynamic_cast<const RingMatcher*>(&matcher);
      rings != nullptr && !HasRings(query) &&
      std::none_of(references.begin(), references.end(),
                   [](const Fingerprint& r) { return HasRings(r); })) {
    one_ring = &rings->inner();
  }
  const auto* global = dynamic_cast<const GlobalAlignment*>(one_ring);
  std::optional<AllRotationAlignment> engine;
  std::optional<PreparedQuery> prepared_query;
  if (global != nullptr) {
    engine.emplace(global->costs(), AllRotationOptions{global->with_uncertainty()});
    prepared_query = engine->PrepareQuery(query);
  }
  for (std::size_t i = 0; i < references.size(); ++i) {
    ranked[i].index = i;
    if (global != nullptr) {
      const RotationMatch best =
          *engine->BestWithin(engine->PrepareReference(references[i]), *prepared_query,
                              std::numeric_limits<double>::infinity());
      ranked[i].match = global->MatchAtRotation(references[i], query, best.rotation);
    } else {
      ranked[i].match = matcher.Match(references[i], query);
    }
    ranked[i].likelihood = MatchLikelihood(ranked[i].match.cost, temperature);
  }
  // Normalised in log space, from the best reference's cost: every likelihood may underflow to
  // 0 (costs of 5 at τ = 0.001), which would leave no probability but 0 in the row.
  double best = std::numeric_limits<double>::infinity();
  for (const auto& r : ranked) best = std::min(best, r.match.cost);
  for (auto& r : ranked) {
    r.probability = r.match.cost < std::numeric_limits<double>::infinity()
                        ? std::exp(-(r.match.cost - best) / temperature)
                        : 0.0;
    total += r.probability;
  }
  for (auto& r : ranked) r.probability = total > 0.0 ? r.probability / total : 0.0;
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const RankedReference& a, const RankedReference& b) {
                     return a.match.cost < b.match.cost;
                   });
  return ranked;
}

namespace {

// Features whose value is their distance from the robot (feature.h).
bool Ranged(char symbol) {
  return symbol == 'c' || symbol == 'e' || symbol == 'f';
}

// The parallax fit of HeadingFromPath: at least this many pairs (three unknowns, and a margin
// against a wrong pair), ranges floored (a corner at the robot's feet would weigh without
// bound), a fixed number of Gauss–Newton steps (more lower the error no further, and in a
// changed room let wrong pairs pull the fit away: docs/results.md "Heading from a match") with
// Huber weights of this threshold (about a vertical edge's spread);
// a fit that puts the robots more than this many mean ranges apart has run off (the circular
// mean is kept).
constexpr std::size_t kMinParallaxPairs = 6;
constexpr double kMinParallaxRangeM = 0.3;
constexpr int kParallaxIterations = 6;
constexpr double kParallaxHuberRad = 5.0 * M_PI / 180.0;
constexpr double kMaxParallaxShiftRanges = 10.0;

}  // namespace

double HeadingFromPath(const Fingerprint& reference, const Fingerprint& query,
                       const std::vector<AlignedPair>& path) {
  // The pairs that speak for the heading: those of identical symbols (any aligned pair if none).
  bool any_same = false;
  for (const AlignedPair& p : path) {
    any_same =
        any_same || (p.reference >= 0 && p.query >= 0 &&
                     reference.features[p.reference].symbol == query.features[p.query].symbol);
  }
  std::vector<std::pair<const Feature*, const Feature*>> pairs;
  double sin_sum = 0.0, cos_sum = 0.0;
  for (const AlignedPair& p : path) {
    if (p.reference < 0 || p.query < 0) continue;
    const Feature& a = reference.features[p.reference];
    const Feature& b = query.features[p.query];
    if (any_same && a.symbol != b.symbol) continue;
    pairs.emplace_back(&a, &b);
    sin_sum += std::sin(a.bearing - b.bearing);
    cos_sum += std::cos(a.bearing - b.bearing);
  }
  if (pairs.empty()) return 0.0;
  const double mean = WrapBearing(std::atan2(sin_sum, cos_sum));

  // The two robots stand apart (a place is a room, not a spot): a feature is seen from the
  // query robot at a bearing that differs by more than the heading, by the parallax of the
  // translation between them, largest for the nearest features. The circular mean takes that
  // for noise, and it is not: it is most of the error between two spots of one office. So the
  // heading is fitted with the translation t: each feature is put at its range r along its
  // query bearing q (corners, segment ends and virtual features have one; the others take the
  // mean of those, or any common range when there is none: the fit is the same up to the
  // scale of t), and (heading, t) minimise the reference bearings' residuals, Gauss–Newton from
  // (mean, 0) with Huber weights against wrong pairs (a changed room). Empty-space features are
  // left out: their bearings split a gap evenly and do not move with the robot as a point
  // does. What it gains on the offices protocol: docs/results.md "Heading from a match" (README,
  // "Heading from a match").
  double range_sum = 0.0;
  int ranged = 0;
  for (const auto& [a, b] : pairs) {
    if (Ranged(b->symbol) && b->value > 0.0) {
      range_sum += b->value;
      ++ranged;
    }
  }
  const double mean_range = ranged > 0 ? range_sum / ranged : 1.0;
  struct Point {
    double reference_bearing, x, y;  // the feature in the query robot's frame
  };
  std::vector<Point> points;
  for (const auto& [a, b] : pairs) {
    if (b->symbol == 'n') continue;
    const double r =
        Ranged(b->symbol) && b->value > 0.0 ? std::max(kMinParallaxRangeM, b->value) : mean_range;
    points.push_back({a->bearing, r * std::cos(b->bearing), r * std::sin(b->bearing)});
  }
  if (points.size() < kMinParallaxPairs) return mean;
  double heading = mean, tx = 0.0, ty = 0.0;
  std::vector<double> weight(points.size(), 1.0), residual(points.size());
  for (int iteration = 0; iteration < kParallaxIterations; ++iteration) {
    Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    const double c = std::cos(heading), s = std::sin(heading);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Point& p = points[i];
      // The point in the reference robot's frame: turned by the heading, moved by t.
      const double rx = c * p.x - s * p.y, ry = s * p.x + c * p.y;
      const double x = rx + tx, y = ry + ty, rho2 = x * x + y * y;
      if (rho2 < 1e-6) return mean;  // a feature on the reference robot: no bearing
      residual[i] = std::remainder(p.reference_bearing - std::atan2(y, x), 2.0 * M_PI);
      // d bearing / d (heading, t_x, t_y).
      const Eigen::Vector3d j((x * rx + y * ry) / rho2, -y / rho2, x / rho2);
      normal += weight[i] * j * j.transpose();
      rhs += weight[i] * residual[i] * j;
    }
    const Eigen::LDLT<Eigen::Matrix3d> solver(normal);
    // Bearings bunched on one side cannot tell a turn from a translation: keep the mean.
    if (solver.info() != Eigen::Success || solver.rcond() < 1e-6) return mean;
    const Eigen::Vector3d step = solver.solve(rhs);
    heading += step[0];
    tx += step[1];
    ty += step[2];
    // Two spots of one place are not many ranges apart: a fit that runs off is not kept.
    if (!std::isfinite(heading) || std::hypot(tx, ty) > kMaxParallaxShiftRanges * mean_range) {
      return mean;
    }
    // The next step's weights from this one's residuals (the first step weighs all pairs
    // alike: before t is fitted, the parallax itself looks like an outlier).
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double e = std::abs(residual[i]);
      weight[i] = e <= kParallaxHuberRad ? 1.0 : kParallaxHuberRad / e;
    }
  }
  return WrapBearing(heading);
}

double Dissimilarity(double cost, std::size_t m, std::size_t n) {
  const double half = 0.5 * static_cast<double>(m + n);
  return half > 0.0 ? cost / half : 0.0;
}

}  // namespace fp
