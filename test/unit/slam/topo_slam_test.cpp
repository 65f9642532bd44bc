#include "fp/slam/topo_slam.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>

#include "fp/common/atomic_file.h"
#include "fp/common/error.h"
#include "fp/model/fingerprint_builder.h"
#include "fp/slam/map_io.h"
#include "fp/slam/slam_evaluation.h"
#include "fp/test/hand_made_maps.h"

namespace fp {
namespace {

using test::ThreeNodeLine;

TEST(Pomdp, OneStepOnAHandMadeMapEqualsTheHandComputedBelief) {
  const TopoMap map = ThreeNodeLine();
  LocalizationOptions o;
  o.unmodelled_move_weight = 0.1;
  o.odometry_sigma = 0.5;
  o.odometry_sigma_relative = 0.0;
  o.new_place_weight = 0.2;
  // The robot was surely at node 0 and drove 2 m (distance only: no displacement).
  Drive drive;
  drive.distance = 2.0;
  const BeliefPrediction pred = PredictBelief(map, {1.0, 0.0, 0.0}, drive, 0, o);
  const double stay = std::exp(-0.5 * 16.0);   // Gaussian weight of "stayed" (z = 2 / 0.5)
  const double go = 1.0;                       // weight of the 2 m edge to node 1
  const double total = stay + go + 0.1 + 0.2;  // + an unmodelled move + a new place
  const double t00 = (stay + 0.1 / 3) / total;
  const double t01 = (go + 0.1 / 3) / total;
  const double t02 = (0.1 / 3) / total;
  const double tnew = 0.2 / total;
  EXPECT_NEAR(pred.nodes[0], t00, 1e-12);
  EXPECT_NEAR(pred.nodes[1], t01, 1e-12);
  EXPECT_NEAR(pred.nodes[2], t02, 1e-12);
  EXPECT_NEAR(pred.new_place, tnew, 1e-12);
  EXPECT_NEAR(t00 + t01 + t02 + tnew, 1.0, 1e-12);
  // Observation: costs 1.0, 0.2, 0.2 with τ = 2 (and a new place at cost 3).
  const std::vector<double> prior = {t00, t01, t02, tnew};
  const std::vector<double> ll = {-0.5, -0.1, -0.1, -1.5};
  const std::vector<double> post = UpdateBelief(prior, ll);
  const double z =
      t00 * std::exp(-0.5) + t01 * std::exp(-0.1) + t02 * std::exp(-0.1) + tnew * std::exp(-1.5);
  EXPECT_NEAR(post[0], t00 * std::exp(-0.5) / z, 1e-12);
  EXPECT_NEAR(post[1], t01 * std::exp(-0.1) / z, 1e-12);
  EXPECT_NEAR(post[2], t02 * std::exp(-0.1) / z, 1e-12);
  EXPECT_NEAR(post[3], tnew * std::exp(-1.5) / z, 1e-12);
  EXPECT_NEAR(Entropy({0.5, 0.5}), std::log(2.0), 1e-12);
  EXPECT_DOUBLE_EQ(Entropy({1.0, 0.0}), 0.0);
}

TEST(Pomdp, TheDrivesDirectionTellsTheEdgesApart) {
  TopoMap map = ThreeNodeLine();  // nodes on a line, 2 m apart
  for (int i = 0; i < 3; ++i) map.node(i).pose = {2.0 * i, 0.0, 0.0};
  LocalizationOptions o;
  o.odometry_sigma_relative = 0.0;
  Drive ahead;
  ahead.distance = 2.0;
  ahead.has_displacement = true;
  ahead.dx = 2.0;
  // From node 1, 2 m in +x: to node 2, not back to node 0 (both edges are 2 m long).
  const BeliefPrediction p = PredictBelief(map, {0.0, 1.0, 0.0}, ahead, 0, o);
  EXPECT_GT(p.nodes[2], 0.8);
  EXPECT_LT(p.nodes[0], 0.05);
  // Nodes of another session (first_same_frame_node = 3): only the distance counts.
  const BeliefPrediction q = PredictBelief(map, {0.0, 1.0, 0.0}, ahead, 3, o);
  EXPECT_NEAR(q.nodes[0], q.nodes[2], 1e-12);
}

TEST(Pomdp, UnexplainedDriveGoesToANewPlaceOrSpreadsTheBelief) {
  const TopoMap map = ThreeNodeLine();
  LocalizationOptions o;
  o.odometry_sigma_relative = 0.0;
  o.odometry_sigma = 0.01;
  Drive far;
  far.distance = 50.0;
  // Nothing explains a 50 m drive: a new place or a jump to any node, by their weights.
  const BeliefPrediction to_new = PredictBelief(map, {1.0, 0.0, 0.0}, far, 0, o);
  const double w = o.new_place_weight + o.unmodelled_move_weight;
  EXPECT_NEAR(to_new.new_place, o.new_place_weight / w, 1e-9);
  for (double p : to_new.nodes) EXPECT_NEAR(p, o.unmodelled_move_weight / w / 3, 1e-9);
  o.new_place_weight = 0.0;
  const BeliefPrediction spread = PredictBelief(map, {1.0, 0.0, 0.0}, far, 0, o);
  for (double p : spread.nodes) EXPECT_NEAR(p, 1.0 / 3, 1e-12);
}

TEST(TopoSlam, EntropyGatingBlocksMapWritesAboveAlpha) {
  for (double alpha : {0.5, 1.0}) {
    TopoMap map;
    for (int i = 0; i < 2; ++i) {
      MapNode n;
      n.fingerprint = FingerprintFromSymbols("ccvvAAbn", 0.8);
      map.AddNode(n);
    }
    TopoSlamOptions o;
    o.localization.entropy_threshold = alpha;
    o.localization.new_place_weight = 0.0;  // only the two known nodes compete
    TopoSlam slam(o, map);
    PlaceEvent e;
    e.fingerprint = FingerprintFromSymbols("ccvvAAb", 0.8);  // both nodes match equally
    const EventOutcome out = slam.Process(e);
    EXPECT_NEAR(out.entropy, std::log(2.0), 1e-9);
    EXPECT_FALSE(out.new_node);
    const bool written = alpha > std::log(2.0);
    EXPECT_EQ(out.map_written, written) << "alpha " << alpha;
    const bool changed =
        !(slam.map().node(out.best_node).fingerprint == map.node(out.best_node).fingerprint);
    EXPECT_EQ(changed, written);
  }
}

TEST(FingerprintUpdate, ReobservedAveragedUnseenDecreasedAndDeletedNewAdded) {
  Fingerprint map_fp = FingerprintFromSymbols("cvAb", 0.9);
  map_fp.features[1].u = 0.35;  // 'v': one unseen pass from deletion (min_u 0.3, step 0.1)
  Fingerprint obs = FingerprintFromSymbols("cAbG", 0.5);
  const GlobalAlignment ga(CostModel(), true);
  const MatchResult m = ga.Match(map_fp, obs);
  MapUpdateOptions o;
  FingerprintUpdateStats st;
  const Fingerprint out = UpdateFingerprint(map_fp, obs, m, o, &st);
  EXPECT_EQ(st.deleted, 1);
  EXPECT_GE(st.reobserved, 3);
  EXPECT_EQ(out.symbols().find('v'), std::string::npos);
  for (const Feature& f : out.features) {
    if (f.symbol == 'c') {
      EXPECT_DOUBLE_EQ(f.u, 0.7);  // (0.9 + 0.5) / 2
    }
  }
  EXPECT_NE(out.symbols().find('G'), std::string::npos);  // the new feature is added
}

TopoMap SampleMap() {
  TopoMap map = ThreeNodeLine();
  map.node(0).place = {PlaceType::kRoom, {{DoorState::kOpen, Direction::kFront}}};
  map.node(1).place = {
      PlaceType::kTIntersection,
      {{DoorState::kClosed, Direction::kLeft}, {DoorState::kPartlyOpenRight, Direction::kBehind}}};
  map.node(1).truth_poses = {{1.5, -2.25, 0.1}, {1.7, -2.0, 0.2}};
  map.node(1).truth_rooms = {3, -1};
  map.node(2).visits = 4;
  map.node(2).pose = {1e-9, 12.5, -3.0};
  return map;
}

TEST(MapIo, RoundTripsThroughItsFile) {
  const TopoMap map = SampleMap();
  const std::string path = ::testing::TempDir() + "topo_map_test.map";
  WriteMapFile(path, map);
  const TopoMap back = ReadMapFile(path);
  EXPECT_EQ(FormatMap(back), FormatMap(map));
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back.node(1).place, map.node(1).place);
  EXPECT_EQ(back.node(1).fingerprint, map.node(1).fingerprint);
  EXPECT_EQ(back.node(1).truth_rooms, map.node(1).truth_rooms);
  ASSERT_EQ(back.edges().size(), 2u);
  EXPECT_DOUBLE_EQ(back.edges()[1].distance, 2.0);
  std::remove(path.c_str());
}

void ExpectMapError(const std::string& content, const std::string& reason) {
  try {
    ParseMap(content, "bad.map");
    FAIL() << "no error for: " << content;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.map"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
  }
}

TEST(MapIo, CorruptOrTruncatedFilesFailClearlyAndLeaveTheFileIntact) {
  const std::string good = FormatMap(SampleMap());
  ExpectMapError(good.substr(0, good.size() / 2), "");
  ExpectMapError(good.substr(0, good.rfind("end")), "truncated");
  ExpectMapError("fp-topomap 2\nend nodes=0 edges=0\n", "version 2 is not supported");
  ExpectMapError("hello\n", "not a topological map");
  ExpectMapError("", "empty file");
  ExpectMapError("fp-topomap 1\nnode id=1 type=room doors=none visits=1 pose=0,0,0\n",
                 "node ids must be 0, 1");
  ExpectMapError("fp-topomap 1\nnode id=0 type=kitchen doors=none visits=1 pose=0,0,0\n",
                 "unknown place type");
  ExpectMapError("fp-topomap 1\nend nodes=1 edges=0\n", "counts do not match");
  ExpectMapError("fp-topomap 1\nedge from=0 to=1 odometry=0,0,0 distance=1 traversals=1\n",
                 "does not join two distinct nodes");

  // A failed read changes nothing on disk; a failed write leaves the old file as it was.
  const std::string path = ::testing::TempDir() + "topo_map_intact.map";
  WriteMapFile(path, SampleMap());
  const std::string before = ReadWholeFile(path);
  const std::string truncated = path + ".truncated";
  WriteFileAtomically(truncated, good.substr(0, good.size() - 10));
  EXPECT_THROW(ReadMapFile(truncated), Error);
  EXPECT_THROW(WriteMapFile("/nonexistent-dir/x.map", SampleMap()), Error);
  EXPECT_EQ(ReadWholeFile(path), before);
  std::remove(path.c_str());
  std::remove(truncated.c_str());
}

// A loop of places, each with its own random features; a revisit sees each place turned, with
// features missed and bearings jittered.
struct SyntheticWorld {
  std::vector<std::vector<Feature>> places;
  std::vector<Pose2D> poses;
};

SyntheticWorld MakeLoop(std::mt19937& rng, int n) {
  SyntheticWorld w;
  std::uniform_real_distribution<double> bearing(0, 2 * M_PI);
  const char kPool[] = "cccvvvbAGK";
  for (int i = 0; i < n; ++i) {
    std::vector<Feature> fs;
    for (int k = 0; k < 12; ++k) fs.push_back({kPool[rng() % 10], bearing(rng), 0.9, 1.0});
    w.places.push_back(fs);
    const double a = 2 * M_PI * i / n;
    w.poses.push_back({10 * std::cos(a), 10 * std::sin(a), a + M_PI / 2});
  }
  return w;
}

PlaceEvent Visit(const SyntheticWorld& w, int i, std::mt19937& rng, double t) {
  static const FingerprintBuilder builder{FingerprintBuilderOptions(), UncertaintyModel()};
  std::normal_distribution<double> jitter(0.0, 0.01);
  std::uniform_real_distribution<double> unit(0, 1);
  const double turn = unit(rng) * 2 * M_PI;
  std::vector<Feature> seen;
  for (Feature f : w.places[i]) {
    if (unit(rng) < 0.1) continue;
    f.bearing = WrapBearing(f.bearing - turn + jitter(rng));
    seen.push_back(f);
  }
  PlaceEvent e;
  e.timestamp = t;
  e.odometry = w.poses[i];
  e.fingerprint = builder.Build(seen);
  e.truth = TruthRecord{t, w.poses[i].x, w.poses[i].y, w.poses[i].phi, -1, i};
  return e;
}

TEST(TopoSlam, BuildsALoopThenLocalizesGloballyWithinAFewEvents) {
  std::mt19937 rng(17);
  const int n = 12;
  const SyntheticWorld w = MakeLoop(rng, n);
  TopoSlamOptions o;
  TopoSlam mapper(o);
  std::vector<EventOutcome> trace;
  // Two laps: the first makes the nodes, the second is recognised and closes the loop.
  for (int lap = 0; lap < 2; ++lap) {
    for (int i = 0; i < n; ++i) trace.push_back(mapper.Process(Visit(w, i, rng, lap * n + i)));
  }
  EXPECT_EQ(mapper.map().size(), static_cast<std::size_t>(n));
  EXPECT_GE(mapper.loop_closures(), 1);
  const auto ev = EvaluateSlam(mapper.map(), trace, 2.0, o.localization.entropy_threshold);
  ASSERT_TRUE(ev.has_value());
  EXPECT_DOUBLE_EQ(ev->node_purity, 1.0);
  EXPECT_GE(ev->accuracy, 0.95);

  // Kidnapped: localization only, from a uniform belief, starting at place 5.
  TopoSlamOptions lo = o;
  lo.mapping = false;
  TopoSlam localizer(lo, mapper.map());
  std::vector<EventOutcome> run;
  for (int k = 0; k < 8; ++k) run.push_back(localizer.Process(Visit(w, (5 + k) % n, rng, 100 + k)));
  EXPECT_EQ(localizer.map().size(), mapper.map().size());
  for (const auto& r : run) EXPECT_FALSE(r.map_written);
  const auto lev = EvaluateSlam(localizer.map(), run, 2.0, o.localization.entropy_threshold);
  ASSERT_TRUE(lev.has_value());
  ASSERT_TRUE(lev->events_to_converge.has_value());
  EXPECT_LE(*lev->events_to_converge, 3);
  EXPECT_GE(lev->accuracy, 0.85);
}

}  // namespace
}  // namespace fp
