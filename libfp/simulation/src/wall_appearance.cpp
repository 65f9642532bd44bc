// The seeded appearance of a floor-plan world: wall stretches and their colours, reflectors and
// furniture colours (see fp/floorplan_world.h). Walls are cut where the laser sees corners and
// doors, so a colour change (vertical edge 'v') coincides with a corner 'c' as in the paper's
// virtual features 'f' (Tapus et al. 2004, §2.1); reflectors make the beacons 'b'.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>

#include "fp/simulation/colour.h"
#include "fp/simulation/floorplan_world.h"
#include "fp/simulation/wall_palette.h"

namespace fp {

namespace {

// Facing of each boundary wall cell: the first free 4-neighbour (N, E, S, W); -1 otherwise.
std::vector<int> WallFacing(int w, int h, const std::vector<std::uint8_t>& wall) {
  std::vector<int> facing(static_cast<std::size_t>(w) * h, -1);
  const int dc[4] = {0, 1, 0, -1};
  const int dr[4] = {-1, 0, 1, 0};
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      const int i = r * w + c;
      if (!wall[i]) continue;
      for (int k = 0; k < 4; ++k) {
        const int cc = c + dc[k], rr = r + dr[k];
        if (cc >= 0 && rr >= 0 && cc < w && rr < h && !wall[rr * w + cc]) {
          facing[i] = k;
          break;
        }
      }
    }
  }
  return facing;
}

// Calls visit(j) for every cell j of the 3x3 block around cell k (k included) inside the image,
// row by row.
template <typename Visit>
void ForEachIn3x3(int w, int h, int k, Visit visit) {
  const int c = k % w, r = k / w;
  for (int rr = r - 1; rr <= r + 1; ++rr) {
    for (int cc = c - 1; cc <= c + 1; ++cc) {
      if (cc < 0 || rr < 0 || cc >= w || rr >= h) continue;
      visit(rr * w + cc);
    }
  }
}

// The 8-connected boundary cells of the facing of seed cell `s` (depth-first), labelled `label`
// in `component`; sorted.
std::vector<int> EqualFacingComponent(int w, int h, const std::vector<int>& facing, std::size_t s,
                                      int label, std::vector<int>& component) {
  std::vector<int> members, stack;
  component[s] = label;
  stack.push_back(static_cast<int>(s));
  while (!stack.empty()) {
    const int k = stack.back();
    stack.pop_back();
    members.push_back(k);
    ForEachIn3x3(w, h, k, [&](int j) {
      if (facing[j] == facing[s] && component[j] < 0) {
        component[j] = label;
        stack.push_back(j);
      }
    });
  }
  std::sort(members.begin(), members.end());
  return members;
}

// Cuts one component of facing `facing_k` into pieces of `cut` cells along the wall, each a new
// stretch appended to `stretch_cells`.
void CutAlongWall(int w, int facing_k, const std::vector<int>& members, int cut,
                  std::vector<int>& stretch_of_cell, std::vector<std::vector<int>>& stretch_cells) {
  // Along-wall coordinate: x (column) for walls facing N/S, y (row) for walls facing E/W.
  const bool along_col = (facing_k == 0 || facing_k == 2);
  int lo = std::numeric_limits<int>::max();
  for (int k : members) lo = std::min(lo, along_col ? k % w : k / w);
  std::map<int, int> piece_to_stretch;
  for (int k : members) {
    const int piece = ((along_col ? k % w : k / w) - lo) / cut;
    auto it = piece_to_stretch.find(piece);
    if (it == piece_to_stretch.end()) {
      it = piece_to_stretch.emplace(piece, static_cast<int>(stretch_cells.size())).first;
      stretch_cells.emplace_back();
    }
    stretch_of_cell[k] = it->second;
    stretch_cells[it->second].push_back(k);
  }
}

// Stretches: 8-connected boundary cells of equal facing, cut every `cut` cells along the wall.
// Fills `stretch_of_cell` (all -1 on entry) and returns the cells of each stretch.
std::vector<std::vector<int>> CutStretches(int w, int h, const std::vector<int>& facing, int cut,
                                           std::vector<int>& stretch_of_cell) {
  std::vector<std::vector<int>> stretch_cells;
  std::vector<int> component(facing.size(), -1);
  int components = 0;
  for (std::size_t s = 0; s < facing.size(); ++s) {
    if (facing[s] < 0 || component[s] >= 0) continue;
    const std::vector<int> members = EqualFacingComponent(w, h, facing, s, components, component);
    ++components;
    CutAlongWall(w, facing[s], members, cut, stretch_of_cell, stretch_cells);
  }
  return stretch_cells;
}

// Breadth-first from the cells of `queue`: every unowned stretch cell reached through
// 8-connected stretch cells takes the owner of the cell it was reached from.
void SpreadOwners(int w, int h, const std::vector<int>& stretch_of_cell, std::vector<int>& owner,
                  std::vector<int>& queue) {
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int k = queue[head];
    ForEachIn3x3(w, h, k, [&](int j) {
      if (stretch_of_cell[j] >= 0 && owner[j] < 0) {
        owner[j] = owner[k];
        queue.push_back(j);
      }
    });
  }
}

// The stretch each stretch cell ends up in: its own if it has at least `min_cells` cells, else
// that of the nearest long one; groups of short ones that touch no long stretch get new ids.
std::vector<int> OwnersAfterMerge(int w, int h, std::size_t min_cells,
                                  const std::vector<int>& stretch_of_cell,
                                  const std::vector<std::vector<int>>& stretch_cells) {
  const std::size_t n = stretch_of_cell.size();
  std::vector<int> owner(n, -1);
  std::vector<int> queue;
  for (std::size_t i = 0; i < n; ++i) {
    const int st = stretch_of_cell[i];
    if (st >= 0 && stretch_cells[st].size() >= min_cells) {
      owner[i] = st;
      queue.push_back(static_cast<int>(i));
    }
  }
  SpreadOwners(w, h, stretch_of_cell, owner, queue);
  // Short groups with no long neighbour: one new stretch per connected group.
  int next = static_cast<int>(stretch_cells.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (stretch_of_cell[i] >= 0 && owner[i] < 0) {
      owner[i] = next++;
      std::vector<int> q = {static_cast<int>(i)};
      SpreadOwners(w, h, stretch_of_cell, owner, q);
    }
  }
  return owner;
}

// Renumbers the surviving stretches densely, in order of first cell.
void RenumberStretches(const std::vector<int>& owner, std::vector<int>& stretch_of_cell,
                       std::vector<std::vector<int>>& stretch_cells) {
  std::map<int, int> dense;
  std::vector<std::vector<int>> merged;
  for (std::size_t i = 0; i < owner.size(); ++i) {
    if (owner[i] < 0) continue;
    auto it = dense.find(owner[i]);
    if (it == dense.end()) {
      it = dense.emplace(owner[i], static_cast<int>(merged.size())).first;
      merged.emplace_back();
    }
    stretch_of_cell[i] = it->second;
    merged[it->second].push_back(static_cast<int>(i));
  }
  stretch_cells.swap(merged);
}

// Reflectors: a short piece (cells within `half` + 0.5 cells of a random cell) of one in
// `probability` stretches. Both draws are made for every stretch, so that the random sequence
// does not depend on which stretches get one. Returns the number of reflectors.
std::size_t PlaceReflectors(int w, const std::vector<std::vector<int>>& stretch_cells, double half,
                            double probability, std::mt19937& rng,
                            std::uniform_real_distribution<double>& unit,
                            std::vector<std::uint8_t>& reflector) {
  std::size_t count = 0;
  for (const auto& cells : stretch_cells) {
    const bool put = unit(rng) < probability;
    const std::size_t pick =
        std::min(cells.size() - 1, static_cast<std::size_t>(unit(rng) * cells.size()));
    if (!put || cells.size() < 3) continue;
    const int pc = cells[pick] % w, pr = cells[pick] / w;
    for (int k : cells) {
      const double d = std::hypot(k % w - pc, k / w - pr);
      if (d <= half + 0.5) reflector[k] = 1;
    }
    ++count;
  }
  return count;
}

}  // namespace

void FloorplanWorld::BuildAppearance(std::uint32_t seed) {
  const int w = width_, h = height_;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  const std::vector<int> facing = WallFacing(w, h, wall_);
  stretch_of_cell_.assign(n, -1);
  const int cut =
      std::max(1, static_cast<int>(std::lround(options_.stretch_max_length / options_.resolution)));
  std::vector<std::vector<int>> stretch_cells = CutStretches(w, h, facing, cut, stretch_of_cell_);
  // Jagged or staircase walls of scanned plans give many stretches of a few pixels: they take
  // the stretch of the nearest long one (breadth-first over 8-connected wall boundary cells);
  // groups of short ones that touch no long stretch become one stretch each.
  const std::size_t min_cells = static_cast<std::size_t>(
      std::max(1.0, std::round(options_.min_stretch_length / options_.resolution)));
  const std::vector<int> owner = OwnersAfterMerge(w, h, min_cells, stretch_of_cell_, stretch_cells);
  RenumberStretches(owner, stretch_of_cell_, stretch_cells);

  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> hue(0.0, 360.0), sat(0.35, 0.9), val(0.45, 0.95),
      unit(0.0, 1.0);
  const bool realistic = options_.appearance == WallAppearance::kRealistic;
  stretch_rgb_.clear();
  if (realistic) {
    PaintRealistically(facing, stretch_cells, rng);
  } else {
    for (std::size_t k = 0; k < stretch_cells.size(); ++k) {
      const double hh = hue(rng), ss = sat(rng), vv = val(rng);
      stretch_rgb_.push_back(HsvToRgb(hh, ss, vv));
    }
  }
  reflector_.assign(n, 0);
  const double half = 0.5 * options_.reflector_width / options_.resolution;
  reflector_count_ = PlaceReflectors(w, stretch_cells, half, options_.reflector_probability, rng,
                                     unit, reflector_);
  if (realistic) Decorate(facing, stretch_cells, rng);
  // Furniture pieces: one seeded colour per connected piece.
  int pieces = 0;
  const std::vector<int> piece = LabelComponents(w, h, furniture_, pieces);
  const int base = static_cast<int>(stretch_rgb_.size());
  for (int p = 0; p < pieces; ++p) {
    if (realistic) {
      stretch_rgb_.push_back(DrawFurniture(rng));
      continue;
    }
    const double hh = hue(rng), ss = sat(rng), vv = val(rng);
    stretch_rgb_.push_back(HsvToRgb(hh, ss, 0.6 * vv));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (piece[i] >= 0) stretch_of_cell_[i] = base + piece[i];
  }
}

}  // namespace fp
