#include "fp/evaluation/place_recognition.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "fp/common/error.h"
#include "fp/matching/global_alignment.h"

namespace fp {
namespace {

Fingerprint Labelled(const std::string& symbols, const std::string& label, double phi = 0.0) {
  Fingerprint f = FingerprintFromSymbols(symbols);
  f.label = label;
  f.pose = Pose2D{0, 0, phi};
  return f;
}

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

// Two rankers of one query against three references, as fixed rows.
Ranker Rows(std::vector<std::vector<double>> rows, std::vector<double> headings = {}) {
  return [rows = std::move(rows), headings = std::move(headings)](std::size_t q) {
    QueryScores s;
    s.costs = rows[q];
    s.headings = headings;
    return s;
  };
}

// Each row is put on the scale of its median, then mixed: a matcher that barely prefers the
// wrong place (cost 10 against 11) is overruled by an appearance that clearly prefers the
// right one, and not the other way round; +inf stays out; the headings are the matcher's.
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
  EXPECT_NEAR(r.success_rate, 1.0 / 3, 1e-12);
  EXPECT_NEAR(r.mean_rank, 7.0 / 3, 1e-12);
  EXPECT_EQ(r.heading_samples, 0);
}

TEST(PlaceRecognition, FirstPerLabelSplit) {
  std::vector<Fingerprint> refs, queries;
  SplitFirstPerLabel({Labelled("c", "a"), Labelled("v", "a"), Labelled("b", "b"), Labelled("n", ""),
                      Labelled("f", "b")},
                     &refs, &queries);
  ASSERT_EQ(refs.size(), 2u);
  EXPECT_EQ(refs[0].symbols(), "c");
  EXPECT_EQ(refs[1].symbols(), "b");
  ASSERT_EQ(queries.size(), 2u);
  EXPECT_EQ(queries[1].symbols(), "f");
}

TEST(PlaceRecognition, LeaveOneOutSplitMakesEveryRepeatedPlaceAQuery) {
  std::vector<Fingerprint> refs, queries;
  std::vector<int> held_out;
  SplitLeaveOneOut({Labelled("c", "a"), Labelled("v", "b"), Labelled("n", ""), Labelled("f", "a"),
                    Labelled("b", "z"), Labelled("G", "a")},
                   &refs, &queries, &held_out);
  // Every labelled one is a reference; 'b' and 'z' (one each) are never queries.
  ASSERT_EQ(refs.size(), 5u);
  EXPECT_EQ(refs[2].symbols(), "f");
  ASSERT_EQ(queries.size(), 3u);
  EXPECT_EQ(held_out, (std::vector<int>{0, 2, 4}));
  for (std::size_t q = 0; q < queries.size(); ++q)
    EXPECT_EQ(queries[q].symbols(), refs[static_cast<std::size_t>(held_out[q])].symbols());
}

TEST(PlaceRecognition, LeaveOneOutRanksAgainstAllTheOthers) {
  // Places on a line: a at 0 and 1, b at 5 and 3.2, single places c at 2.1 and d at 10; the
  // cost is the distance. Queries: a0, a1, b5, b3.2 (c and d are distractors only).
  const std::vector<double> x = {0.0, 1.0, 5.0, 2.1, 10.0, 3.2};
  std::vector<Fingerprint> all = {Labelled("c", "a"), Labelled("c", "a"), Labelled("c", "b"),
                                  Labelled("c", "c"), Labelled("c", "d"), Labelled("c", "b")};
  RecognitionSets sets;
  sets.protocol = kLeaveOneOut;
  SplitLeaveOneOut(all, &sets.references, &sets.queries, &sets.held_out);
  ASSERT_EQ(sets.queries.size(), 4u);
  // The ranker scores the query's own entry 0 (as a matcher would): it must not count.
  const Ranker by_distance = [&](std::size_t q) {
    QueryScores s;
    const double xq = x[static_cast<std::size_t>(sets.held_out[q])];
    for (double xr : x) s.costs.push_back(std::abs(xr - xq));
    return s;
  };
  const RecognitionResult r = EvaluateRecognition("line", sets, by_distance);
  // a0: a at 1, c at 2.1 -> rank 1. a1: a at 1, c at 1.1 -> 1. b5: b at 1.8, c at 2.9 -> 1.
  // b3.2: c at 1.1, a at 2.2, b at 1.8 -> c, b, a: rank 2.
  EXPECT_EQ(r.ranks, (std::vector<int>{1, 1, 1, 2}));
  EXPECT_EQ(r.right, 3);
  EXPECT_EQ(r.references, 6);
  EXPECT_DOUBLE_EQ(r.mean_rank, 5.0 / 4);
  // Labels: a, b, c, d; b3.2 is confused with c.
  EXPECT_EQ(r.confusion[1][2], 1);
  EXPECT_EQ(r.confusion[1][1], 1);
  EXPECT_EQ(r.confusion[0][0], 2);
}

TEST(PlaceRecognition, AHeldOutReferenceIsNotTheOnlyOneOfItsLabel) {
  // Without any other 'a', the query's label is unranked: rank R + 1 with R the labels of the
  // other references (b), not counting 'a' itself.
  const std::vector<Fingerprint> refs = {Labelled("c", "a"), Labelled("v", "b")};
  const std::vector<Fingerprint> queries = {refs[0]};
  const RecognitionResult r = EvaluateRecognition("held", refs, queries,
                                                  [](std::size_t) {
                                                    return QueryScores{{0.0, 1.0}, {}};
                                                  },
                                                  {0});
  EXPECT_EQ(r.ranks, (std::vector<int>{2}));
  EXPECT_EQ(r.right, 0);
  EXPECT_EQ(r.confusion[0][1], 1);
}

TEST(PlaceRecognition, ProtocolsAreReadFromTheLabelledFile) {
  EXPECT_THROW(ReadRecognitionSets("every-other", "x.fp", "", ""), Error);
  EXPECT_THROW(ReadRecognitionSets(kLeaveOneOut, "", "", ""), Error);
  EXPECT_THROW(ReadRecognitionSets(kLeaveOneOut, "x.fp", "", "q.fp"), Error);
  EXPECT_THROW(ReadRecognitionSets(kLeaveOneOut, "", "refs.fp", "q.fp"), Error);
  EXPECT_THROW(ReadRecognitionSets("", "", "", ""), Error);
}

TEST(PlaceRecognition, TheJsonReportNamesItsProtocol) {
  RecognitionResult r;
  r.name = "m";
  const std::string json = FormatRecognitionJson({r}, {}, kLeaveOneOut);
  EXPECT_NE(json.find("\"protocol\""), std::string::npos);
  EXPECT_NE(json.find("leave-one-out"), std::string::npos);
  EXPECT_NE(json.find("\"heading_window_deg\": null"), std::string::npos) << json;
  EXPECT_NE(FormatRecognitionJson({r}, {}, kFirstPerLabel, 15.0).find("\"heading_window_deg\": 15"),
            std::string::npos);
}

}  // namespace
}  // namespace fp
