#include "fp/sensors/extract_options.h"

#include <mrpt/config/CConfigFileBase.h>

#include <cmath>

#include "fp/common/error.h"

namespace fp {

const char* PlaceModeName(PlaceMode mode) {
  switch (mode) {
    case PlaceMode::kEveryFrame:
      return "frame";
    case PlaceMode::kDistance:
      return "distance";
    case PlaceMode::kEvents:
      return "events";
  }
  return "frame";
}

void ExtractOptions::Validate() const {
  if (!(place_distance_m > 0.0) || !std::isfinite(place_distance_m)) {
    throw Error("[extract] place_distance_m=" + std::to_string(place_distance_m) + ": must be > 0");
  }
}

void ExtractOptions::loadFromConfigFile(const mrpt::config::CConfigFileBase& c,
                                        const std::string& s) {
  const std::string mode = c.read_string(s, "place_mode", PlaceModeName(place_mode));
  if (mode == "frame") {
    place_mode = PlaceMode::kEveryFrame;
  } else if (mode == "distance") {
    place_mode = PlaceMode::kDistance;
  } else if (mode == "events") {
    place_mode = PlaceMode::kEvents;
  } else {
    throw Error("[extract] place_mode=" + mode + ": use frame, distance or events");
  }
  place_distance_m = c.read_double(s, "place_distance_m", place_distance_m);
  use_laser = c.read_bool(s, "use_laser", use_laser);
  use_camera = c.read_bool(s, "use_camera", use_camera);
  skip_empty = c.read_bool(s, "skip_empty", skip_empty);
  Validate();
}

void ExtractOptions::saveToConfigFile(mrpt::config::CConfigFileBase& c,
                                      const std::string& s) const {
  c.write(s, "place_mode", std::string(PlaceModeName(place_mode)));
  c.write(s, "place_distance_m", place_distance_m);
  c.write(s, "use_laser", use_laser);
  c.write(s, "use_camera", use_camera);
  c.write(s, "skip_empty", skip_empty);
}

}  // namespace fp
