#include "fp/events/place_event_detector.h"

#include <gtest/gtest.h>

#include <optional>

namespace fp {
namespace {

TEST(PlaceEventDetector, EveryFrameIsAPlace) {
  PlaceEventDetector every(/*every_frame=*/true, 1.0);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(every.IsPlace(Pose2D{0.0, 0.0, 0.0}));
}

TEST(PlaceEventDetector, OnePlaceEachDistanceFromTheLast) {
  PlaceEventDetector d(/*every_frame=*/false, 1.0);
  EXPECT_TRUE(d.IsPlace(Pose2D{0.0, 0.0, 0.0}));  // the first frame
  EXPECT_FALSE(d.IsPlace(Pose2D{0.6, 0.0, 0.0}));
  EXPECT_TRUE(d.IsPlace(Pose2D{0.6, 0.8, 0.0}));  // 1 m from the first, by the plane's distance
  EXPECT_FALSE(d.IsPlace(Pose2D{1.5, 0.8, 0.0}));
  EXPECT_TRUE(d.IsPlace(Pose2D{1.6, 0.8, 3.0}));  // the heading does not count
}

TEST(PlaceEventDetector, FramesWithoutOdometryAreAllPlaces) {
  PlaceEventDetector d(/*every_frame=*/false, 1.0);
  EXPECT_TRUE(d.IsPlace(std::nullopt));
  EXPECT_TRUE(d.IsPlace(std::nullopt));
  // The first frame with odometry then starts the distance count.
  EXPECT_TRUE(d.IsPlace(Pose2D{5.0, 0.0, 0.0}));
  EXPECT_FALSE(d.IsPlace(Pose2D{5.5, 0.0, 0.0}));
}

}  // namespace
}  // namespace fp
