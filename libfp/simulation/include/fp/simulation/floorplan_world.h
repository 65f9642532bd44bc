// A simulated building made from a real floor-plan image: the occupancy the lasers and the camera
// are cast against, the ground-truth rooms, and a seeded appearance (wall colours, reflectors).
//
// The paper's robot (Tapus et al. 2004, §2) perceives corners and reflectors with two lasers and
// vertical edges and hue patches with a panoramic camera. To make those features appear where a
// real building would have them, walls are cut into *stretches* — maximal 8-connected runs of wall
// pixels facing the same way (N/E/S/W) — and each stretch gets its own seeded colour. A corner or
// a door frame ends a stretch, so it becomes a colour change (a vertical edge) exactly where the
// laser sees a corner. Long stretches are cut every `stretch_max_length` metres; stretches shorter
// than `min_stretch_length` (jagged scanned walls, staircase diagonals) merge into a neighbour.
// Reflectors (beacons, 'b') are a seeded sparse set of short wall pieces. Same image + same seed →
// same world. That is the flat appearance; the realistic one (WallAppearance::kRealistic,
// realistic_appearance.cpp) paints each room with one colour measured on real photos, lights
// each facing differently (so corners stay edges) and hangs decorations on the walls. See
// docs/design.md "Features and fingerprints" and "Data and evaluation".
//
// Frame: the map origin is the image's bottom-left corner; x to the right, y up; cell (col, row)
// with row 0 at the top of the image covers x in [col·res, (col+1)·res), y in
// [(H−1−row)·res, (H−row)·res).
#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "fp/common/option_table.h"
#include "fp/common/pose.h"

namespace fp {

/// How the walls look to the camera.
enum class WallAppearance {
  kFlat,       ///< every wall stretch its own random saturated colour (distinct, unrealistic)
  kRealistic,  ///< rooms painted as real ones, posters, door frames, windows (wall_palette.h)
};

/// The world's parameters; INI section [world].
struct WorldOptions : public TableOptions<WorldOptions> {
  static constexpr const char* kSection = "world";
  double resolution = 0.05;          ///< resolution: metres per pixel (> 0)
  int free_threshold = 250;          ///< free_threshold: grey >= this is free, darker is occupied
  double min_room_area = 1.0;        ///< min_room_area: free regions smaller (m²) are no room
  double stretch_max_length = 4.0;   ///< stretch_max_length: wall stretches cut every (m)
  double min_stretch_length = 0.25;  ///< min_stretch_length: shorter ones merge into a neighbour
  double reflector_probability = 0.08;  ///< reflector_probability: per stretch, one reflector
  double reflector_width = 0.10;        ///< reflector_width: reflector size along the wall (m)
  double furniture_height = 0.8;        ///< furniture_height: height of changed-plan obstacles (m)
  double person_radius = 0.25;          ///< person_radius: moving occluders' radius (m)
  WallAppearance appearance = WallAppearance::kFlat;  ///< appearance: flat or realistic
  double poster_probability = 0.45;  ///< poster_probability: realistic, per stretch, one poster
  double window_probability = 0.5;   ///< window_probability: realistic, per exterior stretch
  double door_height = 2.05;         ///< door_height: realistic, door frames' height (m)

  /// Throws fp::Error naming the first invalid key.
  void Validate() const;
  /// Its INI keys, which TableOptions loads strictly and saves exactly.
  static const OptionTable<WorldOptions>& Table();
};

/// One ground-truth room: a connected free region of the rooms image.
struct Room {
  int id = 0;                   ///< stable id: rooms sorted by area (desc), then first pixel
  std::size_t pixels = 0;       ///< area in pixels
  double area = 0.0;            ///< area in m²
  std::size_t first_pixel = 0;  ///< row-major index of its first pixel
};

/// What a cast ray hit.
struct RayHit {
  double range = 0.0;  ///< distance to the hit (m); == max_range when nothing was hit
  bool hit = false;    ///< false: nothing within max_range
  int cell = -1;       ///< row-major index of the hit cell, -1 for a person or no hit
  int person = -1;     ///< index of the hit person (moving occluder), -1 otherwise
};

/// Something on a wall that the camera sees over part of its height (realistic appearance): a
/// poster or picture, a window, a door frame.
struct Decoration {
  std::array<std::uint8_t, 3> rgb{{0, 0, 0}};
  double bottom = 0.0;  ///< above the floor (m)
  double top = 0.0;     ///< above the floor (m)
};

/// A moving occluder (a person): a disc in the map frame.
struct Person {
  double x = 0.0;
  double y = 0.0;
  std::array<std::uint8_t, 3> rgb{{0, 0, 0}};
};

/// 4-connected components of the cells where `mask` (row-major, width × height) is non-zero:
/// labels 0..count−1 in order of first cell, −1 elsewhere.
std::vector<int> LabelComponents(int width, int height, const std::vector<std::uint8_t>& mask,
                                 int& count);

/// The largest floor plan read (pixels; 5000x5000): the world keeps about 40 bytes a pixel (the
/// plan, its rooms, clearance and wall maps), so this fits in 1 GB; the real floor plans have
/// at most 1.7 million.
inline constexpr std::int64_t kMaxPlanPixels = 25'000'000;

class FloorplanWorld {
 public:
  /// Loads the plan `floorplan` (any image OpenCV reads; grey >= free_threshold is free). If
  /// `rooms_image` is not empty, rooms are its connected free regions (same size as the plan
  /// required); otherwise rooms are the plan's own connected free regions. If `changed_plan` is
  /// not empty, its extra occupied pixels (furniture) are obstacles for the sensors while rooms
  /// and wall appearance stay those of `floorplan`. `seed` fixes the appearance. Throws fp::Error
  /// naming the file for a missing/unreadable image, a size mismatch or an image with no free
  /// space, and for invalid options. If `wall_colours` is not empty, it is a colour image of the
  /// plan's size: every wall pixel whose colour there is not a grey (R, G, B not all equal)
  /// takes that colour instead of its stretch's seeded one ("colours given in a file").
  FloorplanWorld(const std::string& floorplan, const std::string& rooms_image,
                 const std::string& changed_plan, const WorldOptions& options, std::uint32_t seed,
                 const std::string& wall_colours = "");

  /// A world from an occupancy raster (row-major, 1 = occupied, row 0 at the top) and a room
  /// label raster (-1 = none; labels need not be stable ids, they are renumbered). For tests.
  FloorplanWorld(int width, int height, const std::vector<std::uint8_t>& occupied,
                 const std::vector<int>& room_labels, const WorldOptions& options,
                 std::uint32_t seed);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return options_.resolution; }
  const WorldOptions& options() const { return options_; }

  /// True if the cell is inside the image and occupied by a wall or (changed plan) furniture.
  bool IsOccupied(int col, int row) const;
  /// The cell containing map point (x, y); false if outside the image.
  bool CellOf(double x, double y, int& col, int& row) const;
  /// Centre of a cell in the map frame.
  void CellCentre(int col, int row, double& x, double& y) const;

  /// Rooms sorted by id (0 = largest).
  const std::vector<Room>& rooms() const { return rooms_; }
  /// Room id at map point (x, y); -1 outside every room (walls, doorways, small regions).
  int RoomAt(double x, double y) const;
  /// Room id of a cell (row-major index); -1 if none.
  int RoomOfCell(int index) const { return room_of_cell_[index]; }
  /// True if the cell is free in the plan but in no region of the rooms image: a doorway's
  /// closing line of the ground-truth segmentation (in the raster constructor: a free cell
  /// labelled −1). Without a rooms image no cell is.
  bool IsDoorway(int index) const { return doorway_[index] != 0; }
  /// Distance (m) from the centre of each cell to the nearest occupied cell (0 on occupied).
  const std::vector<float>& clearance() const { return clearance_; }

  /// Casts a ray from (x, y) in direction `angle` (map frame) through the grid (exact cell
  /// traversal) and through `people`; returns the first hit within `max_range`. A ray leaving
  /// the image hits nothing. `see_furniture` = false looks over the changed plan's furniture.
  RayHit CastRay(double x, double y, double angle, double max_range,
                 const std::vector<Person>& people = {}, bool see_furniture = true) const;

  /// Colour (R, G, B) of the wall stretch of a hit cell; furniture cells get their piece's colour.
  std::array<std::uint8_t, 3> CellColour(int cell) const;
  /// The decoration on a wall cell (realistic appearance), or nullptr.
  const Decoration* DecorationAt(int cell) const {
    return cell >= 0 && !decoration_of_cell_.empty() && decoration_of_cell_[cell] >= 0
               ? &decorations_[decoration_of_cell_[cell]]
               : nullptr;
  }
  /// True if the hit cell lies on a reflector.
  bool IsReflector(int cell) const { return cell >= 0 && reflector_[cell] != 0; }
  /// True if the cell is furniture from the changed plan (lower than the walls).
  bool IsFurniture(int cell) const { return cell >= 0 && furniture_[cell] != 0; }
  /// Number of wall stretches (distinct wall colours) and of reflectors.
  std::size_t stretch_count() const { return stretch_rgb_.size(); }
  std::size_t reflector_count() const { return reflector_count_; }

  /// `count` people at seeded random free places 1..4 m from the robot with clearance >= their
  /// radius, from the robot at (`robot_x`, `robot_y`); `frame` varies their positions from frame to
  /// frame (same seed and frame → same people). Empty if there is no room for them.
  std::vector<Person> PeopleFor(int count, std::uint32_t seed, int frame, double robot_x,
                                double robot_y) const;

 private:
  void Build(const std::vector<int>& room_labels, std::uint32_t seed);
  void BuildRooms(const std::vector<int>& labels);
  void BuildAppearance(std::uint32_t seed);
  // Realistic appearance (realistic_appearance.cpp): paint per room, posters, frames, windows.
  void PaintRealistically(const std::vector<int>& facing,
                          const std::vector<std::vector<int>>& stretch_cells, std::mt19937& rng);
  void Decorate(const std::vector<int>& facing, const std::vector<std::vector<int>>& stretch_cells,
                std::mt19937& rng);

  WorldOptions options_;
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> wall_;       // occupied in the base plan
  std::vector<std::uint8_t> furniture_;  // occupied only in the changed plan
  std::vector<int> room_of_cell_;
  std::vector<std::uint8_t> doorway_;  // free in the plan, closed in the rooms image
  std::vector<Room> rooms_;
  std::vector<float> clearance_;
  std::vector<int> stretch_of_cell_;  // -1 for non-boundary cells
  std::vector<std::array<std::uint8_t, 3>> stretch_rgb_;
  std::vector<std::uint8_t> reflector_;
  std::vector<int> decoration_of_cell_;  // empty for the flat appearance
  std::vector<Decoration> decorations_;
  std::vector<std::array<std::uint8_t, 3>> painted_;  // wall_colours image; empty if none
  std::vector<std::uint8_t> is_painted_;
  std::size_t reflector_count_ = 0;
};

}  // namespace fp
