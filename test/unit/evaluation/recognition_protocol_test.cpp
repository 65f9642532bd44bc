#include "fp/evaluation/recognition_protocol.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "fp/evaluation/rankers.h"
#include "fp/matching/global_alignment.h"
#include "fp/test/labelled_fingerprints.h"

namespace fp {
namespace {

using test::Labelled;

TEST(PlaceRecognition, PerfectRankerScoresAsThePaperCounts) {
  const std::vector<Fingerprint> refs = {Labelled("cccvvA", "a"), Labelled("bbGGKn", "b"),
                                         Labelled("AAAvcb", "c")};
  // Queries: two of 'a', one of 'b' turned by two features (heading 2·60° = 120°), one of 'c'
  // with a feature missing.
  std::vector<Fingerprint> queries = {refs[0], refs[0], refs[1], refs[2]};
  queries[1].features.erase(queries[1].features.begin());      // "ccvvA"
  queries[3].features.erase(queries[3].features.begin() + 1);  // "AAvcb"
  // "bbGGKn" turned so that the robot's heading is +120°: every bearing is 120° smaller.
  queries[2] = refs[1];
  for (Feature& f : queries[2].features) f.bearing = WrapBearing(f.bearing - 2 * M_PI / 3);
  std::stable_sort(queries[2].features.begin(), queries[2].features.end(),
                   [](const Feature& x, const Feature& y) { return x.bearing < y.bearing; });
  queries[2].pose = Pose2D{0, 0, 2 * M_PI / 3};
  const GlobalAlignment ga(CostModel(), true);
  const RecognitionResult r =
      EvaluateRecognition("ga", refs, queries, MatcherRanker(ga, refs, queries));
  EXPECT_EQ(r.right, 4);
  EXPECT_DOUBLE_EQ(r.success_rate, 1.0);
  EXPECT_DOUBLE_EQ(r.mean_rank, 1.0);
  EXPECT_DOUBLE_EQ(r.recall_at[0], 1.0);
  EXPECT_EQ(r.confusion[0][0], 2);
  EXPECT_EQ(r.confusion[1][1], 1);
  EXPECT_EQ(r.heading_samples, 4);
  EXPECT_LT(r.heading_error_median_deg, 1e-6);
  ASSERT_TRUE(r.fitted_temperature.has_value());
  EXPECT_GT(*r.fitted_temperature, 0.0);
}

TEST(PlaceRecognition, AQueryNothingScoresIsWrongAndPredictsNoLabel) {
  // A baseline whose sensor the second query lacks: every reference is at +inf from it.
  const std::vector<Fingerprint> refs = {Labelled("c", "a"), Labelled("v", "b")};
  const std::vector<Fingerprint> queries = {Labelled("c", "a"), Labelled("v", "b")};
  const double inf = std::numeric_limits<double>::infinity();
  const RecognitionResult r = EvaluateRecognition("blind", refs, queries, [&](std::size_t q) {
    return q == 0 ? QueryScores{{0.1, 0.9}, {}} : QueryScores{{inf, inf}, {}};
  });
  EXPECT_EQ(r.right, 1);
  EXPECT_DOUBLE_EQ(r.success_rate, 0.5);
  EXPECT_EQ(r.ranks, (std::vector<int>{1, 3}));  // not ranked: after both reference labels
  EXPECT_EQ(r.top_labels, (std::vector<std::string>{"a", ""}));
  EXPECT_EQ(r.confusion[0][0], 1);
  EXPECT_EQ(r.confusion[1][0] + r.confusion[1][1], 0);
}

TEST(PlaceRecognition, RanksCountFromTheWrongSide) {
  const std::vector<Fingerprint> refs = {Labelled("c", "a"), Labelled("v", "b"),
                                         Labelled("b", "c")};
  const std::vector<Fingerprint> queries = {Labelled("c", "a"), Labelled("c", "b"),
                                            Labelled("c", "zzz")};
  // A ranker that prefers a, then b, then c for every query.
  const Ranker fixed = [](std::size_t) { return QueryScores{{1.0, 2.0, 3.0}, {}}; };
  const RecognitionResult r = EvaluateRecognition("fixed", refs, queries, fixed);
  ASSERT_EQ(r.ranks.size(), 3u);
  EXPECT_EQ(r.ranks[0], 1);
  EXPECT_EQ(r.ranks[1], 2);
  EXPECT_EQ(r.ranks[2], 4);  // no reference for 'zzz': R + 1
  EXPECT_EQ(r.top_labels, (std::vector<std::string>{"a", "a", "a"}));
  EXPECT_NEAR(r.success_rate, 1.0 / 3, 1e-12);
  EXPECT_NEAR(r.mean_rank, 7.0 / 3, 1e-12);
  EXPECT_EQ(r.heading_samples, 0);
}

TEST(PlaceRecognition, TheSplitByLabelsNamesEachQuerysOwnReference) {
  const FirstPerLabelSplit split = SplitFirstPerLabel({"a", "b", "", "a", "c", "b", "a"});
  EXPECT_EQ(split.references, (std::vector<std::size_t>{0, 1, 4}));
  EXPECT_EQ(split.queries, (std::vector<std::size_t>{3, 5, 6}));
  EXPECT_EQ(split.own, (std::vector<int>{0, 1, 0}));
}

TEST(PlaceRecognition, OwnLogProbabilityIsTheSoftmaxOfTheNegatedCosts) {
  const std::vector<double> costs = {2.0, 1.0, 4.0};
  const double tau = 0.5;
  double z = 0.0;
  for (double c : costs) z += std::exp(-c / tau);
  EXPECT_NEAR(OwnLogProbability(costs, 0, tau), -2.0 / tau - std::log(z), 1e-12);
  EXPECT_NEAR(OwnLogProbability(costs, 1, tau), -1.0 / tau - std::log(z), 1e-12);
  // Shifted by the least cost: large costs do not underflow, and an infinite one counts 0.
  EXPECT_NEAR(OwnLogProbability({1000.0, 1001.0, std::numeric_limits<double>::infinity()}, 0, 1.0),
              -std::log(1.0 + std::exp(-1.0)), 1e-12);
}

}  // namespace
}  // namespace fp
