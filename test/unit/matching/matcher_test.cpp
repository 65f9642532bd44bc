#include "fp/matching/matcher.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fp {
namespace {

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

}  // namespace
}  // namespace fp
