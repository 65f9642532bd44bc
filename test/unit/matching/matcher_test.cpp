#include "fp/matching/matcher.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "fp/matching/global_alignment.h"
#include "fp/test/noisy_copies.h"
#include "fp/test/random_fingerprints.h"

namespace fp {
namespace {

// Two robots 0.8 m apart in one room, the query turned by `turn`, seeing the same points: the
// corners (value = range from the query robot) and vertical edges of a room whose near wall is
// on one side (so that the parallax does not average out). Every feature pairs with its twin.
struct TwoSpots {
  Fingerprint reference, query;
  std::vector<AlignedPair> path;
  explicit TwoSpots(double turn, int wrong_pairs = 0) {
    // A near wall 1.2 m to the left, a far one 4 m to the right, an end wall 6 m ahead; the
    // query robot 0.8 m further along.
    std::vector<std::pair<double, double>> points;
    for (int i = -1; i <= 5; ++i) points.emplace_back(i, 1.2);
    for (int i = -2; i <= 6; i += 2) points.emplace_back(i, -4.0);
    for (int i = -3; i <= 1; i += 2) points.emplace_back(6.0, i);
    const double qx = 0.8, qy = 0.0;
    for (std::size_t k = 0; k < points.size(); ++k) {
      const auto [px, py] = points[k];
      const char symbol = k % 4 == 3 ? 'v' : 'c';
      const double range = std::hypot(px - qx, py - qy);
      reference.features.push_back(
          {symbol, WrapBearing(std::atan2(py, px)), 0.9, symbol == 'c' ? std::hypot(px, py) : 30});
      query.features.push_back({symbol, WrapBearing(std::atan2(py - qy, px - qx) - turn), 0.9,
                                symbol == 'c' ? range : 30});
    }
    for (int i = 0; i < static_cast<int>(query.size()); ++i) path.push_back({i, i});
    // Wrong pairs (a changed room): a feature paired with one 40° off.
    for (int i = 0; i < wrong_pairs; ++i) {
      reference.features.push_back({'v', WrapBearing(1.0 + i), 0.9, 30});
      query.features.push_back({'v', WrapBearing(1.0 + i - turn + 0.7), 0.9, 30});
      path.push_back({static_cast<int>(reference.size()) - 1, static_cast<int>(query.size()) - 1});
    }
  }
};

// The circular mean of the pairs' bearing differences, what HeadingFromPath gave before it
// modelled the parallax.
double CircularMean(const TwoSpots& t) {
  double s = 0, c = 0;
  for (const AlignedPair& p : t.path) {
    const double d = t.reference.features[p.reference].bearing - t.query.features[p.query].bearing;
    s += std::sin(d);
    c += std::cos(d);
  }
  return WrapBearing(std::atan2(s, c));
}

TEST(Matcher, HeadingFromPathModelsTheParallaxBetweenTwoSpots) {
  constexpr double kDeg = M_PI / 180.0;
  for (double turn : {0.0, 0.7, 2.5, -1.9}) {
    const TwoSpots t(turn);
    ASSERT_GE(t.path.size(), 10u);
    const double heading = HeadingFromPath(t.reference, t.query, t.path);
    // The mean is thrown off by the near wall; the fit of heading + parallax is not.
    EXPECT_GT(AngularDistance(CircularMean(t), turn), 2.0 * kDeg) << turn;
    EXPECT_LT(AngularDistance(heading, turn), 1.0 * kDeg) << turn;
  }
}

TEST(Matcher, HeadingFromPathResistsAFewWrongPairs) {
  // Two of 20 pairs 40° off (a changed room): the circular mean moves by ~4°, the fit by ~2°.
  constexpr double kDeg = M_PI / 180.0;
  const TwoSpots changed(0.7, 2);
  const double heading = HeadingFromPath(changed.reference, changed.query, changed.path);
  EXPECT_LT(AngularDistance(heading, 0.7), 2.5 * kDeg);
  EXPECT_LT(AngularDistance(heading, 0.7), 0.7 * AngularDistance(CircularMean(changed), 0.7));
}

TEST(Matcher, HeadingFromFewPairsIsTheirCircularMean) {
  // Below six pairs (three unknowns and a margin) the fit is not tried.
  Fingerprint r, q;
  r.features = {{'c', 0.0, 1, 2}, {'v', 1.5, 1, 30}, {'c', 3.0, 1, 2}};
  q.features = {{'c', -0.1, 1, 2}, {'v', 1.3, 1, 30}, {'c', 2.95, 1, 2}};
  const std::vector<AlignedPair> path = {{0, 0}, {1, 1}, {2, 2}};
  const double expected = std::atan2(std::sin(0.1) + std::sin(0.2) + std::sin(0.05),
                                     std::cos(0.1) + std::cos(0.2) + std::cos(0.05));
  EXPECT_NEAR(AngularDistance(HeadingFromPath(r, q, path), expected), 0.0, 1e-12);
}

TEST(Matcher, NamesRoundTrip) {
  for (MatcherKind k : AllMatcherKinds()) {
    EXPECT_EQ(ParseMatcherName(MatcherName(k)), k);
    EXPECT_EQ(MakeMatcher(k, CostOptions())->kind(), k);
  }
  EXPECT_FALSE(ParseMatcherName("levenshtein").has_value());
}

TEST(Matcher, LikelihoodIsExponentialInCost) {
  EXPECT_DOUBLE_EQ(MatchLikelihood(0.0, 2.0), 1.0);
  EXPECT_NEAR(MatchLikelihood(2.0 * std::log(2.0), 2.0), 0.5, 1e-12);
}

TEST(Matcher, RankingPutsTheSamePlaceFirstAndNormalises) {
  const std::vector<Fingerprint> refs = {FingerprintFromSymbols("cccbnnvv"),
                                         FingerprintFromSymbols("AAGGnnbv"),
                                         FingerprintFromSymbols("cAcAnnff")};
  const Fingerprint query = FingerprintFromSymbols("AGGnnbv");
  for (MatcherKind k : AllMatcherKinds()) {
    const auto m = MakeMatcher(k, CostOptions());
    const auto ranked = RankReferences(*m, refs, query, 2.0);
    ASSERT_EQ(ranked.size(), 3u);
    EXPECT_EQ(ranked[0].index, 1u) << MatcherName(k);
    double total = 0.0;
    for (std::size_t i = 0; i < ranked.size(); ++i) {
      total += ranked[i].probability;
      if (i) {
        EXPECT_LE(ranked[i - 1].match.cost, ranked[i].match.cost);
      }
    }
    EXPECT_NEAR(total, 1.0, 1e-12);
  }
}

// A low temperature: every likelihood underflows to 0, yet the probabilities, normalised in log
// space, still sum to 1 and rank as the costs do.
TEST(Matcher, ProbabilitiesAtALowTemperatureAreNotAllZero) {
  const std::vector<Fingerprint> refs = {FingerprintFromSymbols("cccbnnvv"),
                                         FingerprintFromSymbols("AAGGnnbv"),
                                         FingerprintFromSymbols("cAcAnnff")};
  const Fingerprint query = FingerprintFromSymbols("AGGnnbcv");
  const auto m = MakeMatcher(MatcherKind::kGlobalAlignmentWithUncertainty, CostOptions());
  const auto ranked = RankReferences(*m, refs, query, 0.001);
  ASSERT_EQ(ranked.size(), 3u);
  ASSERT_GT(ranked[0].match.cost, 1.0);  // exp(-cost / 0.001) is 0 in double
  EXPECT_EQ(ranked[0].likelihood, 0.0);
  double total = 0.0;
  for (const auto& r : ranked) total += r.probability;
  EXPECT_NEAR(total, 1.0, 1e-12);
  EXPECT_GT(ranked[0].probability, 0.5);
}

TEST(Matcher, EmptyFingerprints) {
  const Fingerprint empty;
  const Fingerprint three = FingerprintFromSymbols("cbv");
  for (MatcherKind k : AllMatcherKinds()) {
    const auto m = MakeMatcher(k, CostOptions());
    EXPECT_DOUBLE_EQ(m->Cost(empty, empty), 0.0);
    EXPECT_NEAR(m->Cost(three, empty), 3 * 0.6, 1e-12) << MatcherName(k);
    EXPECT_NEAR(m->Match(empty, three).cost, 3 * 0.6, 1e-12) << MatcherName(k);
  }
}

TEST(RankReferences, GlobalAlignmentUsesTheEngineWithIdenticalResults) {
  std::mt19937 rng(23);
  std::vector<Fingerprint> refs;
  for (int i = 0; i < 30; ++i) refs.push_back(test::RealisticFingerprint(rng, 0, 40, i % 2));
  for (bool u : {true, false}) {
    const GlobalAlignment ga(CostModel(), u);
    const Fingerprint q = test::NoisyCopy(rng, refs[7]);
    const std::vector<RankedReference> ranked = RankReferences(ga, refs, q, 2.0);
    ASSERT_EQ(ranked.size(), refs.size());
    for (std::size_t t = 0; t < ranked.size(); ++t) {
      const MatchResult r = ga.Match(refs[ranked[t].index], q);
      EXPECT_EQ(ranked[t].match.cost, r.cost);
      EXPECT_EQ(ranked[t].match.rotation, r.rotation);
      EXPECT_EQ(ranked[t].match.path, r.path);
      if (t) {
        EXPECT_TRUE(ranked[t - 1].match.cost < ranked[t].match.cost ||
                    (ranked[t - 1].match.cost == ranked[t].match.cost &&
                     ranked[t - 1].index < ranked[t].index));
      }
    }
  }
}

}  // namespace
}  // namespace fp
