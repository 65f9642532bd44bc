#include "fp/report/map_drawing.h"

namespace fp {

std::array<std::uint8_t, 3> PlaceTypeRgb(PlaceType type) {
  switch (type) {
    case PlaceType::kCorridor:
      return {0, 120, 200};
    case PlaceType::kTIntersection:
      return {0, 160, 0};
    case PlaceType::kCrossIntersection:
      return {200, 120, 0};
    case PlaceType::kLIntersection:
      return {160, 0, 160};
    case PlaceType::kRoom:
      return {200, 0, 0};
    case PlaceType::kUnknown:
      break;
  }
  return {120, 120, 120};
}

std::vector<LoopClosure> LoopClosures(const std::vector<EventOutcome>& trace) {
  std::vector<LoopClosure> out;
  int last_written = -1;
  for (const EventOutcome& o : trace) {
    if (o.loop_closure && o.best_node >= 0) out.push_back({last_written, o.best_node});
    if (o.map_written) last_written = o.best_node;
  }
  return out;
}

}  // namespace fp
