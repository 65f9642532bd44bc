// One query against a whole map (MapMatcher::TopK, exact top-10), for maps of 1k, 10k and 100k
// nodes: map/<nodes> with counters ms_per_query (thread CPU time), share_pruned (nodes never
// evaluated to their exact cost: skipped by the length/histogram bounds, rejected by the
// windowed rotation bound, or screened/abandoned above the 10th best), share_pruned_by_bounds,
// share_pruned_by_window, exact_per_query, bytes_per_node (the matcher's prepared data and
// bounds) and fingerprint_bytes_per_node (the stored Fingerprint objects).
//
// Fingerprints are drawn like extracted ones (docs/design.md "Features and fingerprints"). The
// repository holds no extracted dataset yet; the distribution follows snapshots of the extraction
// work on this machine (laser-only CARMEN logs: ~20 features, 'n' 72–84 %, 'e' 13–28 %, 'c' 3–7 %;
// panoramas: ~28 features, 'v' 41 %, 'n' 39 %, hues 20 % led by 'B'/'C'), combined for a robot with
// both sensors:
//   length       normal(40, 9) clamped to [16, 64] (typical 20–60);
//   symbols      'n' 42 % (and a following 'n' with probability 0.4: runs of empty space),
//                'v' 18 %, 'e' 12 %, 'c' 8 %, 'f' 3 %, 'b' 2 % (rare), hues 15 % (led by
//                'B', 'C', 'K', 'J');
//   u            'n' 85 % at 0.99, else uniform in [0.22, 0.99] (short gaps); others 40 % at
//                the model's ceiling 0.99, 10 % at its floor 0.6, else uniform in between;
//                'b' fixed at 0.99.
// The map is built like a robot's: places of 10 consecutive nodes, each node an observation
// of the previous one (10 % of features dropped, 5 % misread, 5 % inserted, u jittered), so
// neighbouring nodes look alike as they do along a corridor. A query is a fresh observation
// of a random node, cyclically rotated (unknown heading); 16 queries, all run per iteration.
// map_random/<nodes> uses independent random nodes instead (no near-duplicates: the hardest case
// for pruning).
#include <benchmark/benchmark.h>

#include <time.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "fp/matching/map_matcher.h"

namespace {

char DrawSymbol(std::mt19937& rng) {
  static const std::string kPool = [] {
    std::string p;
    p += std::string(42, 'n') + std::string(18, 'v') + std::string(12, 'e') + std::string(8, 'c') +
         std::string(3, 'f') + std::string(2, 'b');
    p += "BBBBBCCCCKKJJAD";  // 15 % hues
    return p;
  }();
  return kPool[std::uniform_int_distribution<std::size_t>(0, kPool.size() - 1)(rng)];
}

double DrawU(std::mt19937& rng, char symbol) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  if (symbol == 'b') return 0.99;
  const double p = unit(rng);
  if (symbol == 'n') return p < 0.85 ? 0.99 : 0.22 + 0.77 * unit(rng);
  if (p < 0.4) return 0.99;
  if (p < 0.5) return 0.6;
  return 0.6 + 0.39 * unit(rng);
}

fp::Fingerprint DrawFingerprint(std::mt19937& rng) {
  std::normal_distribution<double> len(40.0, 9.0);
  const int n = std::clamp(static_cast<int>(std::lround(len(rng))), 16, 64);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  fp::Fingerprint f;
  while (static_cast<int>(f.size()) < n) {
    char s = DrawSymbol(rng);
    if (!f.empty() && f.features.back().symbol == 'n' && unit(rng) < 0.4) s = 'n';
    f.features.push_back({s, 0.0, DrawU(rng, s), 0.0});
  }
  for (std::size_t i = 0; i < f.size(); ++i) f.features[i].bearing = 2 * M_PI * i / f.size();
  return f;
}

fp::Fingerprint Observe(std::mt19937& rng, const fp::Fingerprint& f, bool rotate) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  fp::Fingerprint q;
  const std::size_t n = f.size();
  const std::size_t shift = rotate && n ? rng() % n : 0;
  for (std::size_t j = 0; j < n; ++j) {
    fp::Feature x = f.features[(j + shift) % n];
    const double p = unit(rng);
    if (p < 0.10) continue;
    if (p < 0.15) x.symbol = DrawSymbol(rng);
    x.u = std::clamp(x.u + 0.1 * (unit(rng) - 0.5), 0.22, 0.99);
    q.features.push_back(x);
    if (unit(rng) < 0.05) {
      const char s = DrawSymbol(rng);
      q.features.push_back({s, 0.0, DrawU(rng, s), 0.0});
    }
  }
  for (std::size_t i = 0; i < q.size(); ++i) q.features[i].bearing = 2 * M_PI * i / q.size();
  return q;
}

double ThreadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

struct MapSet {
  std::vector<fp::Fingerprint> queries;
  std::unique_ptr<fp::MapMatcher> matcher;
  double fingerprint_bytes = 0.0;
};

const MapSet& Map(int nodes, bool places) {
  static std::map<std::pair<int, bool>, MapSet> cache;
  auto it = cache.find({nodes, places});
  if (it != cache.end()) return it->second;
  std::mt19937 rng(99 + nodes);
  std::vector<fp::Fingerprint> map;
  while (static_cast<int>(map.size()) < nodes) {
    map.push_back(DrawFingerprint(rng));
    for (int t = 1; places && t < 10 && static_cast<int>(map.size()) < nodes; ++t) {
      map.push_back(Observe(rng, map.back(), false));
    }
  }
  MapSet s;
  for (int t = 0; t < 16; ++t) {
    s.queries.push_back(places ? Observe(rng, map[rng() % map.size()], true)
                               : DrawFingerprint(rng));
  }
  double bytes = 0.0;
  for (const fp::Fingerprint& f : map) {
    bytes += sizeof(f) + f.features.capacity() * sizeof(fp::Feature) + f.id.capacity() +
             f.label.capacity();
  }
  s.fingerprint_bytes = bytes / map.size();
  s.matcher = std::make_unique<fp::MapMatcher>(std::move(map), fp::CostModel());
  return cache.emplace(std::make_pair(nodes, places), std::move(s)).first->second;
}

// One benchmark iteration runs all 16 queries, so every repetition averages the same queries
// (their costs differ: a query's 10th-best cost decides how much is pruned).
void RunMap(benchmark::State& state, bool places) {
  const int nodes = static_cast<int>(state.range(0));
  const MapSet& s = Map(nodes, places);
  double pruned = 0.0, by_bounds = 0.0, by_window = 0.0, exact = 0.0, cpu_ms = 0.0;
  for (auto _ : state) {
    for (const fp::Fingerprint& query : s.queries) {
      const double start = ThreadCpuMs();
      const fp::TopKResult r = s.matcher->TopK(query, 10);
      cpu_ms += ThreadCpuMs() - start;
      benchmark::DoNotOptimize(r.matches.data());
      pruned += static_cast<double>(r.stats.pruned_by_bounds + r.stats.pruned_by_window +
                                    r.stats.pruned_by_screening);
      by_window += static_cast<double>(r.stats.pruned_by_window);
      by_bounds += static_cast<double>(r.stats.pruned_by_bounds);
      exact += static_cast<double>(r.stats.exact);
    }
  }
  const double queries = static_cast<double>(state.iterations() * s.queries.size());
  const double evaluated = queries * nodes;
  // This thread's CPU time (one core), not wall time: the machine is shared.
  state.counters["ms_per_query"] = cpu_ms / queries;
  state.counters["share_pruned"] = pruned / evaluated;
  state.counters["share_pruned_by_bounds"] = by_bounds / evaluated;
  state.counters["share_pruned_by_window"] = by_window / evaluated;
  state.counters["exact_per_query"] = exact / queries;
  state.counters["bytes_per_node"] = s.matcher->PreparedBytesPerNode();
  state.counters["fingerprint_bytes_per_node"] = s.fingerprint_bytes;
}

void BM_Map(benchmark::State& state) {
  RunMap(state, true);
}
void BM_MapRandom(benchmark::State& state) {
  RunMap(state, false);
}

BENCHMARK(BM_Map)->Name("map")->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MapRandom)
    ->Name("map_random")
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond);

}  // namespace
