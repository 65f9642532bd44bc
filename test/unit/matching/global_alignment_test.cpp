#include "fp/matching/global_alignment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include "fp/model/fingerprint_builder.h"
#include "fp/test/random_fingerprints.h"

namespace fp {
namespace {

double Unweighted(const CostModel& c, const Feature& a, const Feature& b) {
  return c.Substitution(a.symbol, b.symbol);
}

// The paper's Figure 2: "abcd" vs "bbc", mismatch 1, occlusion 0.6 → 1.6. Our alphabet has no
// 'a' or 'd', so the same strings are spelled with hue letters and uniform costs.
TEST(GlobalAlignment, PapersFigure2CostsExactly1_6) {
  const GlobalAlignment ga(CostModel::Uniform(1.0, 0.6), false);
  const double cost =
      ga.CostAtRotation(FingerprintFromSymbols("ABCD"), FingerprintFromSymbols("BBC"), 0);
  EXPECT_NEAR(cost, 1.6, 1e-12);
}

// The paper's Figure 4: the observation "abde" is closer to the map string "abcde" whose 'c'
// is uncertain (u = 0.1) than to the same string with u(c) = 1.
TEST(GlobalAlignment, PapersFigure4UncertainFeatureCostsLess) {
  const GlobalAlignment ga(CostModel::Uniform(1.0, 0.6), true);
  Fingerprint string1 = FingerprintFromSymbols("ABCDE");
  string1.features[2].u = 0.1;
  const Fingerprint string2 = FingerprintFromSymbols("ABCDE");
  const Fingerprint observed = FingerprintFromSymbols("ABDE");
  const MatchResult m1 = ga.Match(string1, observed);
  const MatchResult m2 = ga.Match(string2, observed);
  EXPECT_NEAR(m1.cost, 0.06, 1e-12);  // skipping 'c': 0.6 · 0.1
  EXPECT_NEAR(m2.cost, 0.6, 1e-12);   // skipping 'c': 0.6 · 1
  // Both align as [ab-de / abcde], as in the paper.
  const std::vector<AlignedPair> expected = {{0, 0}, {1, 1}, {2, -1}, {3, 2}, {4, 3}};
  EXPECT_EQ(m1.path, expected);
  EXPECT_EQ(m2.path, expected);
  // With the default τ = 1 the likelihoods exp(-cost/τ) are 94.2 % and 54.9 %; the paper
  // reports 95 % and 75 % without giving its mapping (τ = 2 would give 97.0 % and 74.1 %).
  const double p1 = MatchLikelihood(m1.cost, CostOptions().probability_temperature);
  const double p2 = MatchLikelihood(m2.cost, CostOptions().probability_temperature);
  EXPECT_GT(p1, p2);
  EXPECT_NEAR(p1, 0.942, 0.001);
  EXPECT_NEAR(p2, 0.549, 0.001);
  EXPECT_NEAR(MatchLikelihood(m1.cost, 2.0), 0.970, 0.001);
  EXPECT_NEAR(MatchLikelihood(m2.cost, 2.0), 0.741, 0.001);
}

// A robot turned by θ sees every feature at bearing − θ: the fingerprint is the original
// rotated by k positions. It must match at cost 0 with heading θ.
TEST(GlobalAlignment, RotatedFingerprintMatchesAtZeroCostWithItsHeading) {
  std::mt19937 rng(11);
  const FingerprintBuilder builder{FingerprintBuilderOptions(), UncertaintyModel()};
  const char kSymbols[] = "vABGKcbe";
  std::uniform_real_distribution<double> bearing(0, 2 * M_PI);
  std::uniform_int_distribution<int> sym(0, 7);
  for (int trial = 0; trial < 30; ++trial) {
    std::vector<Feature> fs;
    for (int i = 0; i < 12; ++i) fs.push_back({kSymbols[sym(rng)], bearing(rng), 0.8, 1.0});
    const Fingerprint original = builder.Build(fs);
    const double theta = bearing(rng);
    for (Feature& f : fs) f.bearing = WrapBearing(f.bearing - theta);
    const Fingerprint turned = builder.Build(fs);
    ASSERT_EQ(turned.size(), original.size());
    for (bool uncertainty : {false, true}) {
      const GlobalAlignment ga(CostModel(), uncertainty);
      const MatchResult r = ga.Match(original, turned);
      EXPECT_NEAR(r.cost, 0.0, 1e-12);
      EXPECT_NEAR(AngularDistance(r.heading, theta), 0.0, 1e-9);
      // The rotation is the position of the original's first feature in the turned one.
      EXPECT_EQ(turned.features[r.rotation].symbol, original.features[0].symbol);
    }
  }
}

// Up to max_len features, any symbol, u uniform (drawn after the symbol).
Fingerprint RandomFingerprint(std::mt19937& rng, int max_len) {
  test::RandomFingerprintSpec spec;
  spec.max_length = max_len;
  spec.u_before_symbol = false;
  return test::RandomFingerprint(rng, spec);
}

// Exhaustive search over every alignment of two tiny strings, written independently of the
// dynamic programme: the ground truth of "minimum cost".
double ExhaustiveCost(const Fingerprint& r, const Fingerprint& q, const CostModel& c, bool u,
                      int k) {
  const int m = static_cast<int>(r.size());
  const int n = static_cast<int>(q.size());
  const auto Q = [&](int j) -> const Feature& { return q.features[(j + k) % n]; };
  std::function<double(int, int)> rec = [&](int i, int j) -> double {
    if (i == m && j == n) return 0.0;
    double best = std::numeric_limits<double>::infinity();
    if (i < m && j < n) {
      const double s = u ? c.SubstitutionWithUncertainty(r.features[i], Q(j))
                         : Unweighted(c, r.features[i], Q(j));
      best = std::min(best, s + rec(i + 1, j + 1));
    }
    if (i < m) {
      best = std::min(
          best, (u ? c.OcclusionWithUncertainty(r.features[i]) : c.Occlusion()) + rec(i + 1, j));
    }
    if (j < n) {
      best = std::min(best, (u ? c.OcclusionWithUncertainty(Q(j)) : c.Occlusion()) + rec(i, j + 1));
    }
    return best;
  };
  return rec(0, 0);
}

TEST(GlobalAlignment, EqualsExhaustiveSearchOnTinyStrings) {
  std::mt19937 rng(5);
  const CostModel costs;
  for (int t = 0; t < 300; ++t) {
    const Fingerprint r = RandomFingerprint(rng, 5);
    const Fingerprint q = RandomFingerprint(rng, 5);
    for (bool u : {false, true}) {
      double best = std::numeric_limits<double>::infinity();
      for (int k = 0; k < std::max<int>(q.size(), 1); ++k) {
        best = std::min(best, ExhaustiveCost(r, q, costs, u, k));
      }
      EXPECT_NEAR(GlobalAlignment(costs, u).Cost(r, q), best, 1e-9);
    }
  }
}

// The cost of a returned path, recomputed from the cost model.
double PathCost(const Fingerprint& r, const Fingerprint& q, const std::vector<AlignedPair>& path,
                const CostModel& c, bool u) {
  double sum = 0.0;
  for (const AlignedPair& p : path) {
    if (p.reference >= 0 && p.query >= 0) {
      sum += u ? c.SubstitutionWithUncertainty(r.features[p.reference], q.features[p.query])
               : c.Substitution(r.features[p.reference].symbol, q.features[p.query].symbol);
    } else if (p.reference >= 0) {
      sum += u ? c.OcclusionWithUncertainty(r.features[p.reference]) : c.Occlusion();
    } else {
      sum += u ? c.OcclusionWithUncertainty(q.features[p.query]) : c.Occlusion();
    }
  }
  return sum;
}

TEST(GlobalAlignment, PathIsValidAndCostsTheResult) {
  std::mt19937 rng(9);
  const CostModel costs;
  for (int t = 0; t < 300; ++t) {
    const Fingerprint r = RandomFingerprint(rng, 30);
    const Fingerprint q = RandomFingerprint(rng, 30);
    for (bool u : {false, true}) {
      const GlobalAlignment ga(costs, u);
      const MatchResult res = ga.Match(r, q);
      EXPECT_NEAR(res.cost, ga.Cost(r, q), 1e-12);
      EXPECT_NEAR(PathCost(r, q, res.path, costs, u), res.cost, 1e-9);
      // Every feature appears exactly once, references in order, queries in rotated order.
      int next_r = 0;
      int seen_q = 0;
      for (const AlignedPair& p : res.path) {
        if (p.reference >= 0) {
          EXPECT_EQ(p.reference, next_r++);
        }
        if (p.query >= 0) {
          EXPECT_EQ(p.query, (res.rotation + seen_q) % static_cast<int>(q.size()));
          ++seen_q;
        }
      }
      EXPECT_EQ(next_r, static_cast<int>(r.size()));
      EXPECT_EQ(seen_q, static_cast<int>(q.size()));
    }
  }
}

}  // namespace
}  // namespace fp

namespace fp {
namespace {

// The textbook recursion of paper §4.1 on an explicitly rotated copy of the query, with the
// full cost matrix V: the reference the rotation-sharing code must agree with.
double TextbookCost(const Fingerprint& r, const Fingerprint& q, const CostModel& c, bool u) {
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = q.size();
  for (std::size_t k = 0; k < std::max<std::size_t>(n, 1); ++k) {
    Fingerprint s2;
    for (std::size_t j = 0; j < n; ++j) s2.features.push_back(q.features[(j + k) % n]);
    const auto gap = [&](const Feature& f) {
      return u ? c.OcclusionWithUncertainty(f) : c.Occlusion();
    };
    std::vector<std::vector<double>> V(r.size() + 1, std::vector<double>(n + 1, 0.0));
    for (std::size_t j = 1; j <= n; ++j) V[0][j] = V[0][j - 1] + gap(s2.features[j - 1]);
    for (std::size_t i = 1; i <= r.size(); ++i) V[i][0] = V[i - 1][0] + gap(r.features[i - 1]);
    for (std::size_t i = 1; i <= r.size(); ++i) {
      for (std::size_t j = 1; j <= n; ++j) {
        const Feature& a = r.features[i - 1];
        const Feature& b = s2.features[j - 1];
        const double sub =
            u ? c.SubstitutionWithUncertainty(a, b) : c.Substitution(a.symbol, b.symbol);
        V[i][j] = std::min({V[i - 1][j - 1] + sub, V[i - 1][j] + gap(a), V[i][j - 1] + gap(b)});
      }
    }
    best = std::min(best, V[r.size()][n]);
  }
  return best;
}

TEST(GlobalAlignment, EqualsTextbookRecursionOnRandomPairs) {
  std::mt19937 rng(21);
  const CostModel costs;
  for (int t = 0; t < 400; ++t) {
    const Fingerprint r = RandomFingerprint(rng, 40);
    const Fingerprint q = RandomFingerprint(rng, 40);
    for (bool u : {false, true}) {
      EXPECT_NEAR(GlobalAlignment(costs, u).Cost(r, q), TextbookCost(r, q, costs, u), 1e-9);
    }
  }
}

}  // namespace
}  // namespace fp
