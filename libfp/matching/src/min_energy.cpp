#include "fp/matching/min_energy.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "fp/common/error.h"

namespace fp {
namespace {

// Ordered matching of R against Q read from index k, by dynamic programming over the energy
// `pair_energy(i, q)`; returns the minimum energy and the path (query indices unrotated).
template <typename PairEnergy>
double OrderedMatch(int m, int n, int k, double occlusion, PairEnergy pair_energy,
                    std::vector<double>& v, std::vector<AlignedPair>* path) {
  const int w = n + 1;
  v.assign(static_cast<std::size_t>(m + 1) * w, 0.0);
  const auto qi = [&](int j) { return (j - 1 + k) % n; };
  for (int j = 1; j <= n; ++j) v[j] = v[j - 1] + occlusion;
  for (int i = 1; i <= m; ++i) {
    v[i * w] = v[(i - 1) * w] + occlusion;
    for (int j = 1; j <= n; ++j) {
      v[i * w + j] = std::min({v[(i - 1) * w + j - 1] + pair_energy(i - 1, qi(j)),
                               v[(i - 1) * w + j] + occlusion, v[i * w + j - 1] + occlusion});
    }
  }
  if (path) {
    path->clear();
    int i = m;
    int j = n;
    while (i > 0 || j > 0) {
      const double here = v[i * w + j];
      if (i > 0 && j > 0 && here == v[(i - 1) * w + j - 1] + pair_energy(i - 1, qi(j))) {
        path->push_back({i - 1, qi(j)});
        --i;
        --j;
      } else if (i > 0 && (j == 0 || here == v[(i - 1) * w + j] + occlusion)) {
        path->push_back({i - 1, -1});
        --i;
      } else {
        path->push_back({-1, qi(j)});
        --j;
      }
    }
    std::reverse(path->begin(), path->end());
  }
  return v[static_cast<std::size_t>(m) * w + n];
}

}  // namespace

MinimumEnergy::MinimumEnergy(const CostOptions& o)
    : occlusion_(o.min_energy_occlusion),
      mismatch_(o.min_energy_mismatch),
      displacement_weight_(o.min_energy_displacement_weight) {
  o.Validate();
}

MinimumEnergy::Rotation MinimumEnergy::MatchRotation(const Fingerprint& r, const Fingerprint& q,
                                                     int k, std::vector<double>& scratch) const {
  const int m = static_cast<int>(r.size());
  const int n = static_cast<int>(q.size());
  Rotation out{0.0, 0.0, {}};
  if (m == 0 || n == 0) {
    out.energy = occlusion_ * (m + n);
    for (int i = 0; i < m; ++i) out.path.push_back({i, -1});
    for (int j = 0; j < n; ++j) out.path.push_back({-1, j});
    return out;
  }
  const auto symbol_energy = [&](int i, int j) {
    return r.features[i].symbol == q.features[j].symbol ? 0.0 : mismatch_;
  };
  // Pass 1: heading hypothesis from the plain ordered matching.
  std::vector<AlignedPair> first;
  OrderedMatch(m, n, k, occlusion_, symbol_energy, scratch, &first);
  double s = 0.0;
  double c = 0.0;
  int identical = 0;
  for (const AlignedPair& p : first) {
    if (p.reference < 0 || p.query < 0) continue;
    if (r.features[p.reference].symbol != q.features[p.query].symbol) continue;
    const double d = r.features[p.reference].bearing - q.features[p.query].bearing;
    s += std::sin(d);
    c += std::cos(d);
    ++identical;
  }
  out.psi = identical > 0 ? std::atan2(s, c) : r.features[0].bearing - q.features[k].bearing;
  // Pass 2: the full energy with the displacement term.
  const double psi = out.psi;
  const double lambda = displacement_weight_ / M_PI;
  const auto full_energy = [&](int i, int j) {
    const double displacement = AngularDistance(r.features[i].bearing, q.features[j].bearing + psi);
    return symbol_energy(i, j) + lambda * displacement;
  };
  out.energy = OrderedMatch(m, n, k, occlusion_, full_energy, scratch, &out.path);
  return out;
}

double MinimumEnergy::Cost(const Fingerprint& reference, const Fingerprint& query) const {
  return Match(reference, query).cost;
}

MatchResult MinimumEnergy::Match(const Fingerprint& reference, const Fingerprint& query) const {
  std::vector<double> scratch;
  MatchResult best;
  best.cost = std::numeric_limits<double>::infinity();
  const int rotations = std::max<int>(static_cast<int>(query.size()), 1);
  for (int k = 0; k < rotations; ++k) {
    Rotation rot = MatchRotation(reference, query, k, scratch);
    if (rot.energy < best.cost) {
      best.cost = rot.energy;
      best.rotation = k;
      best.path = std::move(rot.path);
    }
  }
  best.heading = HeadingFromPath(reference, query, best.path);
  return best;
}

MatchResult MinimumEnergy::MatchAtRotation(const Fingerprint& reference, const Fingerprint& query,
                                           int rotation) const {
  const int n = static_cast<int>(query.size());
  if (rotation < 0 || rotation >= std::max(n, 1)) {
    throw Error("MinimumEnergy: rotation " + std::to_string(rotation) + " out of range for " +
                std::to_string(n) + " query features");
  }
  std::vector<double> scratch;
  Rotation rot = MatchRotation(reference, query, rotation, scratch);
  MatchResult out;
  out.cost = rot.energy;
  out.rotation = rotation;
  out.path = std::move(rot.path);
  out.heading = HeadingFromPath(reference, query, out.path);
  return out;
}

}  // namespace fp
