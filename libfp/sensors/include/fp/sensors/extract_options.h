// Options of the extraction as a whole (INI section [extract]): which sensors are used and which
// frames of a rawlog become places (paper §5: fingerprints are taken at places along the path).
#pragma once

#include <string>

#include "fp/common/option_table.h"

namespace fp {

/// Which frames of a rawlog become places (place_event_source.h).
enum class PlaceMode { kEveryFrame, kDistance, kEvents };

/// INI section [extract].
struct ExtractOptions : public TableOptions<ExtractOptions> {
  static constexpr const char* kSection = "extract";
  /// "frame": one fingerprint per sensory frame; "distance": one per place event, the first
  /// frame and then each frame whose odometry moved place_distance_m from the last event
  /// (frames without odometry are then all places); "events": topo-slam's place events
  /// ([events], place_events.h).
  PlaceMode place_mode = PlaceMode::kEveryFrame;
  double place_distance_m = 1.0;
  bool use_laser = true;
  bool use_camera = true;
  /// Frames whose fingerprint has no feature are skipped (else written as empty fingerprints).
  bool skip_empty = false;

  /// Throws fp::Error naming the key of an invalid value.
  void Validate() const;
  /// Its INI keys, which TableOptions loads strictly and saves exactly.
  static const OptionTable<ExtractOptions>& Table();
};

}  // namespace fp
