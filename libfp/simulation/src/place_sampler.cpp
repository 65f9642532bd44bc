// Protocol places in rooms (see the header).
#include "fp/simulation/place_sampler.h"

#include <mrpt/config/CConfigFileBase.h>

#include <cmath>
#include <set>
#include <sstream>

#include "fp/common/error.h"

namespace fp {

void PlaceOptions::Validate() const {
  if (!(min_wall_distance >= 0.0) || !std::isfinite(min_wall_distance)) {
    throw Error("[places] min_wall_distance=" + std::to_string(min_wall_distance) +
                ": must be >= 0");
  }
  if (!std::isfinite(heading_deg)) throw Error("[places] heading_deg: must be finite");
}

void PlaceOptions::loadFromConfigFile(const mrpt::config::CConfigFileBase& c,
                                      const std::string& s) {
  min_wall_distance = c.read_double(s, "min_wall_distance", min_wall_distance);
  heading_deg = c.read_double(s, "heading_deg", heading_deg);
  random_heading = c.read_bool(s, "random_heading", random_heading);
  Validate();
}

void PlaceOptions::saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const {
  c.write(s, "min_wall_distance", min_wall_distance);
  c.write(s, "heading_deg", heading_deg);
  c.write(s, "random_heading", random_heading);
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
