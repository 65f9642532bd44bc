// Protocol places in rooms (see the header).
#include "fp/simulation/place_sampler.h"

#include <cmath>
#include <set>
#include <sstream>

#include "fp/common/error.h"

namespace fp {

const OptionTable<PlaceOptions>& PlaceOptions::Table() {
  using O = PlaceOptions;
  static const OptionTable<O> table{{
      RealKey("min_wall_distance", &O::min_wall_distance, AtLeast(0)),
      RealKey("heading_deg", &O::heading_deg),
      BoolKey("random_heading", &O::random_heading),
      EnumerationKey("room_kind", &O::room_kind,
                     {{"offices", RoomKind::kOffices}, {"any", RoomKind::kAny}}),
      RealKey("office_min_area", &O::office, &OfficeRule::min_area, AtLeast(0)),
      RealKey("office_max_area", &O::office, &OfficeRule::max_area, Above(0)),
      RealKey("office_max_elongation", &O::office, &OfficeRule::max_elongation, AtLeast(1)),
      IntegerKey("office_max_doors", &O::office, &OfficeRule::max_doors, AtLeast(1)),
  }};
  return table;
}

void PlaceOptions::Validate() const {
  Table().Validate(*this);
  Table().RequireAtMost(*this, "office_min_area", "office_max_area");
}

std::vector<int> LargestRooms(const FloorplanWorld& world, int count) {
  const int have = static_cast<int>(world.rooms().size());
  if (count <= 0) throw Error("--rooms " + std::to_string(count) + ": must be > 0");
  if (count > have) {
    throw Error("--rooms " + std::to_string(count) + ": the world has only " +
                std::to_string(have) + " rooms (of at least min_room_area)");
  }
  std::vector<int> ids(count);
  for (int i = 0; i < count; ++i) ids[i] = i;
  return ids;
}

std::vector<int> ParseRoomIds(const FloorplanWorld& world, const std::string& list,
                              const std::string& what) {
  std::vector<int> ids;
  std::stringstream ss(list);
  std::string item;
  const int have = static_cast<int>(world.rooms().size());
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    int id = -1;
    try {
      id = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size()) {
      throw Error(what + ": '" + item + "' is not a room id (an integer)");
    }
    if (id < 0 || id >= have) {
      throw Error(what + ": room " + std::to_string(id) + " does not exist (ids 0.." +
                  std::to_string(have - 1) + ")");
    }
    ids.push_back(id);
  }
  if (ids.empty()) throw Error(what + ": empty list");
  return ids;
}

std::vector<Place> SamplePlaces(const FloorplanWorld& world, const std::vector<int>& rooms,
                                int per_room, const PlaceOptions& o, std::mt19937& rng) {
  if (per_room <= 0) throw Error("--places " + std::to_string(per_room) + ": must be > 0");
  std::vector<Place> places;
  std::uniform_real_distribution<double> heading(-M_PI, M_PI);
  const auto& clearance = world.clearance();
  for (int room : rooms) {
    std::vector<int> cells;
    for (int i = 0; i < world.width() * world.height(); ++i) {
      if (world.RoomOfCell(i) == room && clearance[i] >= o.min_wall_distance) cells.push_back(i);
    }
    if (cells.empty()) {
      throw Error("room " + std::to_string(room) + ": no place at min_wall_distance=" +
                  std::to_string(o.min_wall_distance) + " m from every wall");
    }
    std::uniform_int_distribution<std::size_t> pick(0, cells.size() - 1);
    std::set<int> used;
    for (int k = 0; k < per_room; ++k) {
      int cell = cells[pick(rng)];
      for (int tries = 0; tries < 100 && used.count(cell) && used.size() < cells.size(); ++tries) {
        cell = cells[pick(rng)];
      }
      used.insert(cell);
      Place p;
      p.room = room;
      p.index = k;
      world.CellCentre(cell % world.width(), cell / world.width(), p.pose.x, p.pose.y);
      const double h = heading(rng);  // drawn in both cases: heading mode does not shift cells
      p.pose.phi = o.random_heading ? h : o.heading_deg * M_PI / 180.0;
      places.push_back(p);
    }
  }
  return places;
}

}  // namespace fp
