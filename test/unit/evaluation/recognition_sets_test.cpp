#include "fp/evaluation/recognition_sets.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "fp/common/error.h"
#include "fp/evaluation/rankers.h"
#include "fp/matching/global_alignment.h"
#include "fp/test/labelled_fingerprints.h"

namespace fp {
namespace {

using test::Labelled;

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

}  // namespace
}  // namespace fp
