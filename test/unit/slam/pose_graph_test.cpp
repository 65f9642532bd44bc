#include "fp/slam/pose_graph.h"

#include <gtest/gtest.h>

#include <cmath>

#include "fp/common/error.h"

namespace fp {
namespace {

double Distance(const Pose2D& a, const Pose2D& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

// A square loop of 4 m sides driven with odometry that turns 2° too much at each corner: the
// loop's last pose misses the first; an edge that closes the loop pulls it back.
struct SquareLoop {
  PoseGraph graph;
  std::vector<Pose2D> truth;
  SquareLoop() {
    Pose2D odo;
    // The true poses: 1 m steps along the square, turning left at each corner.
    Pose2D p;
    for (int i = 0; i < 16; ++i) {
      truth.push_back(p);
      const bool corner = i % 4 == 3;
      p = ComposePose(p, Pose2D{1.0, 0.0, corner ? M_PI / 2 : 0.0});
    }
    for (int i = 0; i < 16; ++i) {
      graph.AddVertex(odo);
      if (i > 0) {
        Pose2D step = RelativePose(truth[i - 1], truth[i]);
        if (step.phi != 0.0) step.phi += 2.0 * M_PI / 180.0;  // the odometry's error
        PoseGraphEdge e;
        e.from = i - 1;
        e.to = i;
        e.between = step;
        e.sigma_xy = 0.05;
        e.sigma_phi = 0.02;
        graph.AddEdge(e);
        odo = ComposePose(odo, step);
        graph.SetPose(i, odo);
      }
    }
  }
};

TEST(PoseGraph, AClosingEdgePullsTheDriftOutOfALoop) {
  SquareLoop loop;
  const double before = Distance(loop.graph.pose(15), loop.truth[15]);
  ASSERT_GT(before, 0.2);  // the drift is visible
  PoseGraphEdge close;
  close.from = 0;
  close.to = 15;
  close.between = RelativePose(loop.truth[0], loop.truth[15]);
  close.sigma_xy = 0.05;
  close.sigma_phi = 0.02;
  loop.graph.AddEdge(close);
  const PoseGraphRelaxation r = loop.graph.Relax();
  EXPECT_TRUE(r.converged);
  EXPECT_LT(r.cost_after, r.cost_before);
  double worst = 0.0;
  for (int i = 0; i < 16; ++i) worst = std::max(worst, Distance(loop.graph.pose(i), loop.truth[i]));
  EXPECT_LT(worst, 0.5 * before);
  // Vertex 0 is held: the map's frame stays the first pose's.
  EXPECT_EQ(loop.graph.pose(0), Pose2D{});
}

TEST(PoseGraph, ARobustEdgeThatDisagreesByManySigmasPullsLittle) {
  SquareLoop plain, robust;
  for (SquareLoop* loop : {&plain, &robust}) {
    PoseGraphEdge wrong;  // "vertex 8 is vertex 0": the far side of the square
    wrong.from = 0;
    wrong.to = 8;
    wrong.sigma_xy = 0.1;
    wrong.sigma_phi = 0.05;
    wrong.robust = loop == &robust;
    loop->graph.AddEdge(wrong);
    loop->graph.Relax();
  }
  const double bent = Distance(plain.graph.pose(8), plain.truth[8]);
  const double kept = Distance(robust.graph.pose(8), robust.truth[8]);
  EXPECT_GT(bent, 1.0);
  EXPECT_LT(kept, 0.5 * bent);
}

TEST(PoseGraph, EdgesMustJoinTwoVerticesWithPositiveSigmas) {
  PoseGraph g;
  g.AddVertex({});
  g.AddVertex({1.0, 0.0, 0.0});
  PoseGraphEdge e;
  e.from = 0;
  e.to = 2;
  EXPECT_THROW(g.AddEdge(e), Error);
  e.to = 0;
  EXPECT_THROW(g.AddEdge(e), Error);
  e.to = 1;
  e.sigma_xy = 0.0;
  EXPECT_THROW(g.AddEdge(e), Error);
  e.sigma_xy = 1.0;
  e.sigma_phi = std::nan("");
  EXPECT_THROW(g.AddEdge(e), Error);
  e.sigma_phi = 1.0;
  EXPECT_NO_THROW(g.AddEdge(e));
}

}  // namespace
}  // namespace fp
