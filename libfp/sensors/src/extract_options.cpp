#include "fp/sensors/extract_options.h"

namespace fp {

const OptionTable<ExtractOptions>& ExtractOptions::Table() {
  using O = ExtractOptions;
  static const OptionTable<O> table{{
      EnumerationKey("place_mode", &O::place_mode,
                     {{"frame", PlaceMode::kEveryFrame},
                      {"distance", PlaceMode::kDistance},
                      {"events", PlaceMode::kEvents}}),
      RealKey("place_distance_m", &O::place_distance_m, Above(0)),
      BoolKey("use_laser", &O::use_laser),
      BoolKey("use_camera", &O::use_camera),
      BoolKey("skip_empty", &O::skip_empty),
  }};
  return table;
}

void ExtractOptions::Validate() const {
  Table().Validate(*this);
}

}  // namespace fp
