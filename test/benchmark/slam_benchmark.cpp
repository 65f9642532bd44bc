// topo-slam's main job at scale (issue 19): one place event (TopoSlam::Process: the POMDP step,
// localization only) on maps of 1k, 10k and 100k nodes, in two regimes:
//  - slam/tracking/<nodes>: the belief has converged (the robot drives along the map, each
//    event a fresh observation of the next node, 1.5 m on);
//  - slam/global/<nodes>: a uniform belief (the first event of a global localization: a new
//    TopoSlam on the map, whose construction is not timed).
// Counters: ms_per_event (this thread's CPU time: the machine is shared), bytes_per_node (the
// resident memory a TopoSlam on the map adds — its copy of the map, fingerprints included, and
// its per-node data — over the nodes), heap_bytes_per_node (the same from the allocator's count
// of bytes in use, which reused pages do not hide), fingerprint_bytes_per_node (the map's
// fingerprints as its nodes hold them, packed), fingerprint_text_bytes_per_node (the same
// fingerprints as .fp text: issue 19 counts memory beyond it), beyond_text_bytes_per_node
// (heap_bytes_per_node − fingerprint_text_bytes_per_node), prepared_bytes_per_node (what the
// matcher holds per node: MapMatcher::PreparedBytesPerNode), construction_ms (a TopoSlam made on
// the map, its copy and the matcher's preparation: what --map-in costs after parsing), share_exact
// (the share of the map's nodes whose fingerprint the event aligned exactly:
// fingerprint_alignments()); tracking also share_unsure (events after which the robot was not sure)
// and share_searched (events that searched the whole map for its top_k: map_searches()). The map
// (fp/test/extracted_like_fingerprints.h): places of 10 similar nodes, as a robot makes them, on a
// serpentine path 1.5 m per node, each joined to the next by an edge; no laser scans, so the scan
// check (a bounded number of ICP alignments per event) is left out.
#include <benchmark/benchmark.h>

#include <malloc.h>
#include <time.h>
#include <unistd.h>

#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <vector>

#include "fp/model/fingerprint_io.h"
#include "fp/slam/pomdp.h"
#include "fp/slam/topo_slam.h"
#include "fp/test/extracted_like_fingerprints.h"

namespace {

constexpr double kNodeSpacing = 1.5;  // metres: topo-slam's travel_distance
constexpr int kRowLength = 100;       // nodes per row of the serpentine path

double ThreadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

// Bytes the allocator has handed out and not had back (glibc): unlike the resident size, not
// lowered by pages that earlier frees left for reuse.
double HeapBytesInUse() {
  const struct mallinfo2 m = mallinfo2();
  return static_cast<double>(m.uordblks + m.hblkhd);
}

double ResidentBytes() {
  std::ifstream statm("/proc/self/statm");
  double size = 0, resident = 0;
  statm >> size >> resident;
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE));
}

fp::Pose2D PathPose(int i) {
  const int row = i / kRowLength, col = i % kRowLength;
  const int x = row % 2 == 0 ? col : kRowLength - 1 - col;
  return {kNodeSpacing * x, 3.0 * kNodeSpacing * row, 0.0};
}

struct ScaleSet {
  fp::TopoMap map;
  std::vector<fp::Fingerprint> fingerprints;
  double bytes_per_node = 0.0;
  double heap_bytes_per_node = 0.0;
  double fingerprint_bytes_per_node = 0.0;
  double fingerprint_text_bytes_per_node = 0.0;
  double prepared_bytes_per_node = 0.0;
  double construction_ms = 0.0;
};

const ScaleSet& Scale(int nodes) {
  static std::map<int, std::unique_ptr<ScaleSet>> cache;
  auto& slot = cache[nodes];
  if (slot) return *slot;
  slot = std::make_unique<ScaleSet>();
  std::mt19937 rng(7 + nodes);
  slot->fingerprints = fp::test::MapLikeFingerprints(rng, nodes, true);
  for (int i = 0; i < nodes; ++i) {
    fp::MapNode n;
    n.fingerprint = fp::PackedFingerprint(slot->fingerprints[static_cast<std::size_t>(i)]);
    n.pose = PathPose(i);
    n.driven_m = kNodeSpacing * i;
    slot->map.AddNode(std::move(n));
    if (i > 0) slot->map.AddTraversal(i - 1, i, fp::RelativePose(PathPose(i - 1), PathPose(i)));
  }
  // Counted on the map's nodes, as a TopoSlam made on the map holds them: packed
  // (packed_fingerprint.h), their block and the object in place.
  double object_bytes = 0.0, text_bytes = 0.0;
  for (const fp::MapNode& n : slot->map.nodes()) {
    object_bytes += static_cast<double>(sizeof(n.fingerprint) + n.fingerprint.heap_bytes());
    text_bytes += static_cast<double>(fp::FormatFingerprint(n.fingerprint.Unpack()).size() + 1);
  }
  slot->fingerprint_bytes_per_node = object_bytes / nodes;
  {
    fp::MapMatcherOptions lean;
    lean.keep_fingerprints = false;  // as topo-slam's
    slot->prepared_bytes_per_node =
        fp::MapMatcher(slot->fingerprints, fp::CostModel(), lean).PreparedBytesPerNode();
  }
  slot->fingerprint_text_bytes_per_node = text_bytes / nodes;
  {
    const double before = ResidentBytes(), heap_before = HeapBytesInUse();
    fp::TopoSlamOptions options;
    options.mapping = false;
    const double start = ThreadCpuMs();
    const fp::TopoSlam probe(options, slot->map);
    slot->construction_ms = ThreadCpuMs() - start;
    slot->bytes_per_node = (ResidentBytes() - before) / nodes;
    slot->heap_bytes_per_node = (HeapBytesInUse() - heap_before) / nodes;
  }
  return *slot;
}

fp::PlaceEvent EventAt(const ScaleSet& s, int node, std::mt19937& rng) {
  fp::PlaceEvent e;
  e.odometry = PathPose(node);
  e.timestamp = node;
  e.fingerprint = fp::test::ObserveExtractedLike(
      rng, s.fingerprints[static_cast<std::size_t>(node)], /*rotate=*/false);
  return e;
}

void BM_Tracking(benchmark::State& state) {
  const int nodes = static_cast<int>(state.range(0));
  const ScaleSet& s = Scale(nodes);
  fp::TopoSlamOptions options;
  options.mapping = false;
  fp::TopoSlam slam(options, s.map);
  std::mt19937 rng(11);
  int node = 0;
  // Converge first: a few events along the path from node 0.
  for (; node < 5; ++node) slam.Process(EventAt(s, node, rng));
  const std::uint64_t aligned_before = slam.fingerprint_alignments();
  const std::uint64_t searches_before = slam.map_searches();
  double cpu_ms = 0.0, unsure = 0.0;
  for (auto _ : state) {
    const fp::PlaceEvent e = EventAt(s, node % nodes, rng);
    const double start = ThreadCpuMs();
    const fp::EventOutcome out = slam.Process(e);
    cpu_ms += ThreadCpuMs() - start;
    benchmark::DoNotOptimize(out);
    if (!(out.entropy < options.localization.gate.entropy_threshold)) ++unsure;
    ++node;
  }
  const double events = static_cast<double>(state.iterations());
  state.counters["ms_per_event"] = cpu_ms / events;
  state.counters["bytes_per_node"] = s.bytes_per_node;
  state.counters["heap_bytes_per_node"] = s.heap_bytes_per_node;
  state.counters["fingerprint_bytes_per_node"] = s.fingerprint_bytes_per_node;
  state.counters["fingerprint_text_bytes_per_node"] = s.fingerprint_text_bytes_per_node;
  state.counters["beyond_text_bytes_per_node"] =
      s.heap_bytes_per_node - s.fingerprint_text_bytes_per_node;
  state.counters["prepared_bytes_per_node"] = s.prepared_bytes_per_node;
  state.counters["construction_ms"] = s.construction_ms;
  state.counters["share_exact"] =
      static_cast<double>(slam.fingerprint_alignments() - aligned_before) / (events * nodes);
  // Events after which the robot was not sure, and events that searched the whole map for its
  // top_k (not sure at the previous event, and much of the belief pooled).
  state.counters["share_unsure"] = unsure / events;
  state.counters["share_searched"] =
      static_cast<double>(slam.map_searches() - searches_before) / events;
}

void BM_Global(benchmark::State& state) {
  const int nodes = static_cast<int>(state.range(0));
  const ScaleSet& s = Scale(nodes);
  fp::TopoSlamOptions options;
  options.mapping = false;
  std::mt19937 rng(13);
  double cpu_ms = 0.0, aligned = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    auto slam = std::make_unique<fp::TopoSlam>(options, s.map);
    const fp::PlaceEvent e = EventAt(s, static_cast<int>(rng() % nodes), rng);
    state.ResumeTiming();
    const double start = ThreadCpuMs();
    benchmark::DoNotOptimize(slam->Process(e));
    cpu_ms += ThreadCpuMs() - start;
    aligned += static_cast<double>(slam->fingerprint_alignments());
    state.PauseTiming();
    slam.reset();
    state.ResumeTiming();
  }
  const double events = static_cast<double>(state.iterations());
  state.counters["ms_per_event"] = cpu_ms / events;
  state.counters["bytes_per_node"] = s.bytes_per_node;
  state.counters["heap_bytes_per_node"] = s.heap_bytes_per_node;
  state.counters["fingerprint_bytes_per_node"] = s.fingerprint_bytes_per_node;
  state.counters["fingerprint_text_bytes_per_node"] = s.fingerprint_text_bytes_per_node;
  state.counters["beyond_text_bytes_per_node"] =
      s.heap_bytes_per_node - s.fingerprint_text_bytes_per_node;
  state.counters["prepared_bytes_per_node"] = s.prepared_bytes_per_node;
  state.counters["construction_ms"] = s.construction_ms;
  state.counters["share_exact"] = aligned / (events * nodes);
}

// The prediction step alone once the map's poses compare with the odometry (a map of this
// session, or a loaded one after the first anchor, topo_slam.h): the belief on a few nodes, each
// of which may move near the nodes within near_move_max_sigma's reach (pomdp.h), found through
// the node grid topo-slam keeps. The tracking rows do not reach this case (their map is of
// another session and has no scans to anchor on).
void BM_PredictComparable(benchmark::State& state) {
  const int nodes = static_cast<int>(state.range(0));
  const ScaleSet& s = Scale(nodes);
  constexpr int kTracked = 8;  // nodes above belief_floor along the path: a tracking belief
  std::vector<double> belief(static_cast<std::size_t>(nodes), 0.0);
  for (int i = 0; i < kTracked; ++i)
    belief[static_cast<std::size_t>(nodes / 2 + i)] = 1.0 / kTracked;
  const fp::Pose2D from = PathPose(nodes / 2), to = PathPose(nodes / 2 + 1);
  fp::Drive d;
  d.distance = kNodeSpacing;
  d.has_displacement = d.has_start = true;
  d.dx = to.x - from.x;
  d.dy = to.y - from.y;
  d.start_x = from.x;
  d.start_y = from.y;
  const fp::MotionModelOptions options;
  fp::NodeGrid grid;  // as topo-slam keeps one
  grid.Reset(s.map, 0);
  double cpu_ms = 0.0, reached = 0.0;
  for (auto _ : state) {
    const double start = ThreadCpuMs();
    const fp::BeliefPrediction p = fp::PredictBelief(s.map, belief, d, 0, options, 0.0, &grid);
    cpu_ms += ThreadCpuMs() - start;
    reached += static_cast<double>(p.reached.size());
    benchmark::DoNotOptimize(p);
  }
  const double events = static_cast<double>(state.iterations());
  state.counters["ms_per_event"] = cpu_ms / events;
  // The share of the map the tracked nodes' moves reach (near moves of any weight).
  state.counters["share_reached"] = reached / (events * nodes);
}

BENCHMARK(BM_Tracking)
    ->Name("slam/tracking")
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Global)
    ->Name("slam/global")
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PredictComparable)
    ->Name("slam/predict_comparable")
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond);

}  // namespace
