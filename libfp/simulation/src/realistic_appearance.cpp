// The realistic appearance of a floor-plan world ([world] appearance = realistic): walls painted
// per room as real rooms are, lit differently per facing, and what hangs on and opens in them —
// posters and pictures, windows in exterior walls, door frames at doorways (fp/wall_palette.h).
//
// Why per room and per facing: in a real room the walls share one paint, and a corner shows as a
// change of brightness (the walls face the light differently), not of colour; so the vertical
// edges the camera sees at corners stay, while the saturated colours are left to the small
// things that have them in real rooms (posters, equipment). Why few paints per building: the
// offices of one building are mostly painted alike, which is what makes them hard to tell apart
// by colour — a paint of its own per room would hand a colour histogram every room's identity.
#include <algorithm>
#include <cmath>

#include "fp/simulation/colour.h"
#include "fp/simulation/floorplan_world.h"
#include "fp/simulation/wall_palette.h"

namespace fp {

namespace {

// Offsets to the free neighbour of a wall cell of each facing (N, E, S, W), as WallFacing.
constexpr int kFacingCol[4] = {0, 1, 0, -1};
constexpr int kFacingRow[4] = {-1, 0, 1, 0};
// A stretch repainted with a colour of its own (an accent wall, a cupboard along the wall).
constexpr double kAccentProbability = 0.15;
// The building's paints: a room takes the first with probability 0.6, else one of the others.
constexpr int kBuildingPaints = 3;
constexpr double kMainPaintShare = 0.6;
// The brightness of a facing: walls that face the room's light less are darker.
constexpr double kDarkestFacing = 0.85;
// Door frames: wall cells this close to a doorway (m) are the frame.
constexpr double kFrameWidth = 0.1;
// A wall is exterior when the cell this far behind it (m) is not free: the grey "unknown"
// outside of a plan, or beyond the image.
constexpr double kExteriorProbe = 0.4;

double Uniform(std::mt19937& rng, double low, double high) {
  return std::uniform_real_distribution<double>(low, high)(rng);
}

PaletteRgb ScaleValue(const PaletteRgb& rgb, double factor) {
  const auto hsv = RgbToHsv(rgb);
  return HsvToRgb(hsv[0], hsv[1], std::clamp(hsv[2] * factor, 0.0, 1.0));
}

}  // namespace

void FloorplanWorld::PaintRealistically(const std::vector<int>& facing,
                                        const std::vector<std::vector<int>>& stretch_cells,
                                        std::mt19937& rng) {
  std::vector<PaletteRgb> paints;
  for (int k = 0; k < kBuildingPaints; ++k) paints.push_back(DrawPaint(rng));
  std::uniform_int_distribution<int> other(1, kBuildingPaints - 1);
  std::vector<PaletteRgb> room_paint;
  for (std::size_t r = 0; r < rooms_.size(); ++r) {
    const double u = Uniform(rng, 0.0, 1.0);
    const int k = other(rng);
    room_paint.push_back(u < kMainPaintShare ? paints[0] : paints[k]);
  }
  const PaletteRgb& building_paint = paints[0];  // walls facing no room (doorways, corridors)
  double facing_light[4];
  for (double& f : facing_light) f = Uniform(rng, kDarkestFacing, 1.0);
  for (const auto& cells : stretch_cells) {
    const int c0 = cells.front();
    const int f = std::max(0, facing[c0]);
    const int col = c0 % width_ + kFacingCol[f], row = c0 / width_ + kFacingRow[f];
    const bool inside = col >= 0 && row >= 0 && col < width_ && row < height_;
    const int room = inside ? room_of_cell_[row * width_ + col] : -1;
    PaletteRgb paint = room >= 0 ? room_paint[room] : building_paint;
    if (Uniform(rng, 0.0, 1.0) < kAccentProbability) paint = DrawPaint(rng);
    stretch_rgb_.push_back(ScaleValue(paint, facing_light[f]));
  }
}

void FloorplanWorld::Decorate(const std::vector<int>& facing,
                              const std::vector<std::vector<int>>& stretch_cells,
                              std::mt19937& rng) {
  const double res = options_.resolution;
  decoration_of_cell_.assign(static_cast<std::size_t>(width_) * height_, -1);
  decorations_.clear();
  // Door frames: the wall cells beside a doorway's closing line, up to the door's height.
  decorations_.push_back({DrawFrame(rng), 0.0, options_.door_height});
  const int reach = std::max(1, static_cast<int>(std::lround(kFrameWidth / res)));
  for (int i = 0; i < width_ * height_; ++i) {
    if (!doorway_[i]) continue;
    const int c = i % width_, r = i / width_;
    for (int rr = std::max(0, r - reach); rr <= std::min(height_ - 1, r + reach); ++rr) {
      for (int cc = std::max(0, c - reach); cc <= std::min(width_ - 1, c + reach); ++cc) {
        const int j = rr * width_ + cc;
        if (stretch_of_cell_[j] >= 0) decoration_of_cell_[j] = 0;
      }
    }
  }
  // On each stretch at most one window (exterior walls) or poster, centred on a random cell;
  // every draw is made for every stretch, so what one stretch gets does not shift the others.
  const int probe = std::max(1, static_cast<int>(std::lround(kExteriorProbe / res)));
  for (const auto& cells : stretch_cells) {
    const double u_window = Uniform(rng, 0.0, 1.0), u_poster = Uniform(rng, 0.0, 1.0);
    const std::size_t pick =
        std::min(cells.size() - 1, static_cast<std::size_t>(Uniform(rng, 0.0, 1.0) * cells.size()));
    const double window_half = Uniform(rng, 0.4, 0.8), poster_half = Uniform(rng, 0.3, 0.7);
    const double poster_bottom = Uniform(rng, 0.9, 1.3), poster_height = Uniform(rng, 0.5, 1.0);
    const PaletteRgb window_rgb = DrawWindow(rng), poster_rgb = DrawPoster(rng);
    if (cells.size() * res < 0.6) continue;
    const int centre = cells[pick];
    const int f = std::max(0, facing[centre]);
    const int bc = centre % width_ - probe * kFacingCol[f];
    const int br = centre / width_ - probe * kFacingRow[f];
    const bool exterior =
        bc < 0 || br < 0 || bc >= width_ || br >= height_ || wall_[br * width_ + bc] != 0;
    double half = 0.0;
    if (exterior && u_window < options_.window_probability) {
      decorations_.push_back({window_rgb, 0.9, 2.1});
      half = window_half / res;
    } else if (u_poster < options_.poster_probability) {
      decorations_.push_back({poster_rgb, poster_bottom, poster_bottom + poster_height});
      half = poster_half / res;
    } else {
      continue;
    }
    const int id = static_cast<int>(decorations_.size()) - 1;
    const int pc = centre % width_, pr = centre / width_;
    for (int k : cells) {
      if (decoration_of_cell_[k] >= 0) continue;  // door frames stay
      if (std::hypot(k % width_ - pc, k / width_ - pr) <= half + 0.5) decoration_of_cell_[k] = id;
    }
  }
}

}  // namespace fp
