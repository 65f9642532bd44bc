// The paper's evaluation protocol (Tapus et al. 2004, §6, Table 1): a number of rooms (offices by
// default: room_kind.h), and in each room a number of places where the robot takes a fingerprint.
// Places are seeded random cells of the room that keep a minimum distance to every wall
// (collision-free for a robot of that radius); the heading is fixed or uniformly random.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "fp/common/option_table.h"
#include "fp/simulation/floorplan_world.h"
#include "fp/simulation/room_kind.h"

namespace fp {

/// Place sampling parameters; INI section [places].
struct PlaceOptions : public TableOptions<PlaceOptions> {
  static constexpr const char* kSection = "places";
  double min_wall_distance = 0.4;  ///< min_wall_distance: clearance of every place (m)
  double heading_deg = 0.0;        ///< heading_deg: fixed heading in the map frame (degrees)
  bool random_heading = false;     ///< random_heading: uniform heading instead of heading_deg
  /// room_kind: which rooms `--rooms N` draws from: offices (OfficeRule, seeded) or any (the
  /// N largest)
  RoomKind room_kind = RoomKind::kOffices;
  /// office_min_area, office_max_area, office_max_elongation, office_max_doors: the rule
  OfficeRule office;

  /// Throws fp::Error naming the first invalid key.
  void Validate() const;
  /// Its INI keys, which TableOptions loads strictly and saves exactly.
  static const OptionTable<PlaceOptions>& Table();
};

/// One place of the protocol.
struct Place {
  int room = -1;  ///< room id
  int index = 0;  ///< place index within its room (0-based)
  Pose2D pose;    ///< map frame
};

/// The ids of the `count` largest rooms (ids 0..count−1). Throws fp::Error if count <= 0 or the
/// world has fewer rooms (the message says how many it has).
std::vector<int> LargestRooms(const FloorplanWorld& world, int count);

/// Parses a comma-separated id list ("3,5,8") and checks every id exists; throws fp::Error
/// naming `what` (e.g. "--room-ids") and the bad entry.
std::vector<int> ParseRoomIds(const FloorplanWorld& world, const std::string& list,
                              const std::string& what);

/// `per_room` places in each room of `rooms` (room-major order), drawn from `rng`. Distinct
/// cells while the room has enough. Throws fp::Error if a room has no cell with the clearance.
std::vector<Place> SamplePlaces(const FloorplanWorld& world, const std::vector<int>& rooms,
                                int per_room, const PlaceOptions& options, std::mt19937& rng);

}  // namespace fp
