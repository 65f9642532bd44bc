#include "fp/model/uncertainty.h"

#include <mrpt/config/CConfigFileBase.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "fp/common/error.h"
#include "fp/common/ini_value.h"

namespace fp {

double UncertaintyBounds::Evaluate(double value) const {
  if (value <= low_bound) return min_u;
  if (value >= high_bound) return max_u;
  return min_u + (value - low_bound) / (high_bound - low_bound) * (max_u - min_u);
}

bool UncertaintyBounds::IsValid() const {
  return std::isfinite(low_bound) && std::isfinite(high_bound) && low_bound < high_bound &&
         min_u >= 0.0 && min_u <= max_u && max_u <= 1.0;
}

double UncertaintyModel::ForFeature(char symbol, double value) const {
  if (!IsValidSymbol(symbol)) {
    throw Error(std::string("uncertainty: symbol '") + symbol + "' is not in the alphabet");
  }
  const FeatureType type = TypeOf(symbol);
  if (const UncertaintyBounds* b = BoundsFor(type)) return b->Evaluate(value);
  switch (type) {
    case FeatureType::kBeacon:
      return beacon_u;
    case FeatureType::kEmptySpace:
      return Empty(value);
    default:
      break;
  }
  throw Error("uncertainty: a virtual feature 'f' takes the mean of its corner and edge");
}

double UncertaintyModel::Empty(double gap_radians) const {
  const double gap_deg = gap_radians * 180.0 / M_PI;
  return empty_max_u * std::clamp(gap_deg / empty_gap_for_max_deg, 0.0, 1.0);
}

const UncertaintyBounds* UncertaintyModel::BoundsFor(FeatureType type) const {
  switch (type) {
    case FeatureType::kVerticalEdge:
      return &edge;
    case FeatureType::kHue:
      return &hue;
    case FeatureType::kCorner:
    case FeatureType::kSegmentEnd:
      return &corner;
    default:
      return nullptr;
  }
}

UncertaintyBounds* UncertaintyModel::BoundsFor(FeatureType type) {
  return const_cast<UncertaintyBounds*>(std::as_const(*this).BoundsFor(type));
}

void UncertaintyModel::Validate() const {
  const auto check = [](const UncertaintyBounds& b, const char* prefix) {
    if (!b.IsValid()) {
      throw Error(std::string("[uncertainty] ") + prefix +
                  "_low_bound=" + std::to_string(b.low_bound) + " " + prefix +
                  "_high_bound=" + std::to_string(b.high_bound) + " " + prefix +
                  "_min=" + std::to_string(b.min_u) + " " + prefix +
                  "_max=" + std::to_string(b.max_u) + ": need low < high and 0 <= min <= max <= 1");
    }
  };
  check(edge, "edge");
  check(hue, "hue");
  check(corner, "corner");
  if (!(beacon_u >= 0.0 && beacon_u <= 1.0)) {
    throw Error("[uncertainty] beacon_u=" + std::to_string(beacon_u) + ": must be in [0, 1]");
  }
  if (!(empty_gap_for_max_deg > 0.0)) {
    throw Error("[uncertainty] empty_gap_for_max_deg=" + std::to_string(empty_gap_for_max_deg) +
                ": must be > 0");
  }
  if (!(empty_max_u >= 0.0 && empty_max_u <= 1.0)) {
    throw Error("[uncertainty] empty_max_u=" + std::to_string(empty_max_u) + ": must be in [0, 1]");
  }
}

namespace {
void LoadBounds(const mrpt::config::CConfigFileBase& c, const std::string& s, const char* prefix,
                UncertaintyBounds& b) {
  const std::string p(prefix);
  b.low_bound = c.read_double(s, p + "_low_bound", b.low_bound);
  b.high_bound = c.read_double(s, p + "_high_bound", b.high_bound);
  b.min_u = c.read_double(s, p + "_min", b.min_u);
  b.max_u = c.read_double(s, p + "_max", b.max_u);
}
void SaveBounds(mrpt::config::CConfigFileBase& c, const std::string& s, const char* prefix,
                const UncertaintyBounds& b) {
  const std::string p(prefix);
  WriteExactDouble(c, s, p + "_low_bound", b.low_bound);
  WriteExactDouble(c, s, p + "_high_bound", b.high_bound);
  WriteExactDouble(c, s, p + "_min", b.min_u);
  WriteExactDouble(c, s, p + "_max", b.max_u);
}
}  // namespace

void UncertaintyModel::loadFromConfigFile(const mrpt::config::CConfigFileBase& c,
                                          const std::string& s) {
  LoadBounds(c, s, "edge", edge);
  LoadBounds(c, s, "hue", hue);
  LoadBounds(c, s, "corner", corner);
  beacon_u = c.read_double(s, "beacon_u", beacon_u);
  empty_gap_for_max_deg = c.read_double(s, "empty_gap_for_max_deg", empty_gap_for_max_deg);
  empty_max_u = c.read_double(s, "empty_max_u", empty_max_u);
  Validate();
}

void UncertaintyModel::saveToConfigFile(mrpt::config::CConfigFileBase& c,
                                        const std::string& s) const {
  SaveBounds(c, s, "edge", edge);
  SaveBounds(c, s, "hue", hue);
  SaveBounds(c, s, "corner", corner);
  WriteExactDouble(c, s, "beacon_u", beacon_u);
  WriteExactDouble(c, s, "empty_gap_for_max_deg", empty_gap_for_max_deg);
  WriteExactDouble(c, s, "empty_max_u", empty_max_u);
}

}  // namespace fp
