// MapMatcher: pruned top-k == unpruned top-k == the reference ranking, on both kernels; every
// cost and path equals the reference's.
#include "fp/matching/map_matcher.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>

#include "fp/common/error.h"
#include "fp/matching/global_alignment.h"
#include "fp/test/noisy_copies.h"
#include "fp/test/random_fingerprints.h"

namespace fp {
namespace {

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
        for (int i = 0; i < nodes; ++i)
          map.push_back(test::RealisticFingerprint(rng, 0, 45, coarse));
        // Duplicates make exact ties between nodes: the lower index must win.
        map.push_back(map[3]);
        map.insert(map.begin() + 1, map[5]);
        const CostModel costs;
        const MapMatcher pruned(map, costs, {u, kernel, true});
        const MapMatcher unpruned(map, costs, {u, kernel, false});
        const GlobalAlignment ga(costs, u);
        for (int t = 0; t < 45; ++t, ++queries) {
          const Fingerprint q = t % 2 ? test::NoisyCopy(rng, map[rng() % map.size()])
                                      : test::RealisticFingerprint(rng, 0, 45, coarse);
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

// A matcher grown node by node, with nodes replaced (a map being built and updated), answers as
// one built from the final nodes and as the reference ranking; a node longer than any before
// and one whose u leaves [0, 1] rebuild its windowed bound, after which an old query is refused.
TEST(MapMatcher, NodesAddedAndReplacedInPlaceAnswerAsAFreshMatcher) {
  std::mt19937 rng(29);
  const CostModel costs;
  const GlobalAlignment ga(costs, true);
  MapMatcher grown({}, costs);
  std::vector<Fingerprint> nodes;
  for (int i = 0; i < 120; ++i) {
    Fingerprint f = test::RealisticFingerprint(rng, 0, i == 90 ? 80 : 40, i % 2);
    if (i == 100) f.features.front().u = 1.4;  // outside the bands built so far
    nodes.push_back(f);
    ASSERT_EQ(grown.Add(f), static_cast<std::size_t>(i));
    if (i % 7 == 3) {  // an update of an earlier node
      const std::size_t j = rng() % nodes.size();
      nodes[j] = test::NoisyCopy(rng, nodes[j]);
      grown.Replace(j, nodes[j]);
    }
  }
  const MapMatcher fresh(nodes, costs);
  for (int t = 0; t < 60; ++t) {
    const Fingerprint q = t % 2 ? test::NoisyCopy(rng, nodes[rng() % nodes.size()])
                                : test::RealisticFingerprint(rng, 0, 45, t % 4 == 0);
    const std::size_t k = std::vector<std::size_t>{1, 5, 16}[t % 3];
    const TopKResult a = grown.TopK(q, k);
    ASSERT_EQ(a.matches, fresh.TopK(q, k).matches) << "query " << t;
    if (t % 10 == 0) {
      ASSERT_EQ(a.matches, ReferenceTopK(ga, nodes, q, k)) << "query " << t;
    }
    const MapQuery prepared = grown.PrepareQuery(q);
    const std::size_t i = rng() % nodes.size();
    EXPECT_EQ(grown.Cost(i, prepared).cost, ga.Cost(nodes[i], q));
    // Nodes whose costs the caller knows start the top-k: the same answer, fewer evaluated.
    std::vector<MapMatch> known;
    for (int j = 0; j < 6; ++j) known.push_back(grown.Cost(rng() % nodes.size(), prepared));
    known.push_back(known.front());  // a duplicate counts once
    const TopKResult seeded = grown.TopK(prepared, k, known);
    ASSERT_EQ(seeded.matches, a.matches) << "query " << t;
    EXPECT_EQ(seeded.stats.pruned_by_bounds + seeded.stats.pruned_by_window +
                  seeded.stats.pruned_by_screening + seeded.stats.exact + seeded.stats.known,
              nodes.size());
  }
  const MapQuery old = grown.PrepareQuery(nodes[0]);
  Fingerprint longest = test::RealisticFingerprint(rng, 0, 200, false);
  grown.Add(longest);
  EXPECT_THROW(grown.TopK(old, 3), Error);
}

TEST(MapMatcher, WithoutItsOwnFingerprintCopyAnswersTheSame) {
  std::mt19937 rng(41);
  const CostModel costs;
  MapMatcherOptions lean;
  lean.keep_fingerprints = false;
  MapMatcher keeping({}, costs), without({}, costs, lean);
  std::vector<Fingerprint> nodes;
  for (int i = 0; i < 60; ++i) {
    nodes.push_back(test::RealisticFingerprint(rng, 0, 40, i % 2));
    keeping.Add(nodes.back());
    without.Add(nodes.back());
    if (i % 5 == 4) {  // an update of an earlier node
      const std::size_t j = rng() % nodes.size();
      nodes[j] = test::NoisyCopy(rng, nodes[j]);
      keeping.Replace(j, nodes[j]);
      without.Replace(j, nodes[j]);
    }
  }
  ASSERT_EQ(without.size(), nodes.size());
  for (int t = 0; t < 20; ++t) {
    const Fingerprint q = test::NoisyCopy(rng, nodes[rng() % nodes.size()]);
    ASSERT_EQ(without.TopK(q, 5).matches, keeping.TopK(q, 5).matches) << "query " << t;
    const std::size_t i = rng() % nodes.size();
    EXPECT_EQ(without.Cost(i, without.PrepareQuery(q)), keeping.Cost(i, keeping.PrepareQuery(q)));
  }
  for (std::size_t i = 0; i < nodes.size(); ++i) ASSERT_EQ(keeping.node(i), nodes[i]);
  EXPECT_EQ(keeping.MatchTopK(nodes[0], 2).size(), 2u);
  EXPECT_THROW(without.node(0), Error);
  EXPECT_THROW(without.MatchTopK(nodes[0], 2), Error);
  EXPECT_THROW(keeping.node(nodes.size()), Error);
}

TEST(MapMatcher, AllCostsAndPathsEqualTheReference) {
  std::mt19937 rng(5);
  std::vector<Fingerprint> map;
  for (int i = 0; i < 40; ++i) map.push_back(test::RealisticFingerprint(rng, 0, 50, i % 2));
  for (bool u : {true, false}) {
    const MapMatcher mm(map, CostModel(), {u});
    const GlobalAlignment ga(CostModel(), u);
    for (int t = 0; t < 10; ++t) {
      const Fingerprint q = test::NoisyCopy(rng, map[t]);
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

}  // namespace
}  // namespace fp
