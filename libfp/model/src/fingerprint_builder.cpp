#include "fp/model/fingerprint_builder.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "fp/common/error.h"

namespace fp {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

double CircularMean(double a, double b) {
  return WrapBearing(std::atan2(std::sin(a) + std::sin(b), std::cos(a) + std::cos(b)));
}

void SortByBearing(std::vector<Feature>& fs) {
  std::stable_sort(fs.begin(), fs.end(),
                   [](const Feature& a, const Feature& b) { return a.bearing < b.bearing; });
}

}  // namespace

const OptionTable<FingerprintBuilderOptions>& FingerprintBuilderOptions::Table() {
  using O = FingerprintBuilderOptions;
  static const OptionTable<O> table{{
      RealKey("fusion_tolerance_deg", &O::fusion_tolerance_deg, Interval('[', 0, 180, ')')),
      RealKey("empty_space_step_deg", &O::empty_space_step_deg,
              Interval('[', kMinEmptySpaceStepDeg, 360, ']')),
  }};
  return table;
}

void FingerprintBuilderOptions::Validate() const {
  Table().Validate(*this);
}

FingerprintBuilder::FingerprintBuilder(FingerprintBuilderOptions options, UncertaintyModel model)
    : options_(std::move(options)), model_(std::move(model)) {
  options_.Validate();
  model_.Validate();
}

Fingerprint FingerprintBuilder::Build(const std::vector<Feature>& input) const {
  return Build(input, {Arc{0.0, 2.0 * M_PI}});
}

namespace {

// The observed sub-intervals of the gap [from, from + length) (absolute bearings, unwrapped),
// from a union of arcs; merged and sorted.
std::vector<std::pair<double, double>> ObservedParts(
    double from, double length, const std::vector<FingerprintBuilder::Arc>& arcs) {
  std::vector<std::pair<double, double>> parts;
  for (const auto& arc : arcs) {
    if (arc.width >= 2.0 * M_PI) return {{from, from + length}};
    // The arc's start, shifted to the first copy at or before `from`, then its copies.
    double start = from - WrapBearing(from - arc.from);
    for (; start < from + length; start += 2.0 * M_PI) {
      const double a = std::max(start, from), b = std::min(start + arc.width, from + length);
      if (b > a) parts.emplace_back(a, b);
    }
  }
  std::sort(parts.begin(), parts.end());
  std::vector<std::pair<double, double>> merged;
  for (const auto& p : parts) {
    if (!merged.empty() && p.first <= merged.back().second) {
      merged.back().second = std::max(merged.back().second, p.second);
    } else {
      merged.push_back(p);
    }
  }
  return merged;
}

// The input features, checked (alphabet, no 'f' or 'n', a ring, finite bearing, u in [0, 1]),
// their bearings wrapped into [0, 2π), sorted by bearing.
std::vector<Feature> CheckedAndSorted(const std::vector<Feature>& input) {
  std::vector<Feature> fs;
  fs.reserve(input.size());
  for (Feature f : input) {
    if (!IsValidSymbol(f.symbol)) {
      throw Error(std::string("fingerprint builder: symbol '") + f.symbol + "' not in alphabet");
    }
    if (f.symbol == 'f' || f.symbol == 'n') {
      throw Error("fingerprint builder: input features may not be 'f' or 'n' (it makes those)");
    }
    if (f.ring >= kRingCount) {
      throw Error("fingerprint builder: feature '" + std::string(1, f.symbol) + "' in ring " +
                  std::to_string(f.ring) + ", not in [0, " + std::to_string(kRingCount - 1) + "]");
    }
    if (!std::isfinite(f.bearing) || !(f.u >= 0.0 && f.u <= 1.0)) {
      throw Error(std::string("fingerprint builder: feature '") + f.symbol +
                  "' has a non-finite bearing or u outside [0, 1]");
    }
    f.bearing = WrapBearing(f.bearing);
    fs.push_back(f);
  }
  SortByBearing(fs);
  return fs;
}

// Corner + edge within `tol` (radians) → 'f', closest pairs first so that the fusion does not
// depend on order; the other features are kept. Sorted by bearing.
std::vector<Feature> FuseCornersAndEdges(const std::vector<Feature>& fs, double tol) {
  struct Pair {
    double distance;
    std::size_t corner, edge;
  };
  std::vector<Pair> pairs;
  for (std::size_t i = 0; i < fs.size(); ++i) {
    if (fs[i].symbol != 'c') continue;
    for (std::size_t j = 0; j < fs.size(); ++j) {
      if (fs[j].symbol != 'v') continue;
      const double d = AngularDistance(fs[i].bearing, fs[j].bearing);
      if (d <= tol) pairs.push_back({d, i, j});
    }
  }
  std::stable_sort(pairs.begin(), pairs.end(),
                   [](const Pair& a, const Pair& b) { return a.distance < b.distance; });
  std::vector<bool> used(fs.size(), false);
  std::vector<Feature> merged;
  for (const Pair& p : pairs) {
    if (used[p.corner] || used[p.edge]) continue;
    used[p.corner] = used[p.edge] = true;
    const Feature& c = fs[p.corner];
    const Feature& v = fs[p.edge];
    merged.push_back(Feature{'f', CircularMean(c.bearing, v.bearing),
                             UncertaintyModel::Virtual(c.u, v.u), c.value, v.appearance});
  }
  for (std::size_t i = 0; i < fs.size(); ++i) {
    if (!used[i]) merged.push_back(fs[i]);
  }
  SortByBearing(merged);
  return merged;
}

// One 'n' per `step` (radians) of the observed length of the gap [from, from + gap), spread
// evenly over that length, appended to `all`.
void AppendEmptySpace(double from, double gap, const std::vector<FingerprintBuilder::Arc>& observed,
                      double step, const UncertaintyModel& model, std::vector<Feature>& all) {
  const auto parts = ObservedParts(from, gap, observed);
  double seen = 0.0;
  for (const auto& p : parts) seen += p.second - p.first;
  // The epsilon keeps a gap of exactly k steps (up to rounding) from losing its k-th 'n'.
  const int count = static_cast<int>(std::floor(seen / step + 1e-9));
  const double u = model.Empty(seen);
  for (int k = 1; k <= count; ++k) {
    double at = seen * k / (count + 1);
    for (const auto& p : parts) {
      const double len = p.second - p.first;
      if (at <= len) {
        all.push_back(Feature{'n', WrapBearing(p.first + at), u, seen, {}});
        break;
      }
      at -= len;
    }
  }
}

// One ring's features (checked, sorted) → that ring's circular list, steps 1 and 2.
std::vector<Feature> BuildRing(const std::vector<Feature>& fs,
                               const std::vector<FingerprintBuilder::Arc>& observed,
                               const FingerprintBuilderOptions& options,
                               const UncertaintyModel& model) {
  // 1. Corner + edge → 'f'.
  const std::vector<Feature> merged =
      FuseCornersAndEdges(fs, options.fusion_tolerance_deg * kDegToRad);

  // 2. Empty space: one 'n' per step of angular gap, including the gap across 0°.
  std::vector<Feature> all;
  if (merged.empty()) return all;
  const double step = options.empty_space_step_deg * kDegToRad;
  all.reserve(merged.size() * 2);
  for (std::size_t i = 0; i < merged.size(); ++i) {
    all.push_back(merged[i]);
    const double from = merged[i].bearing;
    const double to =
        (i + 1 < merged.size()) ? merged[i + 1].bearing : merged[0].bearing + 2 * M_PI;
    AppendEmptySpace(from, to - from, observed, step, model, all);
  }
  SortByBearing(all);
  return all;
}

}  // namespace

Fingerprint FingerprintBuilder::Build(const std::vector<Feature>& input,
                                      const std::vector<Arc>& observed) const {
  const std::vector<Feature> fs = CheckedAndSorted(input);
  // Each ring is a circular list of its own: its gaps are between its own features, and a
  // corner only fuses with an edge of its ring (the lasers are in ring 0).
  std::array<std::vector<Feature>, kRingCount> by_ring;
  for (const Feature& f : fs) by_ring[f.ring].push_back(f);
  Fingerprint out;
  for (int r = 0; r < kRingCount; ++r) {
    for (Feature f : BuildRing(by_ring[r], observed, options_, model_)) {
      f.ring = static_cast<std::uint8_t>(r);
      out.features.push_back(std::move(f));
    }
  }
  SortByBearing(out.features);
  return out;
}

}  // namespace fp
