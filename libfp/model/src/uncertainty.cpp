#include "fp/model/uncertainty.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "fp/common/error.h"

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

const OptionTable<UncertaintyModel>& UncertaintyModel::Table() {
  using M = UncertaintyModel;
  using B = UncertaintyBounds;
  const OptionRange u = Interval('[', 0, 1, ']');
  static const OptionTable<M> table{{
      RealKey("edge_low_bound", &M::edge, &B::low_bound),
      RealKey("edge_high_bound", &M::edge, &B::high_bound),
      RealKey("edge_min", &M::edge, &B::min_u, u),
      RealKey("edge_max", &M::edge, &B::max_u, u),
      RealKey("hue_low_bound", &M::hue, &B::low_bound),
      RealKey("hue_high_bound", &M::hue, &B::high_bound),
      RealKey("hue_min", &M::hue, &B::min_u, u),
      RealKey("hue_max", &M::hue, &B::max_u, u),
      RealKey("corner_low_bound", &M::corner, &B::low_bound),
      RealKey("corner_high_bound", &M::corner, &B::high_bound),
      RealKey("corner_min", &M::corner, &B::min_u, u),
      RealKey("corner_max", &M::corner, &B::max_u, u),
      RealKey("beacon_u", &M::beacon_u, u),
      RealKey("empty_gap_for_max_deg", &M::empty_gap_for_max_deg, Above(0)),
      RealKey("empty_max_u", &M::empty_max_u, u),
  }};
  return table;
}

void UncertaintyModel::Validate() const {
  Table().Validate(*this);
  // UncertaintyBounds::IsValid(): low < high and min <= max, besides the ranges.
  for (const char* type : {"edge", "hue", "corner"}) {
    const std::string t(type);
    Table().RequireBelow(*this, t + "_low_bound", t + "_high_bound");
    Table().RequireAtMost(*this, t + "_min", t + "_max");
  }
}

}  // namespace fp
