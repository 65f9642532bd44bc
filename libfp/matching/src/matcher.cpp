#include "fp/matching/matcher.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "fp/common/error.h"
#include "fp/matching/all_rotation_alignment.h"
#include "fp/matching/global_alignment.h"
#include "fp/matching/min_energy.h"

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

std::unique_ptr<Matcher> MakeMatcher(MatcherKind kind, const CostOptions& options) {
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

double MatchLikelihood(double cost, double temperature) {
  return std::exp(-cost / temperature);
}

std::vector<RankedReference> RankReferences(const Matcher& matcher,
                                            const std::vector<Fingerprint>& references,
                                            const Fingerprint& query, double temperature) {
  std::vector<RankedReference> ranked(references.size());
  double total = 0.0;
  // Global alignment: the all-rotation engine finds each reference's exact cost and best
  // rotation (the reference's bits), and the reference implementation then traces only that
  // rotation's path, O(m·n) instead of O(m·n²). Same MatchResult as matcher.Match.
  const auto* global = dynamic_cast<const GlobalAlignment*>(&matcher);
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
    total += ranked[i].likelihood;
  }
  for (auto& r : ranked) r.probability = total > 0.0 ? r.likelihood / total : 0.0;
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const RankedReference& a, const RankedReference& b) {
                     return a.match.cost < b.match.cost;
                   });
  return ranked;
}

double HeadingFromPath(const Fingerprint& reference, const Fingerprint& query,
                       const std::vector<AlignedPair>& path) {
  double s_same = 0.0, c_same = 0.0, s_all = 0.0, c_all = 0.0;
  int same = 0, all = 0;
  for (const AlignedPair& p : path) {
    if (p.reference < 0 || p.query < 0) continue;
    const Feature& a = reference.features[p.reference];
    const Feature& b = query.features[p.query];
    const double d = a.bearing - b.bearing;
    s_all += std::sin(d);
    c_all += std::cos(d);
    ++all;
    if (a.symbol == b.symbol) {
      s_same += std::sin(d);
      c_same += std::cos(d);
      ++same;
    }
  }
  if (same > 0) return WrapBearing(std::atan2(s_same, c_same));
  if (all > 0) return WrapBearing(std::atan2(s_all, c_all));
  return 0.0;
}

double Dissimilarity(double cost, std::size_t m, std::size_t n) {
  const double half = 0.5 * static_cast<double>(m + n);
  return half > 0.0 ? cost / half : 0.0;
}

}  // namespace fp
