#include "fp/events/place_event_trigger.h"

#include <gtest/gtest.h>

#include <optional>
#include <random>

#include "fp/common/error.h"
#include "fp/test/random_fingerprints.h"

namespace fp {
namespace {

Pose2D At(double x) {
  return Pose2D{x, 0.0, 0.0};
}

// A trigger that has accepted its first event at x = 0 (a room, with fingerprint `first`).
PlaceEventTrigger StartedAt0(const PlaceEventOptions& options, const Fingerprint& first = {}) {
  PlaceEventTrigger trigger(options, CostOptions{});
  bool needs = true;
  EXPECT_TRUE(trigger.Decide(At(0), PlaceType::kRoom, &needs));
  EXPECT_FALSE(needs);
  trigger.Accept(At(0), PlaceType::kRoom, first);
  return trigger;
}

TEST(PlaceEventTrigger, TheFirstFrameAndFramesWithoutOdometryArePlaces) {
  PlaceEventTrigger trigger(PlaceEventOptions{}, CostOptions{});
  bool needs = true;
  EXPECT_TRUE(trigger.Decide(At(0), PlaceType::kRoom, &needs));
  EXPECT_FALSE(needs);
  trigger.Accept(At(0), PlaceType::kRoom, Fingerprint{});
  EXPECT_TRUE(trigger.Decide(std::nullopt, PlaceType::kRoom, &needs));
}

TEST(PlaceEventTrigger, APlaceEveryTravelDistance) {
  PlaceEventOptions o;
  o.travel_distance = 1.5;
  o.on_type_change = false;
  PlaceEventTrigger trigger = StartedAt0(o);
  bool needs = true;
  EXPECT_FALSE(trigger.Decide(At(1.49), PlaceType::kRoom, &needs));
  EXPECT_FALSE(needs);
  EXPECT_TRUE(trigger.Decide(At(1.5), PlaceType::kRoom, &needs));
  trigger.Accept(At(1.5), PlaceType::kRoom, Fingerprint{});
  // Counted from the last event, not from the start.
  EXPECT_FALSE(trigger.Decide(At(2.9), PlaceType::kRoom, &needs));
  EXPECT_TRUE(trigger.Decide(At(3.0), PlaceType::kRoom, &needs));
}

TEST(PlaceEventTrigger, ATypeChangeCountsOnlyAfterMinTravel) {
  PlaceEventOptions o;
  o.travel_distance = 5.0;
  o.min_travel = 0.5;
  PlaceEventTrigger trigger = StartedAt0(o);
  bool needs = true;
  EXPECT_FALSE(trigger.Decide(At(0.4), PlaceType::kCorridor, &needs));
  EXPECT_TRUE(trigger.Decide(At(0.6), PlaceType::kCorridor, &needs));
  // The same type, or a type the lasers cannot tell, is no change.
  EXPECT_FALSE(trigger.Decide(At(0.6), PlaceType::kRoom, &needs));
  EXPECT_FALSE(trigger.Decide(At(0.6), PlaceType::kUnknown, &needs));
  o.on_type_change = false;
  PlaceEventTrigger off = StartedAt0(o);
  EXPECT_FALSE(off.Decide(At(0.6), PlaceType::kCorridor, &needs));
}

TEST(PlaceEventTrigger, ADissimilarFingerprintIsAPlaceASimilarOneIsNot) {
  std::mt19937 rng(7);
  const Fingerprint first = test::RandomFingerprintOfLength(rng, 12, {});
  const Fingerprint other = test::RandomFingerprintOfLength(rng, 12, {});
  PlaceEventOptions o;
  o.travel_distance = 5.0;
  o.dissimilarity = 0.1;
  PlaceEventTrigger trigger = StartedAt0(o, first);
  bool needs = false;
  EXPECT_FALSE(trigger.Decide(At(1.0), PlaceType::kRoom, &needs));
  ASSERT_TRUE(needs);  // only the dissimilarity test is left
  EXPECT_FALSE(trigger.IsDissimilar(first));
  EXPECT_TRUE(trigger.IsDissimilar(other));
  // Off (0): no fingerprint is asked for.
  o.dissimilarity = 0.0;
  PlaceEventTrigger off = StartedAt0(o, first);
  EXPECT_FALSE(off.Decide(At(1.0), PlaceType::kRoom, &needs));
  EXPECT_FALSE(needs);
}

TEST(PlaceEventTrigger, OptionsRefuseAMinTravelAboveTheTravelDistance) {
  PlaceEventOptions o;
  o.travel_distance = 1.0;
  o.min_travel = 2.0;
  EXPECT_THROW(o.Validate(), Error);
  o.min_travel = 1.0;
  EXPECT_NO_THROW(o.Validate());
  o.travel_distance = 0.0;
  o.min_travel = 0.0;
  EXPECT_THROW(o.Validate(), Error);
}

}  // namespace
}  // namespace fp
