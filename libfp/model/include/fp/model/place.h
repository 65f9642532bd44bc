// What the lasers say about a place besides its fingerprint (paper §5, after Tapus et al.
// IROS 2004): its topology — corridor, T / + / L intersection, room — and the doors around
// it, each closed, open, or partly open to the left or right, in a direction (front, behind,
// left, right of the robot). A map node keeps one; the POMDP compares them with what is seen.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fp {

enum class PlaceType {
  kUnknown,
  kCorridor,
  kTIntersection,
  kCrossIntersection,
  kLIntersection,
  kRoom
};
/// How many place types say something (all but kUnknown).
inline constexpr int kKnownPlaceTypes = 5;
static_assert(static_cast<int>(PlaceType::kRoom) == kKnownPlaceTypes,
              "kKnownPlaceTypes counts the PlaceType values after kUnknown");

enum class DoorState { kClosed, kOpen, kPartlyOpenLeft, kPartlyOpenRight };

enum class Direction { kFront, kBehind, kLeft, kRight };

struct Door {
  DoorState state = DoorState::kOpen;
  Direction direction = Direction::kFront;
  friend bool operator==(const Door& a, const Door& b) {
    return a.state == b.state && a.direction == b.direction;
  }
};

/// The place type and the doors seen from one pose; no doors = "no door".
struct PlaceDescription {
  PlaceType type = PlaceType::kUnknown;
  std::vector<Door> doors;
  friend bool operator==(const PlaceDescription& a, const PlaceDescription& b) {
    return a.type == b.type && a.doors == b.doors;
  }
};

/// Stable names used in map files and reports: "unknown", "corridor", "T", "+", "L", "room";
/// "closed", "open", "partly_open_left", "partly_open_right"; "front", "behind", "left", "right".
std::string_view PlaceTypeName(PlaceType type);
std::string_view DoorStateName(DoorState state);
std::string_view DirectionName(Direction direction);
std::optional<PlaceType> ParsePlaceType(std::string_view name);
std::optional<DoorState> ParseDoorState(std::string_view name);
std::optional<Direction> ParseDirection(std::string_view name);

/// "open@front,closed@left", or "none" when there are no doors.
std::string FormatDoors(const std::vector<Door>& doors);
/// Inverse of FormatDoors; std::nullopt for a malformed list.
std::optional<std::vector<Door>> ParseDoors(std::string_view text);

}  // namespace fp
