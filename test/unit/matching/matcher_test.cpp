#include "fp/matching/matcher.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "fp/matching/global_alignment.h"
#include "fp/test/noisy_copies.h"
#include "fp/test/random_fingerprints.h"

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
