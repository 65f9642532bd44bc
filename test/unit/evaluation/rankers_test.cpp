#include "fp/evaluation/rankers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "fp/common/error.h"
#include "fp/matching/global_alignment.h"
#include "fp/test/labelled_fingerprints.h"

namespace fp {
namespace {

using test::Labelled;

Ranker Rows(std::vector<std::vector<double>> rows, std::vector<double> headings = {}) {
  return [rows = std::move(rows), headings = std::move(headings)](std::size_t q) {
    QueryScores s;
    s.costs = rows[q];
    s.headings = headings;
    return s;
  };
}

TEST(PlaceRecognition, AFusedRankerMixesRowsOnTheScaleOfTheirMedians) {
  const double inf = std::numeric_limits<double>::infinity();
  const Ranker order = Rows({{11, 10, 20}, {1, 5, 5}}, {0.1, 0.2, 0.3});
  const Ranker appearance = Rows({{0.1, 0.4, 0.4}, {0.2, 0.1, inf}});
  const QueryScores first = FusedRanker(order, appearance, 0.3)(0);
  // medians 11 and 0.4: 0.7·(1, 10/11, 20/11) + 0.3·(0.25, 1, 1)
  ASSERT_EQ(first.costs.size(), 3u);
  EXPECT_NEAR(first.costs[0], 0.7 * 1.0 + 0.3 * 0.25, 1e-12);
  EXPECT_NEAR(first.costs[1], 0.7 * 10.0 / 11.0 + 0.3 * 1.0, 1e-12);
  EXPECT_NEAR(first.costs[2], 0.7 * 20.0 / 11.0 + 0.3 * 1.0, 1e-12);
  EXPECT_LT(first.costs[0], first.costs[1]);  // the appearance overrules a near tie
  EXPECT_EQ(first.headings, (std::vector<double>{0.1, 0.2, 0.3}));
  const QueryScores second = FusedRanker(order, appearance, 0.3)(1);
  // The clear order (1 against 5) keeps its place against a mild appearance preference.
  EXPECT_LT(second.costs[0], second.costs[1]);
  EXPECT_EQ(second.costs[2], inf);
  // Weight 0 is the matcher alone, up to its scale; the held-out entry stays out of the median.
  const QueryScores alone = FusedRanker(order, appearance, 0.0, {0, 0})(0);
  EXPECT_NEAR(alone.costs[1], 10.0 / 20.0, 1e-12);  // of 10 and 20 (11 held out) the upper
  EXPECT_THROW(FusedRanker(order, appearance, 1.5), Error);
}

TEST(PlaceRecognition, AMemoisedRankerScoresEachQueryOnce) {
  int calls = 0;
  const Ranker counted = [&calls](std::size_t q) {
    ++calls;
    QueryScores s;
    s.costs = {static_cast<double>(q)};
    return s;
  };
  const Ranker memo = Memoised(counted);
  const Ranker copy = memo;
  EXPECT_EQ(memo(3).costs[0], 3.0);
  EXPECT_EQ(copy(3).costs[0], 3.0);
  EXPECT_EQ(memo(4).costs[0], 4.0);
  EXPECT_EQ(calls, 2);
}

TEST(PlaceRecognition, AKnownHeadingTakesTheTurnThePosesSayAndNeedsThem) {
  // "cvcvcv" (a feature every 60°) looks the same after every turn of two features; the query is
  // it seen by a robot turned by 60°, as its pose says: it fits exactly at 60°, 180° and 300°.
  const std::vector<Fingerprint> refs = {Labelled("cvcvcv", "a"), Labelled("AAbbGG", "b")};
  std::vector<Fingerprint> queries = {Labelled("cvcvcv", "a", M_PI / 3)};
  for (Feature& f : queries[0].features) f.bearing = WrapBearing(f.bearing - M_PI / 3);
  std::stable_sort(queries[0].features.begin(), queries[0].features.end(),
                   [](const Feature& x, const Feature& y) { return x.bearing < y.bearing; });
  const GlobalAlignment ga(CostModel(), true);
  const QueryScores told = MatcherRanker(ga, refs, queries, 10 * M_PI / 180)(0);
  EXPECT_NEAR(told.costs[0], 0.0, 1e-9);
  EXPECT_LT(AngularDistance(told.headings[0], M_PI / 3), 1e-6);
  // Told a turn of 120° (a pose that says so): within 10° of it every rotation puts a 'c' on a
  // 'v'.
  queries[0].pose->phi = 2 * M_PI / 3;
  const QueryScores misled = MatcherRanker(ga, refs, queries, 10 * M_PI / 180)(0);
  EXPECT_GT(misled.costs[0], 0.1);
  // Without a pose the known heading has nothing to come from.
  queries[0].pose.reset();
  EXPECT_THROW(MatcherRanker(ga, refs, queries, 0.1), Error);
}

}  // namespace
}  // namespace fp
