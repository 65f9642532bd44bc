#include "fp/matching/heading_window.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "fp/common/error.h"
#include "fp/matching/global_alignment.h"
#include "fp/matching/min_energy.h"
#include "fp/model/fingerprint_builder.h"

namespace fp {
namespace {

constexpr double kDeg = M_PI / 180.0;

// A place of 12 random features and the same place seen by a robot turned by `turn`.
struct TurnedPair {
  Fingerprint reference, query;
};

TurnedPair MakeTurnedPair(unsigned seed, double turn) {
  std::mt19937 rng(seed);
  const FingerprintBuilder builder{FingerprintBuilderOptions(), UncertaintyModel()};
  std::uniform_real_distribution<double> bearing(0, 2 * M_PI);
  const char kSymbols[] = "vABcb";
  std::vector<Feature> fs;
  for (int i = 0; i < 12; ++i) fs.push_back({kSymbols[rng() % 5], bearing(rng), 0.9, 1.0});
  TurnedPair p;
  p.reference = builder.Build(fs);
  for (Feature& f : fs) f.bearing = WrapBearing(f.bearing - turn);
  p.query = builder.Build(fs);
  return p;
}

TEST(MatchWithinHeading, OnlyTheRotationsNearTheKnownHeadingCompete) {
  const TurnedPair p = MakeTurnedPair(7, 90 * kDeg);
  for (MatcherKind kind : AllMatcherKinds()) {
    const auto matcher = MakeMatcher(kind, CostOptions());
    const MatchResult free = matcher->Match(p.reference, p.query);
    ASSERT_NEAR(free.cost, 0.0, 1e-9) << MatcherName(kind);
    ASSERT_NEAR(AngularDistance(free.heading, 90 * kDeg), 0.0, 1e-9);
    // Told the truth: the same match.
    const MatchResult told =
        MatchWithinHeading(*matcher, p.reference, p.query, 90 * kDeg, 20 * kDeg);
    EXPECT_NEAR(told.cost, 0.0, 1e-9) << MatcherName(kind);
    EXPECT_EQ(told.rotation, free.rotation);
    // Told the robot did not turn: the best rotation that says so, at a cost.
    const MatchResult wrong = MatchWithinHeading(*matcher, p.reference, p.query, 0.0, 20 * kDeg);
    EXPECT_GT(wrong.cost, 0.5) << MatcherName(kind);
    const double read_from = p.reference.features.front().bearing -
                             p.query.features[static_cast<std::size_t>(wrong.rotation)].bearing;
    EXPECT_LE(std::min(AngularDistance(wrong.heading, 0.0), AngularDistance(read_from, 0.0)),
              20 * kDeg + 1e-12);
    // A window of π or more is no knowledge.
    const MatchResult any = MatchWithinHeading(*matcher, p.reference, p.query, 0.0, M_PI);
    EXPECT_EQ(any.cost, free.cost);
    EXPECT_EQ(any.rotation, free.rotation);
  }
}

// The near features of an office seen from another spot of it: their bearings moved by more
// than the window (parallax), so the alignment's heading says -22.5 deg, but the strings read
// from the known heading on align feature for feature and must compete.
TEST(MatchWithinHeading, TheRotationReadFromTheKnownHeadingCompetesDespiteParallax) {
  const auto at = [](const char* symbols, std::vector<double> degrees) {
    Fingerprint f;
    for (std::size_t i = 0; symbols[i] != '\0'; ++i) {
      f.features.push_back({symbols[i], degrees[i] * kDeg, 0.9, 1.0});
    }
    return f;
  };
  const Fingerprint reference = at("vABC", {0, 90, 180, 270});
  const Fingerprint query = at("vABC", {0, 120, 210, 300});
  for (MatcherKind kind : AllMatcherKinds()) {
    const auto matcher = MakeMatcher(kind, CostOptions());
    const MatchResult register_rotation = matcher->MatchAtRotation(reference, query, 0);
    ASSERT_GT(AngularDistance(register_rotation.heading, 0.0), 10 * kDeg) << MatcherName(kind);
    const MatchResult told = MatchWithinHeading(*matcher, reference, query, 0.0, 10 * kDeg);
    EXPECT_EQ(told.rotation, 0) << MatcherName(kind);
    EXPECT_EQ(told.cost, register_rotation.cost) << MatcherName(kind);
  }
  // Global alignment ignores bearings: that rotation aligns the four features at no cost.
  const GlobalAlignment ga(CostModel(), true);
  EXPECT_EQ(MatchWithinHeading(ga, reference, query, 0.0, 10 * kDeg).cost, 0.0);
}

TEST(MatchWithinHeading, NoRotationInTheWindowCostsInfinity) {
  const TurnedPair p = MakeTurnedPair(11, 90 * kDeg);
  const GlobalAlignment ga(CostModel(), true);
  // A window of 0 around a heading that no rotation's alignment gives exactly.
  const MatchResult none = MatchWithinHeading(ga, p.reference, p.query, 45.678 * kDeg, 0.0);
  EXPECT_EQ(none.cost, std::numeric_limits<double>::infinity());
  EXPECT_TRUE(none.path.empty());
}

// Global alignment costs every rotation first and traces only the cheapest until one agrees:
// the same result, bit for bit, as tracing every rotation (the definition), on pairs of
// random places seen from random headings, with windows wide and narrow.
TEST(MatchWithinHeading, CheapestFirstEqualsTracingEveryRotation) {
  const GlobalAlignment ga(CostModel(CostOptions()), true);
  for (unsigned seed = 0; seed < 40; ++seed) {
    const TurnedPair p = MakeTurnedPair(seed, (seed * 37 % 360) * kDeg);
    const TurnedPair other = MakeTurnedPair(seed + 1000, 0.0);
    for (const Fingerprint* query : {&p.query, &other.query}) {
      for (const double window : {5 * kDeg, 20 * kDeg, 60 * kDeg}) {
        const double heading = (seed * 53 % 360) * kDeg;
        const MatchResult got = MatchWithinHeading(ga, p.reference, *query, heading, window);
        MatchResult want;
        want.cost = std::numeric_limits<double>::infinity();
        for (int k = 0; k < static_cast<int>(query->size()); ++k) {
          const MatchResult m = ga.MatchAtRotation(p.reference, *query, k);
          const bool read_from_heading =
              std::abs(std::remainder(
                  p.reference.features.front().bearing - query->features[k].bearing - heading,
                  2 * M_PI)) <= window;
          const bool agrees = read_from_heading ||
                              std::abs(std::remainder(m.heading - heading, 2 * M_PI)) <= window;
          if (agrees && m.cost < want.cost) want = m;
        }
        EXPECT_EQ(got.cost, want.cost) << seed;
        EXPECT_EQ(got.rotation, want.rotation) << seed;
        EXPECT_EQ(got.heading, want.heading) << seed;
        EXPECT_EQ(got.path.size(), want.path.size()) << seed;
      }
    }
  }
}

// Past kMaxHeadingWindowFeatures the work would grow as the cube: an error naming the
// fingerprint.
TEST(MatchWithinHeading, TooManyFeaturesIsAnError) {
  const GlobalAlignment ga(CostModel(CostOptions()), true);
  std::vector<Feature> fs;
  for (std::size_t i = 0; i <= kMaxHeadingWindowFeatures; ++i) {
    fs.push_back(
        {'v', 2 * M_PI * static_cast<double>(i) / (kMaxHeadingWindowFeatures + 2), 0.9, 1.0});
  }
  Fingerprint big;
  big.id = "big";
  big.features = fs;
  const TurnedPair p = MakeTurnedPair(1, 0.0);
  try {
    MatchWithinHeading(ga, p.reference, big, 0.0, 10 * kDeg);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("fingerprint 'big' has 513 features"), std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(MatchWithinHeading(ga, p.reference, big, 0.0, M_PI));  // all rotations
}

TEST(MinimumEnergy, MatchAtTheBestRotationIsTheMatch) {
  const TurnedPair p = MakeTurnedPair(3, 200 * kDeg);
  Fingerprint query = p.query;
  query.features.pop_back();  // not an exact turn: a cost above 0
  const MinimumEnergy me{CostOptions()};
  const MatchResult best = me.Match(p.reference, query);
  const MatchResult at = me.MatchAtRotation(p.reference, query, best.rotation);
  EXPECT_EQ(at.cost, best.cost);
  EXPECT_EQ(at.path, best.path);
  EXPECT_EQ(at.heading, best.heading);
  EXPECT_THROW(me.MatchAtRotation(p.reference, query, static_cast<int>(query.size())), Error);
}

}  // namespace
}  // namespace fp
