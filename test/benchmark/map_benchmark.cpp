// One query against a whole map (MapMatcher::TopK, exact top-10), for maps of 1k, 10k and 100k
// nodes: map/<nodes> with counters ms_per_query (thread CPU time), share_pruned (nodes never
// evaluated to their exact cost: skipped by the length/histogram bounds, rejected by the
// windowed rotation bound, or screened/abandoned above the 10th best), share_pruned_by_bounds,
// share_pruned_by_window, exact_per_query, bytes_per_node (the matcher's prepared data and
// bounds) and fingerprint_bytes_per_node (the stored Fingerprint objects).
//
// Fingerprints are drawn like extracted ones, and maps built like a robot's
// (fp/test/extracted_like_fingerprints.h). A query is a fresh observation of a random node,
// cyclically rotated (unknown heading); 16 queries, all run per iteration.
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
#include "fp/test/extracted_like_fingerprints.h"

namespace {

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
  std::vector<fp::Fingerprint> map = fp::test::MapLikeFingerprints(rng, nodes, places);
  MapSet s;
  for (int t = 0; t < 16; ++t) {
    s.queries.push_back(places ? fp::test::ObserveExtractedLike(rng, map[rng() % map.size()], true)
                               : fp::test::DrawExtractedLikeFingerprint(rng));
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
