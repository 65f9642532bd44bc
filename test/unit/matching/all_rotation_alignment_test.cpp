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

namespace fp {
namespace {

Fingerprint Random(std::mt19937& rng, int max_len, const std::string& pool, bool coarse_u) {
  std::uniform_int_distribution<int> len(0, max_len);
  std::uniform_int_distribution<std::size_t> pick(0, pool.size() - 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> level(0, 3);
  Fingerprint f;
  const int n = len(rng);
  for (int i = 0; i < n; ++i) {
    // Coarse u (a few levels, as the uncertainty model's clamps produce) makes exact ties
    // between rotations common; fine u makes near-ties common.
    const double u = coarse_u ? 0.6 + 0.13 * level(rng) : unit(rng);
    f.features.push_back({pool[pick(rng)], 2 * M_PI * i / std::max(n, 1), u, 0});
  }
  return f;
}

std::string AllSymbols() {
  std::string s;
  for (int i = 0; i < kSymbolCount; ++i) s.push_back(SymbolAt(i));
  return s;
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
  std::uniform_int_distribution<std::size_t> pick(0, pool.size() - 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (bool u : {true, false}) {
    const Engines e(u);
    for (int t = 0; t < 500; ++t) {
      const Fingerprint r = Random(rng, 60, pool, false);
      Fingerprint q;
      const int n = static_cast<int>(r.size());
      const int shift = n ? static_cast<int>(rng() % n) : 0;
      for (int j = 0; j < n; ++j) {
        Feature f = r.features[(j + shift) % n];
        const double p = unit(rng);
        if (p < 0.1) continue;                    // occluded
        if (p < 0.2) f.symbol = pool[pick(rng)];  // misread
        f.u = std::min(1.0, std::max(0.0, f.u + 0.1 * (unit(rng) - 0.5)));
        q.features.push_back(f);
      }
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
