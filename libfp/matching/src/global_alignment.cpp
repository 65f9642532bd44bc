#include "fp/matching/global_alignment.h"

#include <algorithm>
#include <limits>
#include <utility>

#include "fp/common/error.h"

namespace fp {

// The costs of one (reference, query) pair: sub[i * n + j] aligns R_i with Q_j (query index
// before rotation), gap_r[i] / gap_q[j] skip one feature.
struct GlobalAlignment::PairTable {
  int m = 0;
  int n = 0;
  std::vector<double> sub;
  std::vector<double> gap_r;
  std::vector<double> gap_q;
};

GlobalAlignment::GlobalAlignment(const CostModel& costs, bool with_uncertainty)
    : costs_(costs), with_uncertainty_(with_uncertainty) {}

GlobalAlignment::PairTable GlobalAlignment::Tabulate(const Fingerprint& r,
                                                     const Fingerprint& q) const {
  // One string each: a fingerprint of two rings would be aligned as if its rings were one.
  for (const Fingerprint* f : {&r, &q}) {
    if (HasRings(*f)) {
      throw Error("fingerprint '" + f->id +
                  "' has features outside ring 0 (the camera's lower band or band layers, "
                  "[camera] lower_band, band_layers): "
                  "fp-match and fp-eval match it ring by ring; this tool does not yet");
    }
  }
  PairTable t;
  t.m = static_cast<int>(r.size());
  t.n = static_cast<int>(q.size());
  t.sub.resize(static_cast<std::size_t>(t.m) * t.n);
  t.gap_r.resize(t.m);
  t.gap_q.resize(t.n);
  for (int i = 0; i < t.m; ++i) {
    const Feature& a = r.features[i];
    t.gap_r[i] = with_uncertainty_ ? costs_.OcclusionWithUncertainty(a) : costs_.Occlusion();
    for (int j = 0; j < t.n; ++j) {
      const Feature& b = q.features[j];
      t.sub[static_cast<std::size_t>(i) * t.n + j] = with_uncertainty_
                                                         ? costs_.SubstitutionWithUncertainty(a, b)
                                                         : costs_.FeatureSubstitution(a, b);
    }
  }
  for (int j = 0; j < t.n; ++j) {
    t.gap_q[j] =
        with_uncertainty_ ? costs_.OcclusionWithUncertainty(q.features[j]) : costs_.Occlusion();
  }
  return t;
}

double GlobalAlignment::RotationCost(const PairTable& t, int k, std::vector<double>& row) const {
  const int m = t.m;
  const int n = t.n;
  row.assign(static_cast<std::size_t>(n) + 1, 0.0);
  for (int j = 1; j <= n; ++j) row[j] = row[j - 1] + t.gap_q[(j - 1 + k) % n];
  double left_edge = 0.0;
  for (int i = 1; i <= m; ++i) {
    const double* sub = t.sub.data() + static_cast<std::size_t>(i - 1) * n;
    const double gr = t.gap_r[i - 1];
    left_edge += gr;
    double diag = row[0];
    row[0] = left_edge;
    for (int j = 1; j <= n; ++j) {
      const int qj = (j - 1 + k) % n;
      const double up = row[j];
      const double best = std::min({diag + sub[qj], up + gr, row[j - 1] + t.gap_q[qj]});
      diag = up;
      row[j] = best;
    }
  }
  return row[n];
}

int GlobalAlignment::BestRotation(const PairTable& t, double* best_cost) const {
  std::vector<double> row;
  int best_k = 0;
  double best = std::numeric_limits<double>::infinity();
  const int rotations = std::max(t.n, 1);
  for (int k = 0; k < rotations; ++k) {
    const double c = RotationCost(t, k, row);
    if (c < best) {
      best = c;
      best_k = k;
    }
  }
  *best_cost = best;
  return best_k;
}

void GlobalAlignment::CheckRotation(const Fingerprint& query, int rotation) {
  const int n = static_cast<int>(query.size());
  if (rotation < 0 || (n > 0 && rotation >= n) || (n == 0 && rotation != 0)) {
    throw Error("GlobalAlignment: rotation " + std::to_string(rotation) + " out of range for " +
                std::to_string(n) + " query features");
  }
}

double GlobalAlignment::CostAtRotation(const Fingerprint& reference, const Fingerprint& query,
                                       int rotation) const {
  CheckRotation(query, rotation);
  std::vector<double> row;
  return RotationCost(Tabulate(reference, query), rotation, row);
}

double GlobalAlignment::Cost(const Fingerprint& reference, const Fingerprint& query) const {
  double best = 0.0;
  BestRotation(Tabulate(reference, query), &best);
  return best;
}

MatchResult GlobalAlignment::Match(const Fingerprint& reference, const Fingerprint& query) const {
  const PairTable t = Tabulate(reference, query);
  double best = 0.0;
  const int rotation = BestRotation(t, &best);
  return Traceback(t, reference, query, rotation);
}

MatchResult GlobalAlignment::BestAgreeing(
    const Fingerprint& reference, const Fingerprint& query,
    const std::function<bool(const MatchResult&)>& agrees) const {
  const PairTable t = Tabulate(reference, query);
  const int rotations = std::max(t.n, 1);
  std::vector<std::pair<double, int>> order(static_cast<std::size_t>(rotations));
  std::vector<double> row;
  for (int k = 0; k < rotations; ++k) order[k] = {RotationCost(t, k, row), k};
  std::sort(order.begin(), order.end());
  for (const auto& [cost, k] : order) {
    if (!(cost < std::numeric_limits<double>::infinity())) break;
    MatchResult m = Traceback(t, reference, query, k);
    if (agrees(m)) return m;
  }
  MatchResult none;
  none.cost = std::numeric_limits<double>::infinity();
  return none;
}

MatchResult GlobalAlignment::MatchAtRotation(const Fingerprint& reference, const Fingerprint& query,
                                             int rotation) const {
  CheckRotation(query, rotation);
  return Traceback(Tabulate(reference, query), reference, query, rotation);
}

// The full matrix of one rotation and its traceback. Its V(m, n) is computed with the same
// operations as RotationCost, so it is that rotation's cost bit for bit.
MatchResult GlobalAlignment::Traceback(const PairTable& t, const Fingerprint& reference,
                                       const Fingerprint& query, int rotation) const {
  MatchResult result;
  result.rotation = rotation;
  const int m = t.m;
  const int n = t.n;
  const int k = result.rotation;
  const auto qi = [&](int j) { return (j - 1 + k) % n; };  // column j (1-based) → query index

  // Full matrix of the best rotation for the traceback.
  const int w = n + 1;
  std::vector<double> v(static_cast<std::size_t>(m + 1) * w, 0.0);
  for (int j = 1; j <= n; ++j) v[j] = v[j - 1] + t.gap_q[qi(j)];
  for (int i = 1; i <= m; ++i) {
    v[i * w] = v[(i - 1) * w] + t.gap_r[i - 1];
    for (int j = 1; j <= n; ++j) {
      v[i * w + j] =
          std::min({v[(i - 1) * w + j - 1] + t.sub[(i - 1) * n + qi(j)],
                    v[(i - 1) * w + j] + t.gap_r[i - 1], v[i * w + j - 1] + t.gap_q[qi(j)]});
    }
  }
  result.cost = v[static_cast<std::size_t>(m) * w + n];
  // Traceback, preferring a diagonal step, then skipping the reference feature, on ties.
  int i = m;
  int j = n;
  std::vector<AlignedPair> path;
  while (i > 0 || j > 0) {
    const double here = v[i * w + j];
    if (i > 0 && j > 0 && here == v[(i - 1) * w + j - 1] + t.sub[(i - 1) * n + qi(j)]) {
      path.push_back({i - 1, qi(j)});
      --i;
      --j;
    } else if (i > 0 && (j == 0 || here == v[(i - 1) * w + j] + t.gap_r[i - 1])) {
      path.push_back({i - 1, -1});
      --i;
    } else {
      path.push_back({-1, qi(j)});
      --j;
    }
  }
  std::reverse(path.begin(), path.end());
  result.path = std::move(path);
  result.heading = HeadingFromPath(reference, query, result.path);
  return result;
}

}  // namespace fp
