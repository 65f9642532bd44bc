#include "fp/evaluation/rankers.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>

#include "fp/common/error.h"
#include "fp/evaluation/fourier_signature.h"
#include "fp/evaluation/place_descriptor.h"
#include "fp/matching/heading_window.h"

namespace fp {

Ranker MatcherRanker(const Matcher& matcher, const std::vector<Fingerprint>& references,
                     const std::vector<Fingerprint>& queries,
                     std::optional<double> heading_window) {
  if (heading_window) {
    for (const auto* set : {&references, &queries}) {
      for (const Fingerprint& f : *set) {
        if (!f.pose) {
          throw Error("a known heading needs every fingerprint's pose; '" + f.id + "' (label '" +
                      f.label + "') has none");
        }
      }
    }
    return [&matcher, &references, &queries, window = *heading_window](std::size_t q) {
      QueryScores s;
      for (const Fingerprint& r : references) {
        const MatchResult m =
            MatchWithinHeading(matcher, r, queries[q], queries[q].pose->phi - r.pose->phi, window);
        s.costs.push_back(m.cost);
        s.headings.push_back(m.heading);
      }
      return s;
    };
  }
  // RankReferences gives each reference's MatchResult, through the fast exact engine for global
  // alignment; the protocol wants them in reference order.
  return [&matcher, &references, &queries](std::size_t q) {
    QueryScores s;
    s.costs.resize(references.size());
    s.headings.resize(references.size());
    for (const RankedReference& r : RankReferences(matcher, references, queries[q], 1.0)) {
      s.costs[r.index] = r.match.cost;
      s.headings[r.index] = r.match.heading;
    }
    return s;
  };
}

Ranker DescriptorRanker(const std::vector<std::vector<float>>& references,
                        const std::vector<std::vector<float>>& queries) {
  return [&references, &queries](std::size_t q) {
    QueryScores s;
    for (const auto& r : references) s.costs.push_back(DescriptorDistance(r, queries[q]));
    return s;
  };
}

Ranker Memoised(Ranker ranker) {
  auto scores = std::make_shared<std::map<std::size_t, QueryScores>>();
  return [ranker = std::move(ranker), scores](std::size_t q) {
    auto it = scores->find(q);
    if (it == scores->end()) it = scores->emplace(q, ranker(q)).first;
    return it->second;
  };
}

namespace {

// The median of the finite costs but the held-out one; 0 when there are none.
double MedianCost(const std::vector<double>& costs, int held) {
  std::vector<double> finite;
  for (std::size_t r = 0; r < costs.size(); ++r) {
    if (static_cast<int>(r) != held && std::isfinite(costs[r])) finite.push_back(costs[r]);
  }
  if (finite.empty()) return 0.0;
  const auto mid = finite.begin() + static_cast<std::ptrdiff_t>(finite.size() / 2);
  std::nth_element(finite.begin(), mid, finite.end());
  return *mid;
}

}  // namespace

Ranker FusedRanker(Ranker order, Ranker appearance, double weight, std::vector<int> held_out) {
  if (!(weight >= 0.0 && weight <= 1.0)) {
    throw Error("fused ranker: weight " + std::to_string(weight) + " is not in [0, 1]");
  }
  return [order = std::move(order), appearance = std::move(appearance), weight,
          held_out = std::move(held_out)](std::size_t q) {
    QueryScores a = order(q);
    const QueryScores b = appearance(q);
    if (a.costs.size() != b.costs.size()) throw Error("fused ranker: ranker size mismatch");
    const int held = held_out.empty() ? -1 : held_out[q];
    // A median of 0 (every other cost 0, or none finite) leaves that term unscaled.
    const double ma = MedianCost(a.costs, held), mb = MedianCost(b.costs, held);
    const double sa = ma > 0.0 ? 1.0 / ma : 1.0, sb = mb > 0.0 ? 1.0 / mb : 1.0;
    for (std::size_t r = 0; r < a.costs.size(); ++r) {
      if (!std::isfinite(a.costs[r]) || !std::isfinite(b.costs[r])) {
        a.costs[r] = std::numeric_limits<double>::infinity();
        continue;
      }
      a.costs[r] = (1.0 - weight) * a.costs[r] * sa + weight * b.costs[r] * sb;
    }
    return a;
  };
}

Ranker FourierSignatureRanker(const std::vector<std::vector<float>>& references,
                              const std::vector<std::vector<float>>& queries) {
  return [&references, &queries](std::size_t q) {
    QueryScores s;
    for (const auto& r : references) {
      s.costs.push_back(FourierSignatureDistance(r, queries[q], kFourierCoefficients));
      s.headings.push_back(r.empty() || queries[q].empty()
                               ? 0.0
                               : FourierSignatureHeading(queries[q], r, kFourierCoefficients));
    }
    return s;
  };
}

}  // namespace fp
