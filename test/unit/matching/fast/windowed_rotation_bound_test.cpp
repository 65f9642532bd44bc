// The windowed rotation bound only rejects what is provably above the limit: whenever the
// reference's exact cost is <= limit, Above(limit) must be false, on both kernels.
#include "fp/matching/fast/windowed_rotation_bound.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "fp/matching/global_alignment.h"
#include "fp/test/random_fingerprints.h"

namespace fp {
namespace {

// Up to max_len features from `pool`, u mostly at the model's clamps (0.99, 0.6).
Fingerprint Random(std::mt19937& rng, int max_len, const std::string& pool) {
  return test::RandomFingerprint(rng, {0, max_len, pool, test::MostlyClampedU()});
}

TEST(WindowedRotationBound, NeverRejectsACostWithinTheLimit) {
  std::mt19937 rng(41);
  std::string all;
  for (int i = 0; i < kSymbolCount; ++i) all.push_back(SymbolAt(i));
  const std::string realistic = "nnnnnnnnnvvvveeccfbBBCK";
  CostOptions big;
  big.cross_modality_cost = 3.0;  // T/2 > occlusion: the other end of each u band
  int rejected = 0;
  for (const CostModel& costs : {CostModel(), CostModel(big)}) {
    for (bool u : {true, false}) {
      for (ScreenKernel kernel :
           {ScreenKernel::kAuto, ScreenKernel::kAvx2, ScreenKernel::kPortable}) {
        const AllRotationAlignment engine(costs, {u, kernel});
        const GlobalAlignment reference(costs, u);
        const WindowedRotationBound bound(costs, u, engine.uses_avx2(), 80, 0.0, 1.0);
        for (int t = 0; t < 150; ++t) {
          const std::string& pool = t % 2 ? realistic : all;
          const Fingerprint r = Random(rng, 80, pool);
          Fingerprint q = Random(rng, 80, pool);
          if (t % 3 == 0 && !r.empty()) {  // a rotated copy: a low cost to keep
            q = r;
            std::rotate(q.features.begin(), q.features.begin() + rng() % r.size(),
                        q.features.end());
          }
          const PreparedReference pr = engine.PrepareReference(r);
          const WindowedQuery wq = bound.Prepare(engine.PrepareQuery(q));
          const double exact = reference.Cost(r, q);
          for (double limit : {exact, exact * 1.05, exact * 0.8, exact * 0.5}) {
            const bool above = bound.Above(pr, bound.RowIndex(pr), wq, limit);
            if (exact <= limit) {
              ASSERT_FALSE(above) << r.symbols() << " / " << q.symbols() << " " << limit;
            }
            rejected += above;
          }
        }
      }
    }
  }
  EXPECT_GT(rejected, 0);  // and it does reject something
}

TEST(WindowedRotationBound, PairedPassGivesEachReferencesOwnVerdict) {
  // AbovePair (two references per SIMD pass with AVX-512, lengths differing) must say what
  // Above says for each, whatever the kernel.
  std::mt19937 rng(43);
  const std::string realistic = "nnnnnnnnnvvvveeccfbBBCK";
  int compared = 0, rejected = 0;
  for (bool u : {true, false}) {
    for (ScreenKernel kernel : {ScreenKernel::kAuto, ScreenKernel::kPortable}) {
      const CostModel costs;
      const AllRotationAlignment engine(costs, {u, kernel});
      const WindowedRotationBound bound(costs, u, engine.uses_avx2(), 80, 0.0, 1.0,
                                        engine.uses_avx512());
      for (int t = 0; t < 300; ++t) {
        const Fingerprint a = Random(rng, 80, realistic);
        const Fingerprint b = Random(rng, 80, realistic);
        const Fingerprint q = Random(rng, 80, realistic);
        const PreparedReference pa = engine.PrepareReference(a);
        const PreparedReference pb = engine.PrepareReference(b);
        const WindowedQuery wq = bound.Prepare(engine.PrepareQuery(q));
        const auto ra = bound.RowIndex(pa);
        const auto rb = bound.RowIndex(pb);
        const double exact_a = GlobalAlignment(costs, u).Cost(a, q);
        for (double limit : {exact_a, exact_a * 0.7, exact_a * 0.4}) {
          const std::array<bool, 2> both = bound.AbovePair(pa, ra, pb, rb, wq, limit);
          ASSERT_EQ(both[0], bound.Above(pa, ra, wq, limit)) << a.symbols() << " / " << q.symbols();
          ASSERT_EQ(both[1], bound.Above(pb, rb, wq, limit)) << b.symbols() << " / " << q.symbols();
          ++compared;
          rejected += both[0] + both[1];
        }
      }
    }
  }
  EXPECT_GT(rejected, compared / 10);  // verdicts of both kinds were compared
}

// A map computes a node's rows once (MapMatcher): they must not depend on the u range or size
// the bound was built for, since the map rebuilds the bound as it grows.
TEST(WindowedRotationBound, AReferencesRowsDoNotDependOnTheRangeTheBoundWasBuiltFor) {
  std::mt19937 rng(43);
  std::uniform_real_distribution<double> wide_u(-0.5, 2.0);
  const CostModel costs;
  const AllRotationAlignment engine(costs, {true, ScreenKernel::kAuto});
  const WindowedRotationBound narrow(costs, true, engine.uses_avx2(), 40, 0.2, 1.0);
  const WindowedRotationBound wide(costs, true, engine.uses_avx2(), 400, -0.5, 2.0);
  int outside_unit_range = 0;
  for (int t = 0; t < 200; ++t) {
    Fingerprint f = Random(rng, 40, "nnnvvecbfBCK");
    for (Feature& x : f.features) {
      if (t % 2) x.u = wide_u(rng);
      outside_unit_range += x.u < 0.0 || x.u > 1.0;
    }
    const PreparedReference p = engine.PrepareReference(f);
    const std::vector<std::uint8_t> rows = narrow.RowIndex(p);
    ASSERT_EQ(rows, wide.RowIndex(p)) << f.symbols();
    ASSERT_EQ(rows.size(), f.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      ASSERT_EQ(rows[i] / WindowedRotationBound::kBands, SymbolIndex(f.features[i].symbol));
    }
  }
  EXPECT_GT(outside_unit_range, 100);  // u beyond [0, 1] fall in the outer bands of both
}

}  // namespace
}  // namespace fp
