#include "fp/test/box_worlds.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "fp/simulation/colour.h"

namespace fp::test {

FloorplanWorld BoxWorld(int side, const WorldOptions& options, std::uint32_t seed) {
  std::vector<std::uint8_t> occ(static_cast<std::size_t>(side) * side, 0);
  std::vector<int> rooms(occ.size(), 0);
  for (int r = 0; r < side; ++r) {
    for (int c = 0; c < side; ++c) {
      if (r == 0 || c == 0 || r == side - 1 || c == side - 1) {
        occ[r * side + c] = 1;
        rooms[r * side + c] = -1;
      }
    }
  }
  return FloorplanWorld(side, side, occ, rooms, options, seed);
}

std::array<double, 4> WallHues(const FloorplanWorld& world, const Pose2D& centre) {
  std::array<double, 4> hue{};
  for (int k = 0; k < 4; ++k) {
    const RayHit hit = world.CastRay(centre.x, centre.y, k * 0.5 * M_PI, 30.0);
    hue[k] = hit.hit ? RgbToHsv(world.CellColour(hit.cell))[0] : -1000.0;
  }
  return hue;
}

double HueGap(double a, double b) {
  const double d = std::fabs(a - b);
  return std::min(d, 360.0 - d);
}

CameraOptions CameraWithoutColourNoise() {
  CameraOptions co;
  co.exposure_noise = 0.0;
  co.hue_noise_deg = 0.0;
  return co;
}

DistinctWalls BoxWithDistinctWalls(int side, const Pose2D& centre) {
  WorldOptions options;
  options.stretch_max_length = 100.0;  // one stretch (one colour) per wall
  for (std::uint32_t seed = 1; seed < 100; ++seed) {
    FloorplanWorld world = BoxWorld(side, options, seed);
    const std::array<double, 4> hues = WallHues(world, centre);
    bool distinct = true;
    for (int a = 0; a < 4; ++a) {
      for (int b = a + 1; b < 4; ++b) distinct = distinct && HueGap(hues[a], hues[b]) > 30;
    }
    if (distinct) return {true, std::move(world), hues};
  }
  return {false, BoxWorld(side, options), {}};
}

}  // namespace fp::test
