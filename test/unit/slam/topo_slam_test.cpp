#include "fp/slam/topo_slam.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "fp/model/fingerprint_builder.h"
#include "fp/report/slam_evaluation.h"

namespace fp {
namespace {

TEST(TopoSlam, EntropyGatingBlocksMapWritesAboveAlpha) {
  for (double alpha : {0.5, 1.0}) {
    TopoMap map;
    for (int i = 0; i < 2; ++i) {
      MapNode n;
      n.fingerprint = PackedFingerprint(FingerprintFromSymbols("ccvvAAbn", 0.8));
      map.AddNode(n);
    }
    TopoSlamOptions o;
    o.localization.gate.entropy_threshold = alpha;
    o.localization.motion.new_place_weight = 0.0;  // only the two known nodes compete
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

// The belief in node 0 after one event whose 28 features match node 0 better than node 1.
double BeliefInTheBetterNode(double temperature, double evidence_features) {
  TopoMap map;
  for (const char* symbols : {"ccvvAAbccvvAAbccvvAAbccvvAAb", "cvcvAbAcvcvAbAcvcvAbAcvcvAbA"}) {
    MapNode n;
    n.fingerprint = PackedFingerprint(FingerprintFromSymbols(symbols, 0.8));
    map.AddNode(n);
  }
  TopoSlamOptions o;
  o.localization.motion.new_place_weight = 0.0;  // only the two known nodes compete
  o.matching.probability_temperature = temperature;
  o.localization.observation.fingerprint_evidence_features = evidence_features;
  TopoSlam slam(o, map);
  PlaceEvent e;
  e.fingerprint = FingerprintFromSymbols("ccvvAAbccvvAAbccvvAAbccvvAAb", 0.8);
  const EventOutcome out = slam.Process(e);
  EXPECT_EQ(out.best_node, 0);
  return out.best_belief;
}

TEST(TopoSlam, ALongFingerprintCountsAsMuchEvidenceAsItsCapOfFeatures) {
  // 28 features, at most 7 features' worth: the likelihoods of a temperature 4 times as high.
  EXPECT_NEAR(BeliefInTheBetterNode(1.0, 7.0), BeliefInTheBetterNode(4.0, 0.0), 1e-12);
  // A cap of at least the fingerprint's length changes nothing.
  EXPECT_EQ(BeliefInTheBetterNode(1.0, 28.0), BeliefInTheBetterNode(1.0, 0.0));
  // The premise: the cap makes the belief less sure, not the same.
  EXPECT_LT(BeliefInTheBetterNode(1.0, 7.0), BeliefInTheBetterNode(1.0, 0.0) - 0.01);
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
  e.truth = TruthRecord{t, w.poses[i], -1, i};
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
  const auto ev = EvaluateSlam(mapper.map(), trace, 2.0, o.localization.gate.entropy_threshold);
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
  const auto lev = EvaluateSlam(localizer.map(), run, 2.0, o.localization.gate.entropy_threshold);
  ASSERT_TRUE(lev.has_value());
  ASSERT_TRUE(lev->events_to_converge.has_value());
  EXPECT_LE(*lev->events_to_converge, 3);
  EXPECT_GE(lev->accuracy, 0.85);
}

// The sparse loop (align_nodes = plausible) against the dense one on a map five times its
// new-place sample: the same decisions at every event, mapping two laps and then localizing a
// kidnapped robot from the uniform belief, with fewer alignments. The beliefs differ by up to
// 5e-3: a node not aligned counts as an average place, not as what it is.
TEST(TopoSlam, ThePlausibleLoopDecidesAsTheDenseLoopAligningFewerNodes) {
  std::mt19937 rng(23);
  const int n = 40;
  const SyntheticWorld w = MakeLoop(rng, n);
  std::vector<PlaceEvent> tour;
  for (int lap = 0; lap < 2; ++lap) {
    for (int i = 0; i < n; ++i) tour.push_back(Visit(w, i, rng, lap * n + i));
  }
  std::vector<PlaceEvent> kidnapped;
  for (int k = 0; k < 10; ++k) kidnapped.push_back(Visit(w, (17 + k) % n, rng, 200 + k));
  TopoSlamOptions dense_options, sparse_options;
  dense_options.localization.search.align_nodes = NodeAlignment::kAll;
  sparse_options.localization.search.align_nodes = NodeAlignment::kPlausible;
  for (TopoSlamOptions* o : {&dense_options, &sparse_options}) {
    o->localization.observation.new_place_sample = 8;
    o->localization.search.top_k = 4;
  }
  TopoSlam dense(dense_options), sparse(sparse_options);
  for (std::size_t i = 0; i < tour.size(); ++i) {
    const EventOutcome d = dense.Process(tour[i]);
    const EventOutcome s = sparse.Process(tour[i]);
    ASSERT_EQ(d.best_node, s.best_node) << "event " << i;
    ASSERT_EQ(d.new_node, s.new_node) << "event " << i;
    ASSERT_EQ(d.loop_closure, s.loop_closure) << "event " << i;
    EXPECT_NEAR(d.best_belief, s.best_belief, 5e-3) << "event " << i;
  }
  ASSERT_EQ(dense.map().size(), static_cast<std::size_t>(n));
  EXPECT_GE(sparse.loop_closures(), 1);
  // On so small a loop the near moves of a sure node reach most of it: fewer, not few.
  EXPECT_LT(sparse.fingerprint_alignments(), dense.fingerprint_alignments());

  dense_options.mapping = sparse_options.mapping = false;
  TopoSlam dense_localizer(dense_options, dense.map());
  TopoSlam sparse_localizer(sparse_options, sparse.map());
  int right = 0;
  for (std::size_t k = 0; k < kidnapped.size(); ++k) {
    const EventOutcome d = dense_localizer.Process(kidnapped[k]);
    const EventOutcome s = sparse_localizer.Process(kidnapped[k]);
    EXPECT_EQ(d.best_node, s.best_node) << "kidnapped event " << k;
    if (s.best_node == static_cast<int>((17 + k) % n)) ++right;
  }
  EXPECT_GE(right, 8);
  EXPECT_LT(sparse_localizer.fingerprint_alignments(), dense_localizer.fingerprint_alignments());
  // The belief still sums to 1, the pooled mass spread over the nodes.
  double total = 0.0;
  for (double p : sparse_localizer.belief()) total += p;
  EXPECT_NEAR(total, 1.0, 1e-9);
}

// Kidnapped while sure (align_nodes = plausible): the motion model reaches none of the right
// nodes, so the nodes it tracks explain the next event no better than an average place; much
// of the belief is pooled, the robot is lost, and the next event searches the whole map.
TEST(TopoSlam, ASparseLoopKidnappedWhileSureSearchesTheMapAndIsRightAgain) {
  std::mt19937 rng(31);
  const int n = 40;
  const SyntheticWorld w = MakeLoop(rng, n);
  TopoSlamOptions o;
  o.localization.observation.new_place_sample = 8;
  o.localization.search.top_k = 4;
  // Each likelihood at full strength, so that the nodes the motion model tracks after the
  // kidnapping explain the next event clearly worse than an average place (tempered, the
  // unmodelled moves alone carry it back here, without a search).
  o.localization.observation.fingerprint_evidence_features = 0.0;
  TopoSlam mapper(o);
  for (int i = 0; i < n; ++i) mapper.Process(Visit(w, i, rng, i));
  ASSERT_EQ(mapper.map().size(), static_cast<std::size_t>(n));
  o.mapping = false;
  TopoSlam localizer(o, mapper.map());
  // Sure along places 0..5 (the first event searches: nothing is tracked yet).
  for (int i = 0; i < 6; ++i) localizer.Process(Visit(w, i, rng, 100 + i));
  const EventOutcome before = localizer.Process(Visit(w, 6, rng, 106));
  EXPECT_EQ(before.best_node, 6);
  const std::uint64_t searches = localizer.map_searches();
  // Carried to place 25 with odometry that says it drove on from place 6.
  int right = 0;
  for (int k = 0; k < 6; ++k) {
    PlaceEvent e = Visit(w, 25 + k, rng, 107 + k);
    e.odometry = w.poses[static_cast<std::size_t>(7 + k)];
    if (localizer.Process(e).best_node == 25 + k) ++right;
  }
  EXPECT_GT(localizer.map_searches(), searches);
  EXPECT_GE(right, 4);  // wrong at the kidnapping itself, perhaps one more
}

// Four places with nothing in common, and a revisit of place 0 that misreads four of its ten
// features: its cost is high in absolute terms (as every cost is for a sensor that matches
// poorly), yet far lower than any other node's.
TopoMap FourPlaces() {
  TopoMap map;
  for (const char* symbols : {"ccvvAAbnGK", "KKKKGGGGff", "ffffbbbbnn", "GKGKGKGKGK"}) {
    MapNode n;
    n.fingerprint = PackedFingerprint(FingerprintFromSymbols(symbols, 0.8));
    map.AddNode(n);
  }
  return map;
}

EventOutcome PoorRevisit(NewPlaceLikelihood likelihood, double prior_count) {
  TopoSlamOptions o;
  o.localization.observation.new_place_likelihood = likelihood;
  o.localization.observation.new_place_prior_count = prior_count;
  // A new place as likely as a match of 0.1 per feature: every cost of this map is far above.
  o.map_update.new_node_dissimilarity = 0.1;
  TopoSlam slam(o, FourPlaces());
  PlaceEvent e;
  e.fingerprint = FingerprintFromSymbols("ccvvnnbnff", 0.8);
  return slam.Process(e);
}

TEST(TopoSlam, TheMapAverageNewPlaceLikelihoodRecognisesAPoorlyMatchingRevisit) {
  // Measured against the map's own nodes alone (no prior places: four nodes outweigh none),
  // place 0 stands out: recognised.
  const EventOutcome average = PoorRevisit(NewPlaceLikelihood::kMapAverage, 0.0);
  EXPECT_FALSE(average.new_node);
  EXPECT_EQ(average.best_node, 0);
  EXPECT_LT(average.new_place_belief, average.best_belief);
  // The premise: the revisit costs well above the fixed new place's 0.1 per feature (1 here),
  // by more than the log prior odds of node 0 against a new place (ln 2.75 from a uniform
  // belief over four nodes, staying weighing 1, new place and unmodelled move 0.1 each).
  EXPECT_GT(average.best_cost, 1.0 + 2.0);
  // Measured against a fixed dissimilarity, it is a new place.
  const EventOutcome fixed = PoorRevisit(NewPlaceLikelihood::kFixed, 0.0);
  EXPECT_TRUE(fixed.new_node);
  EXPECT_GT(fixed.new_place_belief, 0.5);
  // Many prior places at the fixed likelihood outweigh the map's four nodes: as fixed.
  EXPECT_TRUE(PoorRevisit(NewPlaceLikelihood::kMapAverage, 1e6).new_node);
}

}  // namespace
}  // namespace fp
