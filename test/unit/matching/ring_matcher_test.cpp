#include "fp/matching/ring_matcher.h"

#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "fp/common/error.h"
#include "fp/matching/global_alignment.h"
#include "fp/model/packed_fingerprint.h"
#include "fp/test/random_fingerprints.h"

namespace fp {
namespace {

// Puts every feature of `f` into ring 1 with probability `lower`, bearings unchanged.
Fingerprint WithRings(std::mt19937& rng, Fingerprint f, double lower) {
  std::bernoulli_distribution in_lower(lower);
  for (Feature& x : f.features) x.ring = static_cast<std::uint8_t>(in_lower(rng));
  return f;
}

// The features of ring `ring`, as a fingerprint of ring 0.
Fingerprint Ring(const Fingerprint& f, int ring) {
  Fingerprint out;
  for (Feature x : f.features) {
    if (x.ring != ring) continue;
    x.ring = 0;
    out.features.push_back(x);
  }
  return out;
}

test::RandomFingerprintSpec Spec() {
  test::RandomFingerprintSpec spec;
  spec.min_length = 0;
  spec.max_length = 14;
  return spec;
}

TEST(RingMatcher, WithoutRingsItIsTheInnerMatcherExactly) {
  std::mt19937 rng(5);
  for (MatcherKind k : AllMatcherKinds()) {
    const auto ringed = MakeMatcher(k, CostOptions());
    ASSERT_NE(dynamic_cast<const RingMatcher*>(ringed.get()), nullptr);
    const Matcher& inner = dynamic_cast<const RingMatcher&>(*ringed).inner();
    EXPECT_EQ(dynamic_cast<const RingMatcher*>(&inner), nullptr);
    for (int t = 0; t < 40; ++t) {
      const Fingerprint a = test::RandomFingerprint(rng, Spec());
      const Fingerprint b = test::RandomFingerprint(rng, Spec());
      const MatchResult want = inner.Match(a, b), got = ringed->Match(a, b);
      EXPECT_EQ(got.cost, want.cost);
      EXPECT_EQ(got.rotation, want.rotation);
      EXPECT_EQ(got.heading, want.heading);
      EXPECT_EQ(got.path, want.path);
      EXPECT_EQ(ringed->Cost(a, b), inner.Cost(a, b));
    }
  }
}

TEST(RingMatcher, CostIsRingZeroPlusTheWeightedLowerRing) {
  std::mt19937 rng(6);
  for (MatcherKind k : AllMatcherKinds()) {
    for (double weight : {0.0, 0.5, 2.0}) {
      CostOptions o;
      o.lower_ring_weight = weight;
      const auto ringed = MakeMatcher(k, o);
      const auto& rings = dynamic_cast<const RingMatcher&>(*ringed);
      for (int t = 0; t < 30; ++t) {
        const Fingerprint a = WithRings(rng, test::RandomFingerprint(rng, Spec()), 0.4);
        const Fingerprint b = WithRings(rng, test::RandomFingerprint(rng, Spec()), 0.4);
        // A pair that drew no ring 1 is matched as one string (the test above).
        const Matcher& inner = HasRings(a) || HasRings(b) ? rings.ringed() : rings.inner();
        const MatchResult ring0 = inner.Match(Ring(a, 0), Ring(b, 0));
        const double want = ring0.cost + weight * inner.Cost(Ring(a, 1), Ring(b, 1));
        const MatchResult got = ringed->Match(a, b);
        EXPECT_NEAR(got.cost, want, 1e-9) << MatcherName(k);
        EXPECT_NEAR(ringed->Cost(a, b), want, 1e-9) << MatcherName(k);
        // The path pairs features of one ring, and covers every feature of both once.
        std::vector<int> seen_a(a.size()), seen_b(b.size());
        for (const AlignedPair& p : got.path) {
          if (p.reference >= 0) ++seen_a[p.reference];
          if (p.query >= 0) ++seen_b[p.query];
          if (p.reference >= 0 && p.query >= 0) {
            EXPECT_EQ(a.features[p.reference].ring, b.features[p.query].ring);
          }
        }
        for (int s : seen_a) EXPECT_EQ(s, 1);
        for (int s : seen_b) EXPECT_EQ(s, 1);
        if (!Ring(a, 0).empty() && !Ring(b, 0).empty()) {
          EXPECT_EQ(got.heading, ring0.heading);
          EXPECT_EQ(b.features[got.rotation].ring, 0);
        }
      }
    }
  }
}

TEST(RingMatcher, AtARotationTheRingOfThatFeatureIsReadFromIt) {
  std::mt19937 rng(7);
  const auto ringed = MakeMatcher(MatcherKind::kGlobalAlignmentWithUncertainty, CostOptions());
  const Matcher& inner = dynamic_cast<const RingMatcher&>(*ringed).ringed();
  for (int t = 0; t < 20; ++t) {
    const Fingerprint a = WithRings(rng, test::RandomFingerprintOfLength(rng, 10, Spec()), 0.5);
    const Fingerprint b = WithRings(rng, test::RandomFingerprintOfLength(rng, 9, Spec()), 0.5);
    double best = 1e300;
    for (int k = 0; k < static_cast<int>(b.size()); ++k) {
      const MatchResult m = ringed->MatchAtRotation(a, b, k);
      const int ring = b.features[k].ring;
      int within = 0;
      for (int i = 0; i < k; ++i) within += b.features[i].ring == ring;
      const double fixed = inner.MatchAtRotation(Ring(a, ring), Ring(b, ring), within).cost;
      const double other = inner.Cost(Ring(a, 1 - ring), Ring(b, 1 - ring));
      EXPECT_NEAR(m.cost, ring == 0 ? fixed + 0.5 * other : other + 0.5 * fixed, 1e-9);
      EXPECT_EQ(m.rotation, k);
      best = std::min(best, m.cost);
    }
    // Some rotation of ring 0 is its best one, with ring 1 at its best too.
    EXPECT_NEAR(best, ringed->Cost(a, b), 1e-9);
  }
  const Fingerprint a = WithRings(rng, test::RandomFingerprintOfLength(rng, 5, Spec()), 0.5);
  EXPECT_THROW(ringed->MatchAtRotation(a, a, 5), Error);
  EXPECT_THROW(ringed->MatchAtRotation(a, a, -1), Error);
}

TEST(RingMatcher, RankingRingedFingerprintsEqualsMatchingEach) {
  std::mt19937 rng(8);
  const auto ringed = MakeMatcher(MatcherKind::kGlobalAlignmentWithUncertainty, CostOptions());
  std::vector<Fingerprint> refs;
  for (int i = 0; i < 6; ++i) {
    refs.push_back(WithRings(rng, test::RandomFingerprint(rng, Spec()), 0.3));
  }
  const Fingerprint query = WithRings(rng, test::RandomFingerprintOfLength(rng, 12, Spec()), 0.3);
  for (const RankedReference& r : RankReferences(*ringed, refs, query, 1.0)) {
    EXPECT_EQ(r.match.cost, ringed->Match(refs[r.index], query).cost);
  }
}

// A pair with a ring 1 (the photos' profile) skips features at ringed_occlusion_cost, a pair
// without one at occlusion_cost (cost_model.h says why).
TEST(RingMatcher, ARingedPairSkipsAtTheRingedOcclusionCost) {
  CostOptions o;
  o.occlusion_cost = 0.6;
  o.ringed_occlusion_cost = 0.2;
  CostOptions low = o;
  low.occlusion_cost = o.ringed_occlusion_cost;
  const GlobalAlignment at_occlusion(CostModel(o), true), at_ringed(CostModel(low), true);
  const auto matcher = MakeMatcher(MatcherKind::kGlobalAlignmentWithUncertainty, o);
  // The query misses the reference's 'v' (a skip) in ring 0.
  Fingerprint ref = FingerprintFromSymbols("cvcAB"), qry = FingerprintFromSymbols("ccAB");
  EXPECT_EQ(matcher->Cost(ref, qry), at_occlusion.Cost(ref, qry));
  ref.features[3].ring = ref.features[4].ring = 1;
  qry.features[2].ring = qry.features[3].ring = 1;
  const double want = at_ringed.Cost(Ring(ref, 0), Ring(qry, 0)) +
                      o.lower_ring_weight * at_ringed.Cost(Ring(ref, 1), Ring(qry, 1));
  EXPECT_NEAR(matcher->Cost(ref, qry), want, 1e-12);
  EXPECT_NEAR(matcher->Match(ref, qry).cost, want, 1e-12);
  // The two matchers of a RingMatcher are of one kind.
  EXPECT_THROW(RingMatcher(std::make_unique<GlobalAlignment>(CostModel(o), true), 0.5,
                           std::make_unique<GlobalAlignment>(CostModel(low), false)),
               Error);
  // And that skip is what makes the difference.
  EXPECT_LT(at_ringed.Cost(Ring(ref, 0), Ring(qry, 0)),
            at_occlusion.Cost(Ring(ref, 0), Ring(qry, 0)));
}

// Band layers (vision_features.h): a pair of fingerprints of several layers costs the sum of
// what each layer's two rings cost alone, as a fingerprint of rings 0 and 1 (so a layer in whose
// lower band neither has a feature is matched at occlusion_cost, like a pair without ring 1).
TEST(RingMatcher, ALayeredPairCostsTheSumOfItsLayersAlone) {
  std::mt19937 rng(9);
  std::uniform_int_distribution<int> layer_of(0, 2);
  std::bernoulli_distribution lower(0.4), no_lower(0.3);
  const auto layered = [&](Fingerprint f) {
    std::array<bool, 3> lower_allowed{!no_lower(rng), !no_lower(rng), !no_lower(rng)};
    for (Feature& x : f.features) {
      const int layer = layer_of(rng);
      x.ring = static_cast<std::uint8_t>(BandRing(layer, lower_allowed[layer] && lower(rng)));
    }
    return f;
  };
  const auto layer = [](const Fingerprint& f, int k) {
    Fingerprint out;
    for (Feature x : f.features) {
      if (RingLayer(x.ring) != k) continue;
      x.ring = static_cast<std::uint8_t>(IsLowerBandRing(x.ring) ? 1 : 0);
      out.features.push_back(x);
    }
    return out;
  };
  CostOptions o;
  o.occlusion_cost = 0.6;
  o.ringed_occlusion_cost = 0.3;
  int unringed_layers = 0;
  for (MatcherKind k : AllMatcherKinds()) {
    const auto matcher = MakeMatcher(k, o);
    for (int t = 0; t < 30; ++t) {
      const Fingerprint a = layered(test::RandomFingerprint(rng, Spec()));
      const Fingerprint b = layered(test::RandomFingerprint(rng, Spec()));
      double want = 0.0;
      for (int l = 0; l < 3; ++l) {
        const Fingerprint la = layer(a, l), lb = layer(b, l);
        unringed_layers += !HasRings(la) && !HasRings(lb) && !la.empty();
        want += matcher->Cost(la, lb);
      }
      EXPECT_NEAR(matcher->Cost(a, b), want, 1e-9);
      EXPECT_NEAR(matcher->Match(a, b).cost, want, 1e-9);
    }
  }
  EXPECT_GT(unringed_layers, 10) << "too few layers without a lower band drawn";
}

TEST(RingMatcher, WhatMatchesOneStringRefusesRings) {
  Fingerprint f = FingerprintFromSymbols("cvAn");
  f.id = "p7";
  f.features[1].ring = 1;
  const GlobalAlignment ga(CostModel(CostOptions()), true);
  try {
    ga.Cost(f, FingerprintFromSymbols("cv"));
    ADD_FAILURE() << "a ringed fingerprint was aligned as one string";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'p7' has features outside ring 0"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(PackedFingerprint{f}, Error);
  Fingerprint out_of_range = f;
  out_of_range.features[2].ring = kRingCount;
  const auto ringed = MakeMatcher(MatcherKind::kGlobalAlignmentWithUncertainty, CostOptions());
  EXPECT_THROW(ringed->Cost(out_of_range, f), Error);
  EXPECT_THROW(ringed->Match(f, out_of_range), Error);
  EXPECT_TRUE(HasRings(f));
  EXPECT_FALSE(HasRings(FingerprintFromSymbols("cvAn")));
}

}  // namespace
}  // namespace fp
