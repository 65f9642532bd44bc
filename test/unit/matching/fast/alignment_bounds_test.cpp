// The alignment's lower bounds (length, symbol histogram) never exceed the exact cost.
#include "fp/matching/fast/alignment_bounds.h"

#include <gtest/gtest.h>

#include <random>

#include "fp/matching/global_alignment.h"
#include "fp/test/noisy_copies.h"
#include "fp/test/random_fingerprints.h"

namespace fp {
namespace {

TEST(AlignmentBounds, NeverAboveTheExactCost) {
  std::mt19937 rng(4);
  for (bool u : {true, false}) {
    for (const CostModel& c : {CostModel(), CostModel::Uniform(1.0, 0.6)}) {
      const GlobalAlignment ga(c, u);
      const AlignmentLowerBound lb(c);
      for (int t = 0; t < 2000; ++t) {
        const Fingerprint r = test::RealisticFingerprint(rng, 0, 40, t % 2);
        const Fingerprint q =
            t % 3 ? test::RealisticFingerprint(rng, 0, 40, t % 2) : test::NoisyCopy(rng, r);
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

}  // namespace
}  // namespace fp
