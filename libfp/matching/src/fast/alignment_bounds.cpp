#include "fp/matching/fast/alignment_bounds.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace fp {
namespace {

// Relative safety margin (see alignment_bounds.h).
constexpr double kMargin = 1.0 - 1e-9;

// The largest float <= x (x >= 0): rounding a prefix sum down keeps the bound a bound.
float RoundDown(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) > x) f = std::nextafter(f, 0.0f);
  return f;
}

}  // namespace

void PackedBoundProfiles::Store(const BoundProfile& p, Record& r) {
  r.offset = static_cast<std::uint32_t>(values_.size());
  r.symbols = p.symbols;
  r.size = static_cast<std::uint16_t>(p.size);
  r.count = p.count;
  for (int k = 1; k <= p.size; ++k) values_.push_back(RoundDown(p.u_prefix[k]));
  for (int s = 0; s < kSymbolCount; ++s) {
    for (int k = 1; k <= p.count[s]; ++k)
      values_.push_back(RoundDown(p.symbol_prefix[p.start[s] + k]));
  }
  r.length = static_cast<std::uint32_t>(values_.size() - r.offset);
}

void PackedBoundProfiles::Reserve(std::size_t references, std::size_t features) {
  records_.reserve(records_.size() + references);
  values_.reserve(values_.size() + 2 * features);
}

void PackedBoundProfiles::Add(const BoundProfile& p) {
  Record r;
  Store(p, r);
  records_.push_back(r);
}

void PackedBoundProfiles::Replace(std::size_t i, const BoundProfile& p) {
  unused_values_ += records_[i].length;
  Store(p, records_[i]);
  if (unused_values_ > values_.size() / 2) {
    // Compact: copy the live values in record order.
    std::vector<float> live;
    live.reserve(values_.size() - unused_values_);
    for (Record& r : records_) {
      const auto begin = values_.begin() + r.offset;
      r.offset = static_cast<std::uint32_t>(live.size());
      live.insert(live.end(), begin, begin + static_cast<std::ptrdiff_t>(r.length));
    }
    values_ = std::move(live);
    unused_values_ = 0;
  }
}

std::size_t PackedBoundProfiles::bytes(std::size_t i) const {
  return sizeof(Record) + sizeof(float) * records_[i].length;
}

std::size_t BoundProfile::bytes() const {
  return sizeof(*this) + sizeof(double) * (symbol_prefix.capacity() + u_prefix.capacity());
}

BoundProfile MakeBoundProfile(const Fingerprint& f, bool with_uncertainty) {
  BoundProfile p;
  p.size = static_cast<int>(f.size());
  // One vector of (symbol, u), sorted once, holds every symbol's block of increasing u in symbol
  // order: a vector per symbol would cost a dozen allocations per node in preparing a 100k-node
  // map. NaN u (a fingerprint the bounds are not used for: MapMatcher's screenable) sorts
  // last, so that the order stays a strict weak one.
  const auto u_less = [](double a, double b) { return a < b || (!std::isnan(a) && std::isnan(b)); };
  std::vector<std::pair<int, double>> by_symbol;
  std::vector<double> all;
  by_symbol.reserve(f.size());
  all.reserve(f.size());
  for (const Feature& x : f.features) {
    const double u = with_uncertainty ? x.u : 1.0;
    by_symbol.emplace_back(SymbolIndex(x.symbol), u);
    all.push_back(u);
  }
  std::sort(all.begin(), all.end(), u_less);
  p.u_prefix.assign(all.size() + 1, 0.0);
  for (std::size_t i = 0; i < all.size(); ++i) p.u_prefix[i + 1] = p.u_prefix[i] + all[i];
  std::sort(by_symbol.begin(), by_symbol.end(),
            [&](const std::pair<int, double>& a, const std::pair<int, double>& b) {
              return a.first != b.first ? a.first < b.first : u_less(a.second, b.second);
            });
  p.symbol_prefix.reserve(by_symbol.size() + kSymbolCount);  // its final size
  std::size_t next = 0;
  for (int s = 0; s < kSymbolCount; ++s) {
    const std::size_t first = next;
    while (next < by_symbol.size() && by_symbol[next].first == s) ++next;
    p.count[s] = static_cast<std::uint16_t>(next - first);
    p.start[s] = static_cast<std::uint16_t>(p.symbol_prefix.size());
    if (next > first) p.symbols |= 1u << s;
    double sum = 0.0;
    p.symbol_prefix.push_back(0.0);
    for (std::size_t i = first; i < next; ++i)
      p.symbol_prefix.push_back(sum += by_symbol[i].second);
  }
  return p;
}

AlignmentLowerBound::AlignmentLowerBound(const CostModel& costs) : occlusion_(costs.Occlusion()) {
  for (int a = 0; a < kSymbolCount; ++a) {
    for (int b = 0; b < kSymbolCount; ++b) half_[a][b] = costs.SubstitutionByIndex(a, b) * 0.5;
    std::array<int, kSymbolCount> all;
    std::iota(all.begin(), all.end(), 0);
    std::stable_sort(all.begin(), all.end(),
                     [&](int x, int y) { return half_[a][x] < half_[a][y]; });
    int t = 0;
    for (int s : all) {
      if (s != a) order_[a][t++] = static_cast<std::uint8_t>(s);
    }
  }
}

double AlignmentLowerBound::Delta(int symbol, std::uint32_t other_symbols) const {
  for (std::uint8_t s : order_[symbol]) {
    if (other_symbols & (1u << s)) return std::min(occlusion_, half_[symbol][s]);
  }
  return occlusion_;  // nothing else to align with: the excess features are skipped
}

double AlignmentLowerBound::Length(const BoundProfile& r, const BoundProfile& q) const {
  if (r.size > q.size) return occlusion_ * r.u_prefix[r.size - q.size];
  if (q.size > r.size) return occlusion_ * q.u_prefix[q.size - r.size];
  return 0.0;
}

double AlignmentLowerBound::Histogram(const BoundProfile& r, const BoundProfile& q) const {
  double sum = 0.0;
  for (int s = 0; s < kSymbolCount; ++s) {
    const int excess = static_cast<int>(r.count[s]) - static_cast<int>(q.count[s]);
    if (excess > 0) {
      sum += r.symbol_prefix[r.start[s] + excess] * Delta(s, q.symbols);
    } else if (excess < 0) {
      sum += q.symbol_prefix[q.start[s] - excess] * Delta(s, r.symbols);
    }
  }
  return sum;
}

double AlignmentLowerBound::Bound(const BoundProfile& r, const BoundProfile& q) const {
  return std::max(Length(r, q), Histogram(r, q)) * kMargin;
}

}  // namespace fp

namespace fp {

double AlignmentLowerBound::Bound(const PackedBoundProfiles& refs, std::size_t i,
                                  const BoundProfile& q) const {
  const PackedBoundProfiles::Record& r = refs.records_[i];
  // u_prefix[k − 1] = the sum of the k smallest u (the sum of none, 0, is not stored).
  const float* u_prefix = refs.values_.data() + r.offset;
  double length = 0.0;
  if (r.size > q.size) {
    length = occlusion_ * u_prefix[r.size - q.size - 1];
  } else if (q.size > r.size) {
    length = occlusion_ * q.u_prefix[q.size - r.size];
  }
  double sum = 0.0;
  const float* block = u_prefix + r.size;  // symbol s's block: block[k − 1] for k = 1..count
  for (int s = 0; s < kSymbolCount; ++s) {
    const int excess = static_cast<int>(r.count[s]) - static_cast<int>(q.count[s]);
    if (excess > 0) {
      sum += block[excess - 1] * Delta(s, q.symbols);
    } else if (excess < 0) {
      sum += q.symbol_prefix[q.start[s] - excess] * Delta(s, r.symbols);
    }
    block += r.count[s];
  }
  return std::max(length, sum) * kMargin;
}

}  // namespace fp
