// One feature of a fingerprint: a symbol of the paper's alphabet seen at a bearing around the
// robot, with the uncertainty u of paper §3 (the probability that the feature is there again
// when the robot passes by) and the extraction value u was computed from.
//
// Alphabet (paper §2.1 and Figure 1):
//   'v'        vertical edge (camera)
//   'A'..'P'   hue patch, 16 hue bins of 22.5° each, 'A' centred on red (camera)
//   'c'        corner: intersection of two laser line segments (laser)
//   'e'        segment end: a free extremity of a laser segment at a depth jump (laser). The
//              paper's Figure 1 string uses 'e' without defining it in §2.1; we read it as the
//              segment extremities that §3 names next to corners.
//   'b'        beacon: a reflector seen in the laser's intensity channel (laser)
//   'f'        virtual feature: a corner and a vertical edge at the same bearing (both)
//   'n'        empty space: one per 20° of angle between two consecutive features
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

namespace fp {

/// Which sensor a feature comes from; matching across modalities is expensive
/// (docs/design.md "Matching").
enum class Modality : std::uint8_t { kCamera, kLaser, kFused, kEmptySpace };

/// The kind of a feature; hue patches share one kind and differ by their bin.
enum class FeatureType : std::uint8_t {
  kVerticalEdge,
  kHue,
  kCorner,
  kSegmentEnd,
  kBeacon,
  kVirtual,
  kEmptySpace
};

/// Number of distinct symbols: 'v', 16 hues, 'c', 'e', 'b', 'f', 'n'.
inline constexpr int kSymbolCount = 22;
/// Number of hue bins ('A'..'P').
inline constexpr int kHueBins = 16;
/// The width of one hue bin, degrees of hue (bin 0, 'A', is centred on red at 0°).
inline constexpr double kHueBinDeg = 360.0 / kHueBins;

/// True when `symbol` belongs to the alphabet above.
bool IsValidSymbol(char symbol);

/// Dense index of a valid symbol in [0, kSymbolCount); used to index cost tables.
/// Precondition: IsValidSymbol(symbol).
int SymbolIndex(char symbol);

/// Inverse of SymbolIndex.
char SymbolAt(int index);

/// The kind of a valid symbol. Precondition: IsValidSymbol(symbol).
FeatureType TypeOf(char symbol);

/// The modality of a valid symbol. Precondition: IsValidSymbol(symbol).
Modality ModalityOf(char symbol);

/// Hue bin 0..15 of 'A'..'P'; std::nullopt for any other symbol.
std::optional<int> HueBin(char symbol);

/// 'A' + bin for a bin in [0, 16); the bin is taken modulo 16.
char HueSymbol(int bin);

/// Wraps an angle into [0, 2π).
double WrapBearing(double radians);

/// Smallest absolute angle between two bearings, in [0, π].
double AngularDistance(double a, double b);

/// Stable name of a type, as used in configs and reports ("edge", "hue", "corner", ...).
std::string_view TypeName(FeatureType type);

/// Most band layers a camera fingerprint can have ([camera] band_layers, vision_features.h):
/// the wall band and its lower band seen again with both moved up or down.
inline constexpr int kMaxBandLayers = 9;

/// Rings a fingerprint can have (Feature::ring): a wall ring and a lower ring per band layer.
/// Ring r is band layer r / 2, its wall band when r is even, its lower band when r is odd; so
/// ring 0 is the lasers' and the wall band's, ring 1 the lower band's, with or without layers.
inline constexpr int kRingCount = 2 * kMaxBandLayers;

/// The band layer of ring `ring` (0 = the configured bands).
inline constexpr int RingLayer(int ring) {
  return ring / 2;
}
/// True for the rings of a lower band (odd rings).
inline constexpr bool IsLowerBandRing(int ring) {
  return ring % 2 == 1;
}
/// The ring of band layer `layer`'s wall band (lower = false) or lower band (lower = true).
inline constexpr int BandRing(int layer, bool lower) {
  return 2 * layer + (lower ? 1 : 0);
}

/// Most components an appearance descriptor has (an edge's profile down the wall band).
inline constexpr int kMaxAppearance = 12;

/// What a camera feature looks like, so that two features of one symbol can still be told
/// apart when aligned (docs/design.md "Features and fingerprints"): a few numbers whose
/// Euclidean distance says how different two features look, e.g. where along its height a
/// vertical edge is strong (vision_features.h). Optional: empty = none
/// (laser features, features read from files without one, the builder's 'f' and 'n').
class Appearance {
 public:
  Appearance() = default;
  /// At most kMaxAppearance numbers; none gives an empty appearance.
  explicit Appearance(std::vector<float> values);
  Appearance(const Appearance& other);
  Appearance& operator=(const Appearance& other);
  Appearance(Appearance&&) noexcept = default;
  Appearance& operator=(Appearance&&) noexcept = default;
  ~Appearance() = default;

  /// The numbers; an empty vector when there are none.
  const std::vector<float>& values() const;
  bool empty() const { return values_ == nullptr; }
  std::size_t size() const { return values_ ? values_->size() : 0; }
  float operator[](std::size_t k) const { return (*values_)[k]; }

  friend bool operator==(const Appearance& a, const Appearance& b) {
    return a.values() == b.values();
  }
  friend bool operator!=(const Appearance& a, const Appearance& b) { return !(a == b); }

 private:
  // One pointer, null when there are none, rather than a vector held in place: a feature
  // without appearance (the default, and every laser feature) then costs 8 bytes for it, not
  // 24, in every fingerprint of a map (a node's memory; the scale benchmark's bytes_per_node).
  // Never points to an empty vector, so that empty() is the pointer's test.
  std::unique_ptr<const std::vector<float>> values_;
};

/// Euclidean distance between two appearances of the same size; std::nullopt when either is
/// empty or their sizes differ (nothing to compare).
std::optional<double> AppearanceDistance(const Appearance& a, const Appearance& b);

/// One feature. A plain value type; a Fingerprint keeps them in angular order.
struct Feature {
  Feature() = default;
  // A constructor rather than aggregate initialisation, so that a Feature{symbol, bearing, u,
  // value} without an appearance is a complete initialisation.
  Feature(char symbol_, double bearing_, double u_, double value_, Appearance appearance_ = {})
      : symbol(symbol_),
        bearing(bearing_),
        u(u_),
        value(value_),
        appearance(std::move(appearance_)) {}

  char symbol = 'n';
  /// Which ring of the fingerprint the feature is in: 0 for the lasers' and the camera's wall
  /// band (every feature unless said otherwise), 1 for the camera's lower band, 2 and up for
  /// the camera's further band layers (kRingCount above; vision_features.h). A ring is a circular
  /// string of its own: the matchers align a ring only with the same ring (ring_matcher.h). Next to
  /// `symbol`, where it costs no space.
  std::uint8_t ring = 0;
  /// Bearing in the robot frame, radians in [0, 2π), counter-clockwise from the robot's front.
  double bearing = 0.0;
  /// Uncertainty u in [0, 1] (paper §3): probability that the feature is re-observed.
  double u = 1.0;
  /// The extraction value u came from: gradient for 'v', saturation·value strength for hues,
  /// distance to the robot (m) for 'c'/'e'/'f', reflected intensity for 'b', gap (rad) for 'n'.
  double value = 0.0;
  /// How the feature looks (camera features; empty otherwise).
  Appearance appearance;

  FeatureType type() const { return TypeOf(symbol); }
  Modality modality() const { return ModalityOf(symbol); }

  friend bool operator==(const Feature& a, const Feature& b) {
    return a.symbol == b.symbol && a.ring == b.ring && a.bearing == b.bearing && a.u == b.u &&
           a.value == b.value && a.appearance == b.appearance;
  }
  friend bool operator!=(const Feature& a, const Feature& b) { return !(a == b); }
};

}  // namespace fp
