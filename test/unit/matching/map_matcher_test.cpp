// MapMatcher and its bounds: pruned top-k == unpruned top-k == the reference ranking, on both
// kernels; the bounds never exceed the exact cost; RankReferences unchanged by the engine.
#include "fp/matching/map_matcher.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>

#include "fp/matching/fast/alignment_bounds.h"
#include "fp/matching/global_alignment.h"
#include "fp/test/noisy_copies.h"
#include "fp/test/random_fingerprints.h"

namespace fp {
namespace {

// Realistic symbols; coarse u is the model's floor or ceiling, fine u uniform.
Fingerprint Random(std::mt19937& rng, int min_len, int max_len, bool coarse_u) {
  return test::RandomFingerprint(rng, {min_len, max_len, test::kRealisticSymbols,
                                       coarse_u ? test::FloorOrCeilingU() : test::UniformU()});
}

// A perturbed, rotated copy (an observation of the place).
Fingerprint Observe(std::mt19937& rng, const Fingerprint& f) {
  return test::NoisyCopy(rng, f);
}

// The reference ranking: every node through GlobalAlignment, sorted by (cost, index).
std::vector<MapMatch> ReferenceTopK(const GlobalAlignment& ga, const std::vector<Fingerprint>& map,
                                    const Fingerprint& q, std::size_t k) {
  std::vector<MapMatch> all;
  for (std::size_t i = 0; i < map.size(); ++i) {
    const MatchResult r = ga.Match(map[i], q);
    all.push_back({i, r.cost, r.rotation});
  }
  std::sort(all.begin(), all.end(), [](const MapMatch& a, const MapMatch& b) {
    return a.cost < b.cost || (a.cost == b.cost && a.index < b.index);
  });
  all.resize(std::min(k, all.size()));
  return all;
}

TEST(AlignmentBounds, NeverAboveTheExactCost) {
  std::mt19937 rng(4);
  for (bool u : {true, false}) {
    for (const CostModel& c : {CostModel(), CostModel::Uniform(1.0, 0.6)}) {
      const GlobalAlignment ga(c, u);
      const AlignmentLowerBound lb(c);
      for (int t = 0; t < 2000; ++t) {
        const Fingerprint r = Random(rng, 0, 40, t % 2);
        const Fingerprint q = t % 3 ? Random(rng, 0, 40, t % 2) : Observe(rng, r);
        const BoundProfile pr = MakeBoundProfile(r, u);
        const BoundProfile pq = MakeBoundProfile(q, u);
        const double exact = ga.Cost(r, q);
        ASSERT_LE(lb.Length(pr, pq), exact * (1 + 1e-12)) << r.symbols() << " " << q.symbols();
        ASSERT_LE(lb.Histogram(pr, pq), exact * (1 + 1e-12)) << r.symbols() << " " << q.symbols();
        ASSERT_LE(lb.Bound(pr, pq), exact);
        PackedBoundProfiles packed;
        packed.Add(pr);
        ASSERT_LE(lb.Bound(packed, 0, pq), lb.Bound(pr, pq));
      }
    }
  }
}

TEST(MapMatcher, PrunedTopKEqualsUnprunedAndReference) {
  std::mt19937 rng(17);
  int queries = 0;
  for (bool u : {true, false}) {
    for (ScreenKernel kernel :
         {ScreenKernel::kAuto, ScreenKernel::kAvx2, ScreenKernel::kPortable}) {
      for (int map_i = 0; map_i < 6; ++map_i) {
        const bool coarse = map_i % 2;
        std::vector<Fingerprint> map;
        const int nodes = 20 + 25 * map_i;
        for (int i = 0; i < nodes; ++i) map.push_back(Random(rng, 0, 45, coarse));
        // Duplicates make exact ties between nodes: the lower index must win.
        map.push_back(map[3]);
        map.insert(map.begin() + 1, map[5]);
        const CostModel costs;
        const MapMatcher pruned(map, costs, {u, kernel, true});
        const MapMatcher unpruned(map, costs, {u, kernel, false});
        const GlobalAlignment ga(costs, u);
        for (int t = 0; t < 45; ++t, ++queries) {
          const Fingerprint q =
              t % 2 ? Observe(rng, map[rng() % map.size()]) : Random(rng, 0, 45, coarse);
          const std::size_t k = std::vector<std::size_t>{1, 3, 10, 1000}[t % 4];
          const TopKResult a = pruned.TopK(q, k);
          const TopKResult b = unpruned.TopK(q, k);
          ASSERT_EQ(a.matches, b.matches) << "query " << q.symbols();
          if (t % 6 == 0) {
            ASSERT_EQ(a.matches, ReferenceTopK(ga, map, q, k));
          }
          EXPECT_EQ(a.stats.pruned_by_bounds + a.stats.pruned_by_window +
                        a.stats.pruned_by_screening + a.stats.exact,
                    map.size());
        }
      }
    }
  }
  EXPECT_GE(queries, 1000);
}

TEST(MapMatcher, AllCostsAndPathsEqualTheReference) {
  std::mt19937 rng(5);
  std::vector<Fingerprint> map;
  for (int i = 0; i < 40; ++i) map.push_back(Random(rng, 0, 50, i % 2));
  for (bool u : {true, false}) {
    const MapMatcher mm(map, CostModel(), {u});
    const GlobalAlignment ga(CostModel(), u);
    for (int t = 0; t < 10; ++t) {
      const Fingerprint q = Observe(rng, map[t]);
      const std::vector<MapMatch> all = mm.AllCosts(q);
      ASSERT_EQ(all.size(), map.size());
      for (std::size_t i = 0; i < map.size(); ++i) {
        const MatchResult r = ga.Match(map[i], q);
        EXPECT_EQ(all[i].index, i);
        EXPECT_EQ(all[i].cost, r.cost);
        EXPECT_EQ(all[i].rotation, r.rotation);
      }
      for (const auto& [index, match] : mm.MatchTopK(q, 5)) {
        const MatchResult r = ga.Match(map[index], q);
        EXPECT_EQ(match.cost, r.cost);
        EXPECT_EQ(match.rotation, r.rotation);
        EXPECT_EQ(match.path, r.path);
        EXPECT_EQ(match.heading, r.heading);
      }
    }
  }
}

TEST(MapMatcher, EdgeCases) {
  const CostModel costs;
  const MapMatcher empty_map({}, costs);
  EXPECT_TRUE(empty_map.TopK(FingerprintFromSymbols("cv"), 10).matches.empty());
  const std::vector<Fingerprint> map = {
      Fingerprint(), FingerprintFromSymbols("c"), FingerprintFromSymbols("nnnn"),
      FingerprintFromSymbols("nnnn"), FingerprintFromSymbols("cvcv")};
  const GlobalAlignment ga(costs, true);
  const MapMatcher mm(map, costs);
  for (const Fingerprint& q : {Fingerprint(), FingerprintFromSymbols("n"),
                               FingerprintFromSymbols("nnnn"), FingerprintFromSymbols("vcvc")}) {
    for (std::size_t k : {0u, 1u, 2u, 5u, 9u}) {
      EXPECT_EQ(mm.TopK(q, k).matches, ReferenceTopK(ga, map, q, k)) << q.symbols() << " " << k;
    }
  }
}

TEST(RankReferences, GlobalAlignmentUsesTheEngineWithIdenticalResults) {
  std::mt19937 rng(23);
  std::vector<Fingerprint> refs;
  for (int i = 0; i < 30; ++i) refs.push_back(Random(rng, 0, 40, i % 2));
  for (bool u : {true, false}) {
    const GlobalAlignment ga(CostModel(), u);
    const Fingerprint q = Observe(rng, refs[7]);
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
