// The all-rotation engine must equal the reference GlobalAlignment bit for bit (cost and
// rotation), with and without uncertainty, on every kernel the CPU has (AVX-512BW, AVX2,
// portable).
#include "fp/matching/all_rotation_alignment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "fp/matching/global_alignment.h"
#include "fp/test/noisy_copies.h"
#include "fp/test/random_fingerprints.h"

namespace fp {
namespace {

using test::AllSymbols;

// Up to max_len features from `pool`. Coarse u (a few levels, as the uncertainty model's clamps
// produce) makes exact ties between rotations common; fine u makes near-ties common.
Fingerprint Random(std::mt19937& rng, int max_len, const std::string& pool, bool coarse_u) {
  return test::RandomFingerprint(
      rng, {0, max_len, pool, coarse_u ? test::FewLevelsU() : test::UniformU()});
}

struct Engines {
  explicit Engines(bool u, const CostModel& c = CostModel())
      : reference(c, u),
        automatic(c, {u, ScreenKernel::kAuto}),
        avx2(c, {u, ScreenKernel::kAvx2}),
        portable(c, {u, ScreenKernel::kPortable}) {}
  GlobalAlignment reference;
  AllRotationAlignment automatic;  // AVX-512BW on CPUs that have it
  AllRotationAlignment avx2;
  AllRotationAlignment portable;
};

std::uint64_t Bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

void ExpectSame(const Engines& e, const Fingerprint& r, const Fingerprint& q) {
  const MatchResult ref = e.reference.Match(r, q);
  for (const AllRotationAlignment* engine : {&e.automatic, &e.avx2, &e.portable}) {
    const RotationMatch got = engine->Best(r, q);
    // Bit-identical, not merely close.
    ASSERT_EQ(Bits(got.cost), Bits(ref.cost))
        << got.cost << " vs " << ref.cost << ": " << r.symbols() << " / " << q.symbols()
        << " kernel=" << engine->kernel_name();
    ASSERT_EQ(got.rotation, ref.rotation) << r.symbols() << " / " << q.symbols();
  }
}

TEST(AllRotationAlignment, KernelChoiceFollowsOptionsAndCpu) {
  const AllRotationAlignment portable(CostModel(), {true, ScreenKernel::kPortable});
  EXPECT_FALSE(portable.uses_avx2());
  EXPECT_STREQ(portable.kernel_name(), "portable");
  const AllRotationAlignment avx2(CostModel(), {true, ScreenKernel::kAvx2});
  EXPECT_STREQ(avx2.kernel_name(), __builtin_cpu_supports("avx2") ? "avx2" : "portable");
  if (std::getenv("FP_KERNEL") == nullptr) {  // FP_KERNEL caps kAuto
    const bool avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw");
    EXPECT_STREQ(AllRotationAlignment(CostModel()).kernel_name(), avx512 ? "avx512bw"
                                                                  : __builtin_cpu_supports("avx2")
                                                                      ? "avx2"
                                                                      : "portable");
  }
}

TEST(AllRotationAlignment, EqualsReferenceOnRandomPairs) {
  std::mt19937 rng(8);
  const std::string realistic = "nnnnnnnnnnnnnnccccccccvvvvvvvfffeeeAABCDEGGHJKLMNPbb";
  const std::string all = AllSymbols();
  for (bool u : {true, false}) {
    const Engines e(u);
    for (int t = 0; t < 1500; ++t) {
      const bool coarse = t % 3 == 0;
      const std::string& pool = t % 2 ? realistic : all;
      const Fingerprint r = Random(rng, 80, pool, coarse);
      const Fingerprint q = Random(rng, 80, pool, coarse);
      ExpectSame(e, r, q);
    }
  }
}

TEST(AllRotationAlignment, EqualsReferenceOnNoisyCopies) {
  // A query that is a rotated, perturbed copy of the reference: one rotation stands out, and
  // the cost is small relative to the quantisation step's range.
  std::mt19937 rng(31);
  const std::string pool = "nnnnnnnnccccvvvvfeeABGKb";
  for (bool u : {true, false}) {
    const Engines e(u);
    for (int t = 0; t < 500; ++t) {
      const Fingerprint r = Random(rng, 60, pool, false);
      // Occluded, misread from the pool, u jittered by ±0.05.
      const Fingerprint q = test::NoisyCopy(rng, r, {pool, 0.1});
      ExpectSame(e, r, q);
    }
  }
}

TEST(AllRotationAlignment, EdgeCases) {
  for (bool u : {true, false}) {
    const Engines e(u);
    const Fingerprint empty;
    const Fingerprint one = FingerprintFromSymbols("c", 0.7);
    const Fingerprint five = FingerprintFromSymbols("nnvcA", 0.8);
    for (const Fingerprint* a : {&empty, &one, &five}) {
      for (const Fingerprint* b : {&empty, &one, &five}) ExpectSame(e, *a, *b);
    }
    // All-identical symbols: every rotation ties; the lowest must win.
    ExpectSame(e, FingerprintFromSymbols(std::string(40, 'n'), 0.9),
               FingerprintFromSymbols(std::string(33, 'n'), 0.9));
    ExpectSame(e, FingerprintFromSymbols(std::string(50, 'c')),
               FingerprintFromSymbols(std::string(50, 'v')));
    ExpectSame(e, FingerprintFromSymbols("cvcvcvcvcvcvcvcvcvcvcvcv"),
               FingerprintFromSymbols("vcvcvcvcvcvcvcvcvcvcvcvc"));
    // Zero uncertainty: every cost is 0.
    ExpectSame(e, FingerprintFromSymbols("cvnAb", 0.0), FingerprintFromSymbols("bbbb", 0.0));
    // u outside [0, 1] (not produced by the uncertainty model): u > 1 is screened, a negative
    // u takes the exact path; both equal the reference.
    ExpectSame(e, FingerprintFromSymbols("cvnAbnn", 1.7), FingerprintFromSymbols("nnbvc", 1.2));
    ExpectSame(e, FingerprintFromSymbols("cvnAbnn", -0.3), FingerprintFromSymbols("nnbvc", 0.5));
    // Long pairs beyond the benchmark's lengths.
    std::mt19937 rng(3);
    ExpectSame(e, Random(rng, 300, AllSymbols(), false), Random(rng, 300, AllSymbols(), false));
  }
}

TEST(AllRotationAlignment, OtherCostModels) {
  std::mt19937 rng(77);
  CostOptions big;
  big.occlusion_cost = 250.0;
  big.cross_modality_cost = 1000.0;
  big.same_modality_cost = 3.0;
  CostOptions zero_hue;
  zero_hue.hue_step_cost = 0.0;
  for (const CostModel& c : {CostModel(big), CostModel(zero_hue), CostModel::Uniform(1.0, 0.6)}) {
    for (bool u : {true, false}) {
      const Engines e(u, c);
      for (int t = 0; t < 200; ++t) {
        ExpectSame(e, Random(rng, 50, AllSymbols(), t % 2), Random(rng, 50, AllSymbols(), t % 2));
      }
    }
  }
}

// Features with appearances have per-feature costs (cost_model.h): the engine must still
// equal the reference bit for bit, whichever side has them, with or without uncertainty.
TEST(AllRotationAlignment, FeaturesWithAppearancesEqualTheReference) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<float> lab(-40.0f, 40.0f);
  const auto with_appearances = [&](Fingerprint f, bool all) {
    for (Feature& x : f.features) {
      if (!all && rng() % 2) continue;
      std::vector<float> values(3);
      for (float& v : values) v = lab(rng);
      x.appearance = Appearance(std::move(values));
    }
    return f;
  };
  CostOptions o;
  o.appearance_cost = 0.5;
  o.appearance_scale = 30.0;
  int differs = 0;
  for (bool u : {true, false}) {
    const Engines e(u, CostModel(o));
    for (int t = 0; t < 200; ++t) {
      // Few symbols, so that many pairs share one and the appearance term matters.
      const Fingerprint r = with_appearances(Random(rng, 40, "vvvAnn", t % 2), t % 3 == 0);
      const Fingerprint q = with_appearances(Random(rng, 40, "vvvAnn", t % 2), t % 3 == 1);
      ExpectSame(e, r, q);
      const double cost = e.reference.Cost(r, q);
      // An appearance only ever adds to a pair's cost.
      CostOptions off = o;
      off.appearance_cost = 0.0;
      const double without = GlobalAlignment(CostModel(off), u).Cost(r, q);
      EXPECT_GE(cost, without);
      differs += cost > without;
      const PreparedReference pr = e.automatic.PrepareReference(r);
      const PreparedQuery pq = e.automatic.PrepareQuery(q);
      const int k = e.reference.Match(r, q).rotation;
      EXPECT_EQ(Bits(e.automatic.ExactRotationCost(pr, pq, k)),
                Bits(e.reference.CostAtRotation(r, q, k)));
    }
  }
  EXPECT_GT(differs, 100);
}

TEST(AllRotationAlignment, WithinLimitIsExactOrProvablyAbove) {
  std::mt19937 rng(12);
  const std::string pool = "nnnnnnnnccccvvvvfeeABGKb";
  for (bool u : {true, false}) {
    const Engines e(u);
    for (int t = 0; t < 800; ++t) {
      const Fingerprint r = Random(rng, 60, pool, t % 2);
      const Fingerprint q = Random(rng, 60, pool, t % 2);
      const MatchResult ref = e.reference.Match(r, q);
      const double limits[] = {ref.cost, std::nextafter(ref.cost, -1.0), ref.cost * 0.9,
                               ref.cost * 1.1 + 0.01, 0.0};
      for (const AllRotationAlignment* engine : {&e.automatic, &e.portable}) {
        const PreparedReference pr = engine->PrepareReference(r);
        const PreparedQuery pq = engine->PrepareQuery(q);
        for (double limit : limits) {
          const auto got = engine->BestWithin(pr, pq, limit);
          if (ref.cost <= limit) {
            ASSERT_TRUE(got.has_value()) << limit;
            EXPECT_EQ(got->cost, ref.cost);
            EXPECT_EQ(got->rotation, ref.rotation);
          } else {
            EXPECT_FALSE(got.has_value()) << limit << " " << ref.cost;
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace fp
