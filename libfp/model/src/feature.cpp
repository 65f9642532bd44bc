#include "fp/model/feature.h"

#include <cmath>

namespace fp {
namespace {

constexpr std::string_view kAlphabet = "vABCDEFGHIJKLMNOPcebfn";
static_assert(kAlphabet.size() == kSymbolCount);

// Symbol → dense index, -1 for symbols outside the alphabet. Built once at compile time so
// that cost-table look-ups in the matchers' inner loops are a single load.
constexpr std::array<std::int8_t, 256> MakeIndexTable() {
  std::array<std::int8_t, 256> table{};
  for (auto& t : table) t = -1;
  for (std::size_t i = 0; i < kAlphabet.size(); ++i) {
    table[static_cast<unsigned char>(kAlphabet[i])] = static_cast<std::int8_t>(i);
  }
  return table;
}
constexpr auto kIndexTable = MakeIndexTable();

}  // namespace

bool IsValidSymbol(char symbol) {
  return kIndexTable[static_cast<unsigned char>(symbol)] >= 0;
}

int SymbolIndex(char symbol) {
  return kIndexTable[static_cast<unsigned char>(symbol)];
}

char SymbolAt(int index) {
  return kAlphabet[static_cast<std::size_t>(index)];
}

FeatureType TypeOf(char symbol) {
  if (symbol >= 'A' && symbol <= 'P') return FeatureType::kHue;
  switch (symbol) {
    case 'v':
      return FeatureType::kVerticalEdge;
    case 'c':
      return FeatureType::kCorner;
    case 'e':
      return FeatureType::kSegmentEnd;
    case 'b':
      return FeatureType::kBeacon;
    case 'f':
      return FeatureType::kVirtual;
    default:
      return FeatureType::kEmptySpace;
  }
}

Modality ModalityOf(char symbol) {
  switch (TypeOf(symbol)) {
    case FeatureType::kVerticalEdge:
    case FeatureType::kHue:
      return Modality::kCamera;
    case FeatureType::kCorner:
    case FeatureType::kSegmentEnd:
    case FeatureType::kBeacon:
      return Modality::kLaser;
    case FeatureType::kVirtual:
      return Modality::kFused;
    case FeatureType::kEmptySpace:
      break;
  }
  return Modality::kEmptySpace;
}

std::optional<int> HueBin(char symbol) {
  if (symbol >= 'A' && symbol <= 'P') return symbol - 'A';
  return std::nullopt;
}

char HueSymbol(int bin) {
  return static_cast<char>('A' + ((bin % kHueBins) + kHueBins) % kHueBins);
}

double WrapBearing(double radians) {
  constexpr double kTwoPi = 2.0 * M_PI;
  double w = std::fmod(radians, kTwoPi);
  if (w < 0.0) w += kTwoPi;
  // fmod of a tiny negative number plus 2π can round to exactly 2π.
  if (w >= kTwoPi) w = 0.0;
  return w;
}

double AngularDistance(double a, double b) {
  const double d = WrapBearing(a - b);
  return d > M_PI ? 2.0 * M_PI - d : d;
}

Appearance::Appearance(std::vector<float> values)
    : values_(values.empty() ? nullptr
                             : std::make_unique<const std::vector<float>>(std::move(values))) {}

Appearance::Appearance(const Appearance& other)
    : values_(other.values_ ? std::make_unique<const std::vector<float>>(*other.values_)
                            : nullptr) {}

Appearance& Appearance::operator=(const Appearance& other) {
  if (this != &other) *this = Appearance(other);
  return *this;
}

const std::vector<float>& Appearance::values() const {
  static const std::vector<float> kNone;
  return values_ ? *values_ : kNone;
}

std::optional<double> AppearanceDistance(const Appearance& a, const Appearance& b) {
  if (a.empty() || a.size() != b.size()) return std::nullopt;
  double sum = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double d = static_cast<double>(a[k]) - static_cast<double>(b[k]);
    sum += d * d;
  }
  return std::sqrt(sum);
}

std::string_view TypeName(FeatureType type) {
  switch (type) {
    case FeatureType::kVerticalEdge:
      return "edge";
    case FeatureType::kHue:
      return "hue";
    case FeatureType::kCorner:
      return "corner";
    case FeatureType::kSegmentEnd:
      return "segment_end";
    case FeatureType::kBeacon:
      return "beacon";
    case FeatureType::kVirtual:
      return "virtual";
    case FeatureType::kEmptySpace:
      break;
  }
  return "empty";
}

}  // namespace fp
