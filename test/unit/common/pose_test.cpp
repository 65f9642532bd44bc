// ComposePose as the inverse of RelativePose: scan odometry accumulates relative steps with it,
// so any error here is a drift of every refined pose.
#include "fp/common/pose.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace fp {
namespace {

TEST(ComposePose, UndoesRelativePoseForRandomPoses) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> xy(-20.0, 20.0);
  // Headings beyond [-π, π] too: poses integrated from odometry need not be wrapped.
  std::uniform_real_distribution<double> heading(-3 * M_PI, 3 * M_PI);
  for (int i = 0; i < 1000; ++i) {
    const Pose2D a{xy(rng), xy(rng), heading(rng)};
    const Pose2D b{xy(rng), xy(rng), std::remainder(heading(rng), 2 * M_PI)};
    const Pose2D c = ComposePose(a, RelativePose(a, b));
    EXPECT_NEAR(c.x, b.x, 1e-12) << "pose pair " << i;
    EXPECT_NEAR(c.y, b.y, 1e-12) << "pose pair " << i;
    // b's heading is in [-π, π]; compare around the circle, since ±π are the same heading.
    EXPECT_NEAR(std::remainder(c.phi - b.phi, 2 * M_PI), 0.0, 1e-12) << "pose pair " << i;
    EXPECT_GE(c.phi, -M_PI);
    EXPECT_LE(c.phi, M_PI);
  }
}

TEST(ComposePose, StepsInTheFrameOfTheFirstPoseAndWrapsTheHeading) {
  // Heading π/2: a step 1 m "ahead" and 0.5 m "left" goes to −x and +y in the world.
  const Pose2D c = ComposePose({1.0, 2.0, M_PI / 2}, {1.0, 0.5, 0.0});
  EXPECT_NEAR(c.x, 0.5, 1e-12);
  EXPECT_NEAR(c.y, 3.0, 1e-12);
  EXPECT_NEAR(c.phi, M_PI / 2, 1e-12);
  // 3 + 0.5 rad is past π: it comes back as 3.5 − 2π.
  const Pose2D w = ComposePose({0.0, 0.0, 3.0}, {0.0, 0.0, 0.5});
  EXPECT_NEAR(w.phi, 3.5 - 2 * M_PI, 1e-12);
  const Pose2D v = ComposePose({0.0, 0.0, -3.0}, {0.0, 0.0, -0.5});
  EXPECT_NEAR(v.phi, 2 * M_PI - 3.5, 1e-12);
}

}  // namespace
}  // namespace fp
