// Synthetic box worlds for the simulated sensors' tests: a square room of one-cell walls.
#pragma once

#include <array>
#include <cstdint>

#include "fp/simulation/floorplan_world.h"
#include "fp/simulation/panorama_renderer.h"

namespace fp::test {

/// The side of the sensor tests' 5 m box at 0.05 m per cell: inner faces at 0.05 m and 4.95 m.
constexpr int kBoxSide = 100;

/// A `side`×`side` cell box with one-cell walls all around; one room inside.
FloorplanWorld BoxWorld(int side, const WorldOptions& options, std::uint32_t seed = 1);

/// The hue (degrees) of each wall of a box world seen from `centre`: east, north, west, south;
/// −1000 where no wall is hit.
std::array<double, 4> WallHues(const FloorplanWorld& world, const Pose2D& centre);

/// The distance between two hues (degrees) around the circle.
double HueGap(double a, double b);

/// A `side` box (BoxWorld) with one colour per wall (one stretch each), of the first
/// appearance seed in [1, 100) whose four walls have hues more than 30° apart seen from
/// `centre`, and those hues; `found` is false when no seed has.
struct DistinctWalls {
  bool found;
  FloorplanWorld world;
  std::array<double, 4> hues;
};
DistinctWalls BoxWithDistinctWalls(int side, const Pose2D& centre);

/// Camera options without exposure and hue noise (pixel noise as by default).
CameraOptions CameraWithoutColourNoise();

}  // namespace fp::test
