#include "fp/evaluation/recommended_recogniser.h"

#include <algorithm>

#include "fp/common/error.h"
#include "fp/evaluation/rankers.h"
#include "fp/matching/matcher.h"

namespace fp {

std::string RecommendedRecogniser(double colour_weight, bool have_colour) {
  if (colour_weight > 0.0 && have_colour) return kFusedWithColour;
  return std::string(MatcherName(MatcherKind::kGlobalAlignmentWithUncertainty));
}

std::vector<QueryRanking> RankFusedWithColour(
    const std::vector<Fingerprint>& references, const std::vector<Fingerprint>& queries,
    const std::vector<std::vector<float>>& reference_colour,
    const std::vector<std::vector<float>>& query_colour, const CostOptions& options) {
  if (reference_colour.size() != references.size() || query_colour.size() != queries.size()) {
    throw Error("fused ranking: one colour histogram per fingerprint is needed");
  }
  const MatcherKind kind = MatcherKind::kGlobalAlignmentWithUncertainty;
  const auto matcher = MakeMatcher(kind, options);
  std::vector<QueryRanking> out;
  for (std::size_t q = 0; q < queries.size(); ++q) {
    // The matcher's matches by reference index, then the same fusion as fp-eval's row.
    std::vector<RankedReference> by_index(references.size());
    for (RankedReference& r :
         RankReferences(*matcher, references, queries[q], options.probability_temperature)) {
      by_index[r.index] = std::move(r);
    }
    const Ranker order = [&by_index](std::size_t) {
      QueryScores s;
      for (const RankedReference& r : by_index) s.costs.push_back(r.match.cost);
      return s;
    };
    const Ranker fused =
        FusedRanker(order, DescriptorRanker(reference_colour, query_colour), options.colour_weight);
    const QueryScores scores = fused(q);
    double total = 0.0;
    for (std::size_t r = 0; r < by_index.size(); ++r) {
      by_index[r].match.cost = scores.costs[r];
      by_index[r].likelihood = MatchLikelihood(scores.costs[r], options.probability_temperature);
      total += by_index[r].likelihood;
    }
    for (RankedReference& r : by_index) r.probability = total > 0.0 ? r.likelihood / total : 0.0;
    std::stable_sort(by_index.begin(), by_index.end(),
                     [](const RankedReference& a, const RankedReference& b) {
                       return a.match.cost < b.match.cost;
                     });
    QueryRanking ranking;
    ranking.query = q;
    ranking.matcher = kind;
    ranking.ranked = std::move(by_index);
    ranking.name = kFusedWithColour;
    out.push_back(std::move(ranking));
  }
  return out;
}

}  // namespace fp
