// The recommended recogniser (fp/evaluation/recommended_recogniser.h): which row it is, and
// fp-match's ranking by it — the alignment's order with the colour histogram's say at the weight.
#include "fp/evaluation/recommended_recogniser.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fp/common/error.h"
#include "fp/matching/matcher.h"
#include "fp/test/labelled_fingerprints.h"

namespace fp {
namespace {

using test::Labelled;

TEST(RecommendedRecogniser, IsTheFusedRowWhenColourIsAtHandAndWeighs) {
  EXPECT_EQ(RecommendedRecogniser(0.3, true), kFusedWithColour);
  EXPECT_EQ(RecommendedRecogniser(0.0, true), "global_alignment_uncertainty");
  EXPECT_EQ(RecommendedRecogniser(0.3, false), "global_alignment_uncertainty");
}

TEST(RecommendedRecogniser, RanksByTheOrderAndTheColoursAtTheWeight) {
  // The query is reference a's string; b's differs by one hue, c's by everything. Its colours are
  // b's, and a's are others. Divided by their medians (b's alignment cost, and 4), the fused costs
  // are w for a and 1 − w for b: a leads below w = 0.5, b above.
  const std::vector<Fingerprint> refs = {Labelled("cccvvA", "a"), Labelled("cccvvB", "b"),
                                         Labelled("bbGGKn", "c")};
  const std::vector<Fingerprint> queries = {Labelled("cccvvA", "q")};
  const std::vector<std::vector<float>> ref_colour = {{0, 0, 0, 1}, {1, 0, 0, 0}, {0, 1, 0, 0}};
  const std::vector<std::vector<float>> query_colour = {{1, 0, 0, 0}};
  CostOptions o;
  const auto matcher = MakeMatcher(MatcherKind::kGlobalAlignmentWithUncertainty, o);
  const auto alone = RankReferences(*matcher, refs, queries[0], o.probability_temperature);
  for (const double w : {0.3, 0.7}) {
    o.colour_weight = w;
    const auto rankings = RankFusedWithColour(refs, queries, ref_colour, query_colour, o);
    ASSERT_EQ(rankings.size(), 1u);
    EXPECT_EQ(RankingName(rankings[0]), kFusedWithColour);
    const auto& ranked = rankings[0].ranked;
    ASSERT_EQ(ranked.size(), 3u);
    EXPECT_EQ(ranked[0].index, w < 0.5 ? 0u : 1u) << w;
    EXPECT_EQ(ranked[2].index, 2u) << w;
    double total = 0.0;
    for (const RankedReference& r : ranked) {
      total += r.probability;
      const double expected = r.index == 0 ? w : r.index == 1 ? 1.0 - w : ranked[2].match.cost;
      EXPECT_NEAR(r.match.cost, expected, 1e-12) << w << " reference " << r.index;
      // The heading is the alignment's, for the same reference.
      for (const RankedReference& a : alone) {
        if (a.index == r.index) {
          EXPECT_DOUBLE_EQ(r.match.heading, a.match.heading);
        }
      }
    }
    EXPECT_NEAR(total, 1.0, 1e-12);
  }
  EXPECT_THROW(RankFusedWithColour(refs, queries, {}, query_colour, o), Error);
}

}  // namespace
}  // namespace fp
