// A tour through a building for the SLAM runs (paper §5: the robot maps while it drives, and
// closes loops when it recognises a place). The tour visits the rooms in a greedy
// nearest-next order — each room's goal is its cell farthest from the walls — and then visits
// the first `revisits` rooms again, so the trajectory contains loops. Legs are planned with A*
// on the 8-connected free cells that keep `clearance` from walls, with a cost that prefers the
// middle of corridors and doorways; the path is smoothed and sampled every `step` metres.
#pragma once

#include <string>
#include <vector>

#include "fp/common/option_table.h"
#include "fp/simulation/floorplan_world.h"

namespace fp {

/// Tour parameters; INI section [path].
/// The most frames a tour may take: a tour's length over its step (a step of 1e-6 m, or a plan
/// at --resolution 1e6 m per pixel, asks for more poses than memory holds).
inline constexpr double kMaxTourFrames = 100000;

struct TourOptions : public TableOptions<TourOptions> {
  static constexpr const char* kSection = "path";
  double step = 1.0;       ///< step: metres travelled between two observations (>= 0.01)
  double clearance = 0.3;  ///< clearance: minimum distance of the path to walls (m)
  double comfort = 1.0;    ///< comfort: closer than this to a wall costs extra (m)
  double wall_cost = 3.0;  ///< wall_cost: extra cost factor next to a wall
  double smoothing = 0.5;  ///< smoothing: moving-average half window along the path (m)
  int revisits = 2;        ///< revisits: rooms visited again at the end (loops; >= 1)
  int max_rooms = 0;       ///< max_rooms: rooms in the tour, 0 = every reachable room

  /// Throws fp::Error naming the first invalid key.
  void Validate() const;
  /// Its INI keys, which TableOptions loads strictly and saves exactly.
  static const OptionTable<TourOptions>& Table();
};

/// A planned tour: poses every `step` metres, and the rooms in visiting order.
struct Tour {
  std::vector<Pose2D> poses;
  std::vector<int> room_order;  ///< includes the revisited rooms at the end
  double length = 0.0;          ///< metres
};

/// Plans a tour through `rooms` (empty: every room whose goal is reachable from room 0, capped
/// by max_rooms). Throws fp::Error if fewer than two rooms are reachable with the clearance.
Tour PlanTour(const FloorplanWorld& world, const std::vector<int>& rooms,
              const TourOptions& options);

}  // namespace fp
