#include "fp/report/node_pose_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

namespace fp {
namespace {

TEST(NodePoseError, ARigidlyMovedCopyHasNoError) {
  const std::vector<Pose2D> truth_poses{{0, 0, 0}, {3, 0, 0}, {3, 4, 0}, {-1, 2, 0}};
  std::vector<std::optional<Pose2D>> truth(truth_poses.begin(), truth_poses.end());
  std::vector<Pose2D> moved;
  const Pose2D frame{5.0, -2.0, 0.7};  // the map's frame: turned and shifted
  for (const Pose2D& p : truth_poses) moved.push_back(ComposePose(frame, p));
  ASSERT_TRUE(RigidRmsError(moved, truth).has_value());
  EXPECT_NEAR(*RigidRmsError(moved, truth), 0.0, 1e-9);
}

TEST(NodePoseError, TheRmsIsOfTheResidualsAfterTheBestFit) {
  // Four corners of a square, each pushed 0.1 m outward: no rotation or shift undoes that (no
  // scale either), and each residual is 0.1 m.
  const std::vector<Pose2D> corners{{1, 1, 0}, {-1, 1, 0}, {-1, -1, 0}, {1, -1, 0}};
  std::vector<std::optional<Pose2D>> truth(corners.begin(), corners.end());
  std::vector<Pose2D> pushed;
  for (const Pose2D& c : corners) {
    const double r = std::hypot(c.x, c.y);
    pushed.push_back({c.x * (r + 0.1) / r, c.y * (r + 0.1) / r, 0});
  }
  EXPECT_NEAR(*RigidRmsError(pushed, truth), 0.1, 1e-9);
  // Nodes without a truth are left out; fewer than two with one: nothing to fit.
  truth[1] = truth[2] = truth[3] = std::nullopt;
  EXPECT_FALSE(RigidRmsError(pushed, truth).has_value());
}

TEST(NodePoseError, MeasuresTheMapAndThePosesAsMade) {
  TopoMap map;
  std::vector<Pose2D> as_made;
  for (int i = 0; i < 3; ++i) {
    MapNode n;
    n.pose = {2.0 * i, 0.0, 0.0};
    n.truth_poses = {{2.0 * i, 0.0, 0.0}, {2.0 * i + 1.0, 1.0, 0.0}};  // made, then merged
    map.AddNode(n);
    as_made.push_back({2.0 * i, i == 1 ? 0.3 : 0.0, 0.0});  // the middle one was made off
  }
  const std::optional<NodePoseError> e = EvaluateNodePoses(map, as_made);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->nodes, 3);
  EXPECT_NEAR(e->rms_final_m, 0.0, 1e-9);
  EXPECT_GT(e->rms_as_made_m, 0.05);
}

}  // namespace
}  // namespace fp
