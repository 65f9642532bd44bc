// What the map's pictures (slam_report.h) and its 3D scene (map_scene.h) draw alike: one colour
// per place type, and the loop closures of a trace.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "fp/model/place.h"
#include "fp/slam/topo_slam.h"

namespace fp {

/// The colour of a place type, red-green-blue.
std::array<std::uint8_t, 3> PlaceTypeRgb(PlaceType type);

/// The near-black of the loop closures: no place type has it.
inline constexpr std::array<std::uint8_t, 3> kLoopClosureRgb{40, 40, 40};

/// A closed loop: the edge `from` → `to` the event drove, `to` being the event's node; `from`
/// is -1 where the trace does not say.
struct LoopClosure {
  int from = -1;
  int to = -1;
};

/// The trace's loop closures. The closing edge starts at the node the robot was last sure of
/// (topo_slam.h); with mapping on, the only way to close a loop, the sure events are those that
/// wrote the map. The trace does not name that node, so it is recovered here.
std::vector<LoopClosure> LoopClosures(const std::vector<EventOutcome>& trace);

}  // namespace fp
