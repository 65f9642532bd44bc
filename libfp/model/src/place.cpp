#include "fp/model/place.h"

#include <array>
#include <utility>

namespace fp {
namespace {

constexpr std::array<std::pair<PlaceType, std::string_view>, 6> kTypes = {{
    {PlaceType::kUnknown, "unknown"},
    {PlaceType::kCorridor, "corridor"},
    {PlaceType::kTIntersection, "T"},
    {PlaceType::kCrossIntersection, "+"},
    {PlaceType::kLIntersection, "L"},
    {PlaceType::kRoom, "room"},
}};
constexpr std::array<std::pair<DoorState, std::string_view>, 4> kStates = {{
    {DoorState::kClosed, "closed"},
    {DoorState::kOpen, "open"},
    {DoorState::kPartlyOpenLeft, "partly_open_left"},
    {DoorState::kPartlyOpenRight, "partly_open_right"},
}};
constexpr std::array<std::pair<Direction, std::string_view>, 4> kDirections = {{
    {Direction::kFront, "front"},
    {Direction::kBehind, "behind"},
    {Direction::kLeft, "left"},
    {Direction::kRight, "right"},
}};

template <typename E, std::size_t N>
std::string_view NameOf(const std::array<std::pair<E, std::string_view>, N>& table, E value) {
  for (const auto& [v, name] : table) {
    if (v == value) return name;
  }
  return "?";
}

template <typename E, std::size_t N>
std::optional<E> ValueOf(const std::array<std::pair<E, std::string_view>, N>& table,
                         std::string_view name) {
  for (const auto& [v, n] : table) {
    if (n == name) return v;
  }
  return std::nullopt;
}

}  // namespace

std::string_view PlaceTypeName(PlaceType t) {
  return NameOf(kTypes, t);
}
std::string_view DoorStateName(DoorState s) {
  return NameOf(kStates, s);
}
std::string_view DirectionName(Direction d) {
  return NameOf(kDirections, d);
}
std::optional<PlaceType> ParsePlaceType(std::string_view n) {
  return ValueOf(kTypes, n);
}
std::optional<DoorState> ParseDoorState(std::string_view n) {
  return ValueOf(kStates, n);
}
std::optional<Direction> ParseDirection(std::string_view n) {
  return ValueOf(kDirections, n);
}

std::string FormatDoors(const std::vector<Door>& doors) {
  if (doors.empty()) return "none";
  std::string out;
  for (std::size_t i = 0; i < doors.size(); ++i) {
    if (i) out.push_back(',');
    out += std::string(DoorStateName(doors[i].state)) + "@" +
           std::string(DirectionName(doors[i].direction));
  }
  return out;
}

std::optional<std::vector<Door>> ParseDoors(std::string_view text) {
  std::vector<Door> doors;
  if (text == "none") return doors;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string_view item = text.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    const std::size_t at = item.find('@');
    if (at == std::string_view::npos) return std::nullopt;
    const auto state = ParseDoorState(item.substr(0, at));
    const auto direction = ParseDirection(item.substr(at + 1));
    if (!state || !direction) return std::nullopt;
    doors.push_back({*state, *direction});
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return doors;
}

}  // namespace fp
