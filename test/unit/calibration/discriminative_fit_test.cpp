// The discriminative fit (fp/calibration/discriminative_fit.h) on a synthetic drive whose
// revisits lose weak edges and keep strong ones: fitting makes revisits likelier to be matched
// to their own place, keeps the held-out part no worse and every bound in its range. The
// new-place fit (fp/calibration/new_place_fit.h) on a drive that meets new places throughout.
#include "fp/calibration/discriminative_fit.h"
#include "fp/calibration/experience.h"
#include "fp/calibration/new_place_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace fp {
namespace {

// A place: 24 features, edges with gradients in [5, 80] and corners at 0.5..6 m, between
// empty space; its u as the default model gives them.
Fingerprint MakePlace(std::mt19937& rng, const UncertaintyModel& model) {
  std::uniform_real_distribution<double> gradient(5, 80), distance(0.5, 6), unit(0, 1);
  Fingerprint f;
  const char* const pattern = "vcvnevcnvvBcnvevcnvKcvnv";
  for (int i = 0; pattern[i]; ++i) {
    Feature x;
    x.symbol = pattern[i];
    x.bearing = 2 * M_PI * i / 24.0;
    // The symbols are shuffled per place so that places differ.
    if (unit(rng) < 0.5) x.symbol = "vcenBK"[rng() % 6];
    const FeatureType t = x.type();
    x.value = t == FeatureType::kVerticalEdge ? gradient(rng)
              : t == FeatureType::kHue        ? 0.5
              : t == FeatureType::kEmptySpace ? 0.3
                                              : distance(rng);
    x.u = t == FeatureType::kEmptySpace ? 0.9 : model.ForFeature(x.symbol, x.value);
    f.features.push_back(x);
  }
  return f;
}

// A revisit: weak edges (gradient < 30) are lost with probability 0.8, strong ones 0.05;
// anything may be misread with probability 0.1.
Fingerprint Revisit(std::mt19937& rng, const Fingerprint& place) {
  std::uniform_real_distribution<double> unit(0, 1);
  Fingerprint out;
  for (const Feature& x : place.features) {
    const bool weak = x.type() == FeatureType::kVerticalEdge && x.value < 30;
    if (unit(rng) < (weak ? 0.8 : 0.05)) continue;
    Feature y = x;
    if (unit(rng) < 0.1) y.symbol = "vcenBK"[rng() % 6];
    out.features.push_back(y);
  }
  return out;
}

struct Drive {
  std::vector<Fingerprint> sequence;
  std::vector<std::string> places;
};

Drive MakeDrive(int places, int laps, unsigned seed) {
  std::mt19937 rng(seed);
  const UncertaintyModel model;
  std::vector<Fingerprint> originals;
  for (int p = 0; p < places; ++p) originals.push_back(MakePlace(rng, model));
  Drive d;
  for (int lap = 0; lap < laps; ++lap) {
    for (int p = 0; p < places; ++p) {
      d.sequence.push_back(lap == 0 ? originals[p] : Revisit(rng, originals[p]));
      d.places.push_back("p" + std::to_string(p));
    }
  }
  return d;
}

TEST(DiscriminativeFit, RevisitsBecomeLikelierOwnPlacesAndBoundsStayInRange) {
  const Drive d = MakeDrive(8, 8, 4);
  const std::size_t held_out_from = d.sequence.size() * 3 / 4;
  const MatchingParameters base;
  DiscriminativeOptions o;
  o.max_iterations = 15;
  const DiscriminativeResult r =
      FitDiscriminatively(d.sequence, d.places, held_out_from, UncertaintyModel(), base, o);
  ASSERT_TRUE(r.fitted) << r.message;
  EXPECT_EQ(r.places, 8);
  EXPECT_GT(r.fit_after.mean_log_probability, r.fit_before.mean_log_probability + 0.05)
      << r.message;
  // Early stopping keeps the best held-out iteration (the start among them).
  EXPECT_GE(r.held_out_after.mean_log_probability, r.held_out_before.mean_log_probability - 1e-9);
  EXPECT_GE(r.fit_after.top1, r.fit_before.top1 - 0.05);
  // Every bound inside the values the drive holds, min < max within [0, 1], τ and costs > 0.
  const UncertaintyBounds& e = r.after.uncertainty.edge;
  EXPECT_GE(e.low_bound, 5.0);
  EXPECT_LT(e.low_bound, e.high_bound);
  EXPECT_LE(e.high_bound, 80.0);
  EXPECT_GE(e.min_u, 0.0);
  EXPECT_LT(e.min_u, e.max_u);
  EXPECT_LE(e.max_u, 1.0);
  const UncertaintyBounds& c = r.after.uncertainty.corner;
  EXPECT_GE(c.low_bound, 0.5);
  EXPECT_LE(c.high_bound, 6.0);
  EXPECT_GT(r.after.costs.probability_temperature, 0.0);
  EXPECT_GT(r.after.costs.occlusion_cost, 0.0);
  EXPECT_NO_THROW(r.after.uncertainty.Validate());
  EXPECT_NO_THROW(r.after.costs.Validate());
  EXPECT_FALSE(r.fitted_keys.empty());
}

// fp-calibrate gives the matcher the recognition fit only when it recognises more held-out
// queries than the base: a likelier own place alone does not displace the base.
TEST(DiscriminativeFit, AFitIsKeptOnlyWhenItRecognisesMoreHeldOutQueries) {
  const auto candidate = [](const char* name, double top1, double log_p) {
    RecognitionCandidate c;
    c.name = name;
    c.held_out.queries = 40;
    c.held_out.top1 = top1;
    c.held_out.mean_log_probability = log_p;
    return c;
  };
  // The fit's objective rose (−2.0 → −1.5), but it recognises fewer, or as many.
  EXPECT_EQ(MostRecognising({candidate("base", 0.50, -2.0), candidate("fit", 0.40, -1.5)}), 0u);
  EXPECT_EQ(MostRecognising({candidate("base", 0.50, -2.0), candidate("fit", 0.50, -1.5)}), 0u);
  // One query more of 40 is enough.
  EXPECT_EQ(MostRecognising({candidate("base", 0.50, -2.0), candidate("fit", 0.525, -2.5)}), 1u);
  EXPECT_EQ(MostRecognising(
                {candidate("a", 0.5, -2.0), candidate("b", 0.6, -2.0), candidate("c", 0.55, -1.0)}),
            1u);
  EXPECT_EQ(MostRecognising({candidate("base", 0.50, -2.0)}), 0u);
}

TEST(DiscriminativeFit, ScoreIsTheProbabilityOfTheOwnPlace) {
  // Two places, each revisited by an exact copy: each query costs 0 against its own place.
  Fingerprint a = FingerprintFromSymbols("cvcv"), b = FingerprintFromSymbols("nnBn");
  const std::vector<Fingerprint> seq = {a, b, a, b};
  const std::vector<std::string> places = {"A", "B", "A", "B"};
  MatchingParameters m;
  const RecognitionScore s = ScoreRecognition(seq, places, 0, seq.size(), UncertaintyModel(), m);
  EXPECT_EQ(s.queries, 2);
  EXPECT_EQ(s.top1, 1.0);
  EXPECT_LT(s.mean_log_probability, 0.0);
  // A lower τ makes the right place more certain.
  m.costs.probability_temperature = 0.1;
  EXPECT_GT(
      ScoreRecognition(seq, places, 0, seq.size(), UncertaintyModel(), m).mean_log_probability,
      s.mean_log_probability);
}

// With the heading known, the score matches as fp-eval --heading-window does: a place that
// looks like the query turned half round no longer wins, and a query whose own place has no
// rotation within the window is wrong, left out of the mean log-probability (not −∞).
TEST(DiscriminativeFit, ScoreWithAKnownHeadingOnlyTakesRotationsWithinTheWindow) {
  Fingerprint a = FingerprintFromSymbols("cvBnec");  // the query's place, one feature misread
  Fingerprint b = FingerprintFromSymbols("neKcvB");  // the query exactly, turned by 180°
  for (Fingerprint* f : {&a, &b}) f->pose = Pose2D{0, 0, 0};
  Fingerprint q = FingerprintFromSymbols("cvBneK");
  q.pose = Pose2D{0.2, 0, 0};
  const std::vector<std::string> places = {"A", "B", "A"};
  const MatchingParameters m;
  const RecognitionScore all = ScoreRecognition({a, b, q}, places, 0, 3, UncertaintyModel(), m);
  EXPECT_EQ(all.queries, 1);
  EXPECT_EQ(all.top1, 0.0);  // B at a turn of 180° costs nothing
  const double window = 15 * M_PI / 180;
  const RecognitionScore known =
      ScoreRecognition({a, b, q}, places, 0, 3, UncertaintyModel(), m, window);
  EXPECT_EQ(known.top1, 1.0);
  EXPECT_GT(known.mean_log_probability, all.mean_log_probability);
  // Turned by 90° between the robots' poses, no rotation (every 60°) lies within 15° of it.
  q.pose->phi = M_PI / 2;
  Fingerprint unposed = a;  // no pose, no known heading: matched over all rotations, right
  unposed.pose.reset();
  const RecognitionScore none = ScoreRecognition({a, b, q, unposed}, {"A", "B", "A", "A"}, 0, 4,
                                                 UncertaintyModel(), m, window);
  EXPECT_EQ(none.queries, 2);
  EXPECT_EQ(none.top1, 0.5);
  EXPECT_TRUE(std::isfinite(none.mean_log_probability));
}

TEST(DiscriminativeFit, PlacesByPoseClusterWithinTheRadius) {
  std::vector<Fingerprint> seq(4);
  seq[0].pose = Pose2D{0, 0, 0};
  seq[1].pose = Pose2D{5, 0, 0};
  seq[2].pose = Pose2D{0.5, 0.5, 0};
  const auto places = PlacesByPose(seq, 1.0);
  EXPECT_EQ(places[0], places[2]);
  EXPECT_NE(places[0], places[1]);
  EXPECT_EQ(places[3], "");  // no pose
}

TEST(DiscriminativeFit, RecomputedUncertaintyFollowsTheModel) {
  Fingerprint f;
  f.features = {{'v', 0.0, 0.6, 10.0}, {'n', 1.0, 0.42, 0.3}, {'f', 2.0, 0.8, 5.0}};
  UncertaintyModel after;
  after.edge = {0.0, 20.0, 0.2, 0.99};
  after.corner.max_u = 0.9;  // 'f' at 5 m: its corner part 0.99 → 0.9
  const Fingerprint g = RecomputedUncertainty(f, UncertaintyModel(), after);
  EXPECT_NEAR(g.features[0].u, after.edge.Evaluate(10.0), 1e-12);
  EXPECT_EQ(g.features[1].u, 0.42);
  EXPECT_NEAR(g.features[2].u, 0.8 - 0.5 * 0.09, 1e-12);
}

// A drive that alternates a new place with a revisit of the place met two new places before:
// new places and revisits all along it, the held-out end included.
Drive MakeExploration(int places, unsigned seed) {
  std::mt19937 rng(seed);
  const UncertaintyModel model;
  std::vector<Fingerprint> originals;
  Drive d;
  for (int p = 0; p < places; ++p) {
    originals.push_back(MakePlace(rng, model));
    d.sequence.push_back(originals.back());
    d.places.push_back("p" + std::to_string(p));
    if (p < 2) continue;
    d.sequence.push_back(Revisit(rng, originals[static_cast<std::size_t>(p - 2)]));
    d.places.push_back("p" + std::to_string(p - 2));
  }
  return d;
}

TEST(NewPlaceFit, ADissimilarityAboveEveryCostIsBroughtBetweenNewPlacesAndRevisits) {
  const Drive d = MakeExploration(30, 7);
  const std::size_t held_out_from = d.sequence.size() * 3 / 4;
  NewPlaceOptions o;
  o.min_events_apart = 1;
  // τ as it is: with these places' 24 features tempered by half (the default cap of 12), the
  // fit's d = 0.26 does not raise the held-out objective here and is not kept.
  o.evidence_features = 0.0;
  // 5 per feature: far above what any two of these fingerprints cost, so the fixed likelihood
  // is nothing beside the map's: no event is taken for a new place.
  const NewPlaceFit r = FitNewPlaceLikelihood(d.sequence, d.places, held_out_from,
                                              UncertaintyModel(), MatchingParameters(), 5.0, o);
  ASSERT_TRUE(r.fitted) << r.message;
  EXPECT_EQ(r.fit_before.new_places + r.held_out_before.new_places, 29);
  EXPECT_EQ(r.fit_before.revisits + r.held_out_before.revisits, 28);
  EXPECT_EQ(r.fit_before.new_right, 0.0);
  EXPECT_EQ(r.fit_before.revisit_right, 1.0);
  EXPECT_LT(r.after, 1.0);
  EXPECT_GT(r.after, 0.0);
  EXPECT_GT(r.held_out_after.mean_log_probability, r.held_out_before.mean_log_probability);
  // Before, every event is taken for a revisit (the fixed likelihood is nothing); after, the new
  // places are told new, some revisits with them.
  EXPECT_GT(r.fit_after.new_right, 0.9);
  EXPECT_GT(r.fit_after.new_right + r.fit_after.revisit_right,
            r.fit_before.new_right + r.fit_before.revisit_right + 0.25);
}

TEST(NewPlaceFit, TempersAnEventOfManyFeaturesAsTopoSlamDoes) {
  // Every event has 24 features (revisits are copies): a cap of 6 features' worth is τ × 4.
  std::mt19937 rng(5);
  Drive d;
  for (int p = 0; p < 12; ++p) {
    d.sequence.push_back(MakePlace(rng, UncertaintyModel()));
    d.places.push_back("p" + std::to_string(p));
    if (p < 2) continue;
    d.sequence.push_back(d.sequence[d.sequence.size() - 3]);
    d.places.push_back(d.places[d.places.size() - 3]);
  }
  NewPlaceOptions capped;
  capped.min_events_apart = 1;
  capped.evidence_features = 6.0;
  NewPlaceOptions uncapped = capped;
  uncapped.evidence_features = 0.0;
  MatchingParameters hot;
  hot.costs.probability_temperature = 4.0;
  const std::size_t held_out_from = d.sequence.size() * 3 / 4;
  const NewPlaceFit a = FitNewPlaceLikelihood(
      d.sequence, d.places, held_out_from, UncertaintyModel(), MatchingParameters(), 0.2, capped);
  const NewPlaceFit b = FitNewPlaceLikelihood(d.sequence, d.places, held_out_from,
                                              UncertaintyModel(), hot, 0.2, uncapped);
  const NewPlaceFit c = FitNewPlaceLikelihood(
      d.sequence, d.places, held_out_from, UncertaintyModel(), MatchingParameters(), 0.2, uncapped);
  EXPECT_NEAR(a.fit_before.mean_log_probability, b.fit_before.mean_log_probability, 1e-12);
  EXPECT_NEAR(a.after, b.after, 1e-9 * b.after);
  // The premise: the temperature matters to the objective.
  EXPECT_GT(std::abs(a.fit_before.mean_log_probability - c.fit_before.mean_log_probability), 1e-3);
}

TEST(NewPlaceFit, WithoutNewPlacesInTheFittedPartTheBaseIsKept) {
  // Two places, then only revisits of them: one scored new place (the second).
  const Drive d = MakeDrive(2, 6, 3);
  NewPlaceOptions o;
  o.min_events_apart = 1;
  const NewPlaceFit r = FitNewPlaceLikelihood(d.sequence, d.places, d.sequence.size(),
                                              UncertaintyModel(), MatchingParameters(), 0.2, o);
  EXPECT_FALSE(r.fitted);
  EXPECT_EQ(r.after, 0.2);
  EXPECT_EQ(r.fit_before.new_places, 1);
  EXPECT_NE(r.message.find("kept"), std::string::npos);
}

}  // namespace
}  // namespace fp
