// Which rooms the places protocol samples. The paper's Table 1 (Tapus et al. 2004, §6) was run
// in "seven offices at 11 different places"; a plan's largest rooms are corridors and halls
// instead, where a fingerprint sees other things (long parallel walls, many doors). So a room
// is measured — area, elongation, doorways — and an *office* is a closed room of office size,
// compact, with few doors (OfficeRule; docs/design.md "Data and evaluation", "Offices").
//
// Doorways are the ground-truth segmentation's closing lines: cells free in the plan but closed
// in the rooms image (FloorplanWorld::IsDoorway). Without a rooms image no room has a doorway,
// so none is an office.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "fp/simulation/floorplan_world.h"

namespace fp {

/// Which rooms `--rooms N` draws from.
enum class RoomKind {
  kOffices,  ///< N office-like rooms (OfficeRule), drawn from the seed
  kAny,      ///< the N largest rooms, whatever they are
};

/// The measurements of one room that tell an office from a corridor or a hall.
struct RoomShape {
  int room = -1;            ///< room id
  double area = 0.0;        ///< m²
  double width = 0.0;       ///< diameter of the largest disc inside the room (m)
  double elongation = 0.0;  ///< area / width²: L/W for an L×W rectangle, total length / width
                            ///< for an L-shaped or ring corridor (which minAreaRect would miss)
  int doors = 0;            ///< doorways (8-connected closing-line pieces) that touch the room
};

/// An office: area in [min_area, max_area], elongation <= max_elongation, doors in
/// [1, max_doors]. The defaults separate the real floor plans' offices from their corridors
/// (elongation >= 6, 5 doors or more) and halls (> 40 m²): see docs/design.md "Offices".
struct OfficeRule {
  double min_area = 6.0;        ///< m²: smaller are cupboards, lifts, toilets
  double max_area = 40.0;       ///< m²: larger are halls, labs, meeting rooms
  double max_elongation = 3.0;  ///< corridors are long and narrow
  int max_doors = 3;            ///< corridors and halls have many; offices one, or a connecting one
};

/// Every room's shape, by room id.
std::vector<RoomShape> MeasureRooms(const FloorplanWorld& world);

/// Whether `shape` is an office by `rule`.
bool IsOffice(const RoomShape& shape, const OfficeRule& rule);

/// The ids of the rooms that are offices by `rule` (ascending).
std::vector<int> OfficeRooms(const FloorplanWorld& world, const OfficeRule& rule);

/// The `count` rooms of the places protocol: kAny the `count` largest (LargestRooms); kOffices
/// `count` offices drawn without replacement from `rng` (ascending ids: the same seed gives the
/// same offices). Throws fp::Error if count <= 0, or naming `plan` and how many rooms qualify
/// when fewer than `count` do.
std::vector<int> ChooseRooms(const FloorplanWorld& world, int count, RoomKind kind,
                             const OfficeRule& rule, const std::string& plan, std::mt19937& rng);

}  // namespace fp
