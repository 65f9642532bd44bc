// Throughput of the three matchers on all-rotation matching of fingerprint pairs, against
// parasail's SIMD Needleman–Wunsch (int16, anti-diagonal `nw_diag_16`) run once per rotation
// on the same pairs with an integer matrix derived from the same costs — the peer baseline,
// measured in the same run. Before timing, parasail's costs are checked against ours; its
// striped variant (`nw_striped_16`) failed that check on these inputs (parasail 2.6), its
// scan and diagonal variants pass, and diagonal is the faster of the two here.
//
// Benchmarks are named pairs/<impl>/<length>: impl `fp` is our fast exact engine
// (AllRotationAlignment) with uncertainty on and the widest kernel the CPU has, `fp_avx2` the
// same capped at AVX2 (the figure for CPUs without AVX-512), `fp_plain` without uncertainty,
// `fp_reference` the reference GlobalAlignment with uncertainty on (the ground truth the engine
// equals bit for bit), `fp_rings` the same pairs as two rings (a third of the features in ring
// 1) through MakeMatcher's RingMatcher, `fp_layers` five band layers of those two rings (the
// photos' profile, five times the features), `min_energy` the baseline, `parasail` the peer.
// Counters: pairs_per_second and cell_updates_per_second (m·n cells per rotation, n rotations, the
// nominal work of all-rotation matching whatever the method), and for the engine
// rescored_per_pair (rotations re-run exactly in double after the int16 screening).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "fp/matching/all_rotation_alignment.h"
#include "fp/matching/global_alignment.h"
#include "fp/matching/min_energy.h"
#include "fp/matching/ring_matcher.h"
#include "fp/test/random_fingerprints.h"

#ifdef FP_HAVE_PARASAIL
#include <parasail.h>
#endif

namespace {

constexpr int kPairs = 64;

// Symbols drawn with frequencies like those of extracted fingerprints (mostly empty space,
// corners and edges, fewer hues, rare beacons), u uniform in [0.3, 1].
fp::Fingerprint RandomFingerprint(std::mt19937& rng, int length) {
  fp::test::RandomFingerprintSpec spec;
  spec.symbols = fp::test::kRealisticSymbols;
  spec.u = fp::test::UniformU(0.3, 1.0);
  spec.u_before_symbol = false;
  return fp::test::RandomFingerprintOfLength(rng, length, spec);
}

struct PairSet {
  std::vector<fp::Fingerprint> a, b;
};

const PairSet& Pairs(int length) {
  static std::vector<std::pair<int, PairSet>> cache;
  for (auto& [len, set] : cache) {
    if (len == length) return set;
  }
  std::mt19937 rng(1234 + length);
  PairSet s;
  for (int i = 0; i < kPairs; ++i) {
    s.a.push_back(RandomFingerprint(rng, length));
    s.b.push_back(RandomFingerprint(rng, length));
  }
  cache.emplace_back(length, std::move(s));
  return cache.back().second;
}

void SetCounters(benchmark::State& state, int length) {
  const double pairs = static_cast<double>(state.iterations());
  state.counters["pairs_per_second"] = benchmark::Counter(pairs, benchmark::Counter::kIsRate);
  state.counters["cell_updates_per_second"] =
      benchmark::Counter(pairs * length * length * length, benchmark::Counter::kIsRate);
}

void RunMatcher(benchmark::State& state, const fp::Matcher& matcher) {
  const int length = static_cast<int>(state.range(0));
  const PairSet& p = Pairs(length);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(matcher.Cost(p.a[i], p.b[i]));
    i = (i + 1) % kPairs;
  }
  SetCounters(state, length);
}

void RunEngine(benchmark::State& state, bool with_uncertainty,
               fp::ScreenKernel kernel = fp::ScreenKernel::kAuto) {
  const int length = static_cast<int>(state.range(0));
  const PairSet& p = Pairs(length);
  const fp::AllRotationAlignment engine(fp::CostModel(), {with_uncertainty, kernel});
  std::size_t i = 0;
  double rescored = 0;
  for (auto _ : state) {
    const fp::RotationMatch r = engine.Best(p.a[i], p.b[i]);
    benchmark::DoNotOptimize(r.cost);
    rescored += r.rescored;
    i = (i + 1) % kPairs;
  }
  SetCounters(state, length);
  state.counters["rescored_per_pair"] = rescored / std::max<double>(1, state.iterations());
  state.counters["avx2"] = engine.uses_avx2();
  state.counters["avx512"] = std::string(engine.kernel_name()) == "avx512bw";
}

void BM_Fp(benchmark::State& state) {
  RunEngine(state, true);
}
void BM_FpAvx2(benchmark::State& state) {
  RunEngine(state, true, fp::ScreenKernel::kAvx2);
}
void BM_FpPlain(benchmark::State& state) {
  RunEngine(state, false);
}
void BM_FpReference(benchmark::State& state) {
  RunMatcher(state, fp::GlobalAlignment(fp::CostModel(), true));
}
void BM_MinEnergy(benchmark::State& state) {
  RunMatcher(state, fp::MinimumEnergy(fp::CostOptions()));
}
// MakeMatcher's matcher (a RingMatcher) over `pairs`, which `make` builds from Pairs(length)
// once per length.
template <typename Make>
void RunRingMatcher(benchmark::State& state, std::vector<std::pair<int, PairSet>>& cache,
                    Make make) {
  const int length = static_cast<int>(state.range(0));
  const PairSet* pairs = nullptr;
  for (auto& [len, set] : cache) {
    if (len == length) pairs = &set;
  }
  if (pairs == nullptr) {
    cache.emplace_back(length, make(Pairs(length)));
    pairs = &cache.back().second;
  }
  const auto matcher =
      fp::MakeMatcher(fp::MatcherKind::kGlobalAlignmentWithUncertainty, fp::CostOptions());
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(matcher->Cost(pairs->a[i], pairs->b[i]));
    i = (i + 1) % kPairs;
  }
  SetCounters(state, length);
}

// The same pairs with every third feature in ring 1 (the camera's lower band), matched ring by
// ring by MakeMatcher's RingMatcher (ring_matcher.h: each ring through the all-rotation engine):
// the figure to set against fp (one string of the same length) in the same run.
void BM_FpRings(benchmark::State& state) {
  static std::vector<std::pair<int, PairSet>> cache;
  RunRingMatcher(state, cache, [](PairSet s) {
    for (auto* side : {&s.a, &s.b}) {
      for (fp::Fingerprint& f : *side) {
        for (std::size_t k = 2; k < f.features.size(); k += 3) f.features[k].ring = 1;
      }
    }
    return s;
  });
}

// Five band layers of those ringed pairs (apps/fp-extract/photos.ini's camera: rings 0 to 9,
// each layer the same two rings again), against fp_rings in the same run: what a pair of
// photos costs with the layers.
void BM_FpLayers(benchmark::State& state) {
  constexpr int kLayers = 5;
  static std::vector<std::pair<int, PairSet>> cache;
  RunRingMatcher(state, cache, [](PairSet s) {
    for (auto* side : {&s.a, &s.b}) {
      for (fp::Fingerprint& f : *side) {
        std::vector<fp::Feature> all;
        for (int layer = 0; layer < kLayers; ++layer) {
          for (std::size_t k = 0; k < f.features.size(); ++k) {
            fp::Feature x = f.features[k];
            x.ring = static_cast<std::uint8_t>(fp::BandRing(layer, k % 3 == 2));
            all.push_back(x);
          }
        }
        std::stable_sort(all.begin(), all.end(), [](const fp::Feature& x, const fp::Feature& y) {
          return x.bearing < y.bearing;
        });
        f.features = std::move(all);
      }
    }
    return s;
  });
}

BENCHMARK(BM_Fp)->Name("pairs/fp")->Arg(20)->Arg(50)->Arg(80);
BENCHMARK(BM_FpAvx2)->Name("pairs/fp_avx2")->Arg(20)->Arg(50)->Arg(80);
BENCHMARK(BM_FpPlain)->Name("pairs/fp_plain")->Arg(20)->Arg(50)->Arg(80);
BENCHMARK(BM_FpReference)->Name("pairs/fp_reference")->Arg(20)->Arg(50)->Arg(80);
BENCHMARK(BM_MinEnergy)->Name("pairs/min_energy")->Arg(20)->Arg(50)->Arg(80);
BENCHMARK(BM_FpRings)->Name("pairs/fp_rings")->Arg(20)->Arg(50)->Arg(80);
BENCHMARK(BM_FpLayers)->Name("pairs/fp_layers")->Arg(20)->Arg(50)->Arg(80);

#ifdef FP_HAVE_PARASAIL
// Costs are multiples of 0.1, so 10·cost is an exact integer; parasail maximises a score, so
// its matrix holds −10·cost and the gap penalty is 10·occlusion (open = extend: linear gaps).
constexpr int kScale = 10;

struct Parasail {
  parasail_matrix_t* matrix = nullptr;
  std::string alphabet;
  int gap = 0;
  Parasail() {
    const fp::CostModel costs;
    for (int i = 0; i < fp::kSymbolCount; ++i) alphabet.push_back(fp::SymbolAt(i));
    matrix = parasail_matrix_create_case_sensitive(alphabet.c_str(), 0, 0);
    for (int i = 0; i < fp::kSymbolCount; ++i) {
      for (int j = 0; j < fp::kSymbolCount; ++j) {
        parasail_matrix_set_value(
            matrix, i, j, -static_cast<int>(std::lround(kScale * costs.SubstitutionByIndex(i, j))));
      }
    }
    gap = static_cast<int>(std::lround(kScale * costs.Occlusion()));
  }
  ~Parasail() { parasail_matrix_free(matrix); }

  // Minimum cost over all rotations of b, in units of 1/kScale.
  int AllRotations(const std::string& a, const std::string& doubled_b, int n) const {
    int best = std::numeric_limits<int>::min();
    for (int k = 0; k < std::max(n, 1); ++k) {
      parasail_result_t* r = parasail_nw_diag_16(a.data(), static_cast<int>(a.size()),
                                                 doubled_b.data() + k, n, gap, gap, matrix);
      best = std::max(best, parasail_result_get_score(r));
      parasail_result_free(r);
    }
    return -best;
  }
};

const Parasail& ParasailSetup() {
  static const Parasail p;
  return p;
}

void BM_Parasail(benchmark::State& state) {
  const int length = static_cast<int>(state.range(0));
  const PairSet& p = Pairs(length);
  const Parasail& ps = ParasailSetup();
  std::vector<std::string> as, bs;
  for (int i = 0; i < kPairs; ++i) {
    as.push_back(p.a[i].symbols());
    bs.push_back(p.b[i].symbols() + p.b[i].symbols());
  }
  // The peer must compute the same thing: check its costs against ours (without uncertainty).
  const fp::GlobalAlignment plain(fp::CostModel(), false);
  for (int i = 0; i < 4; ++i) {
    const int theirs = ps.AllRotations(as[i], bs[i], length);
    const long ours = std::lround(kScale * plain.Cost(p.a[i], p.b[i]));
    if (theirs != ours) {
      state.SkipWithError(
          ("parasail cost " + std::to_string(theirs) + " != ours " + std::to_string(ours)).c_str());
      return;
    }
  }
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ps.AllRotations(as[i], bs[i], length));
    i = (i + 1) % kPairs;
  }
  SetCounters(state, length);
}
BENCHMARK(BM_Parasail)->Name("pairs/parasail")->Arg(20)->Arg(50)->Arg(80);
#endif

}  // namespace

// Records the CPU model and which screening kernel ran, so that JSON reports say it.
int main(int argc, char** argv) {
  std::string cpu = "unknown";
  if (std::FILE* f = std::fopen("/proc/cpuinfo", "r")) {
    char line[512];
    while (std::fgets(line, sizeof line, f)) {
      const std::string l(line);
      if (l.rfind("model name", 0) == 0) {
        cpu = l.substr(l.find(':') + 2);
        cpu.erase(cpu.find_last_not_of(" \n") + 1);
        break;
      }
    }
    std::fclose(f);
  }
  benchmark::AddCustomContext("cpu_model", cpu);
#if defined(__x86_64__) || defined(__i386__)
  benchmark::AddCustomContext("cpu_has_avx2", __builtin_cpu_supports("avx2") ? "yes" : "no");
  benchmark::AddCustomContext(
      "cpu_has_avx512bw",
      __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") ? "yes" : "no");
#endif
  benchmark::AddCustomContext("fp_kernel", fp::AllRotationAlignment(fp::CostModel()).kernel_name());
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
