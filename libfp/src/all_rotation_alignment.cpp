#include "fp/all_rotation_alignment.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "rotation_screen_kernel.h"

namespace fp {
namespace {

using detail::kScreenLanes;
using detail::kScreenSaturated;

// Above this many path edges the int16 resolution gets too coarse to be useful (and h must
// stay far below 32767): such pairs take the exact path on every rotation.
constexpr int kMaxScreenedPathLength = 8000;

bool CpuHasAvx2() {
#if defined(__x86_64__) || defined(__i386__)
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}

bool ForcedPortableByEnvironment() {
  const char* v = std::getenv("FP_PORTABLE_KERNEL");
  return v != nullptr && v[0] != '\0' && v[0] != '0';
}

// Per-thread scratch of the screening (sizes grow to the largest pair seen).
struct Scratch {
  std::vector<std::int16_t> sub, gap_q, gap_r, row;
  std::vector<int> screened;    // screened value per rotation
  std::vector<int> candidates;  // rotations to re-score exactly
  std::vector<double> exact_row;
};

Scratch& ThreadScratch() {
  static thread_local Scratch s;
  return s;
}

// One strip of R reference rows (i .. i+R-1) of the exact double DP of rotation k. The
// operations per cell are the reference's (global_alignment.cpp RotationCost): the sums
// diag + sub, up + gap_r, left + gap_q and their minimum, with sub = (cost·0.5)·(u_a + u_b) and
// gaps occlusion·u, so every cell holds the reference's bits whatever the traversal order
// (a cell's value depends only on its three neighbours). Processing R rows per column sweep
// gives R independent dependency chains instead of one.
template <int R>
void ExactStrip(const PreparedReference& r, const PreparedQuery& q, int k, int i, double* row,
                double* left_edge) {
  const int n = q.n;
  const double* hq[R];
  double ua[R], gr[R], l[R];
  double edge = *left_edge;
  for (int s = 0; s < R; ++s) {
    hq[s] = q.half.data() + static_cast<std::size_t>(r.symbol[i + s]) * q.width + k;
    ua[s] = r.u[i + s];
    gr[s] = r.gap[i + s];
    edge += gr[s];  // the reference's left_edge += gr, row after row
    l[s] = edge;
  }
  const double* uq = q.u.data() + k;
  const double* gq = q.gap.data() + k;
  double d0 = row[0];
  for (int j = 1; j <= n; ++j) {
    const double g = gq[j - 1];
    const double ub = uq[j - 1];
    const double up = row[j];
    double cur = std::min(std::min(d0 + hq[0][j - 1] * (ua[0] + ub), up + gr[0]), l[0] + g);
    double diag = l[0];
    l[0] = cur;
    for (int s = 1; s < R; ++s) {
      const double v =
          std::min(std::min(diag + hq[s][j - 1] * (ua[s] + ub), cur + gr[s]), l[s] + g);
      diag = l[s];
      l[s] = v;
      cur = v;
    }
    d0 = up;
    row[j] = cur;
  }
  row[0] = edge;
  *left_edge = edge;
}

double ExactCost(const PreparedReference& r, const PreparedQuery& q, int k,
                 std::vector<double>& row) {
  const int n = q.n;
  row.assign(static_cast<std::size_t>(n) + 1, 0.0);
  for (int j = 1; j <= n; ++j) row[j] = row[j - 1] + q.gap[k + j - 1];
  double edge = 0.0;
  for (int i = 0; i < r.m;) {
    switch (r.m - i) {
      case 1:
        ExactStrip<1>(r, q, k, i, row.data(), &edge);
        i += 1;
        break;
      case 2:
        ExactStrip<2>(r, q, k, i, row.data(), &edge);
        i += 2;
        break;
      case 3:
        ExactStrip<3>(r, q, k, i, row.data(), &edge);
        i += 3;
        break;
      default:
        ExactStrip<4>(r, q, k, i, row.data(), &edge);
        i += 4;
        break;
    }
  }
  return row[n];
}

// Exact minimum over the rotations in `ks` (ascending), strict < so the lowest k wins ties
// as in the reference's BestRotation.
RotationMatch ExactBest(const PreparedReference& r, const PreparedQuery& q,
                        const std::vector<int>& ks, std::vector<double>& row) {
  RotationMatch best;
  best.cost = std::numeric_limits<double>::infinity();
  for (int k : ks) {
    const double c = ExactCost(r, q, k, row);
    ++best.rescored;
    if (c < best.cost) {
      best.cost = c;
      best.rotation = k;
    }
  }
  return best;
}

}  // namespace

AllRotationAlignment::AllRotationAlignment(const CostModel& costs,
                                           const AllRotationOptions& options)
    : costs_(costs), options_(options) {
  avx2_ = options_.kernel == ScreenKernel::kAuto && CpuHasAvx2() && !ForcedPortableByEnvironment();
}

PreparedReference AllRotationAlignment::PrepareReference(const Fingerprint& reference) const {
  PreparedReference r;
  r.m = static_cast<int>(reference.size());
  for (const Feature& f : reference.features) {
    const double u = options_.with_uncertainty ? f.u : 1.0;
    r.symbol.push_back(static_cast<std::uint8_t>(SymbolIndex(f.symbol)));
    r.u.push_back(u);
    // occlusion·u is the reference's OcclusionWithUncertainty; occlusion·1 is exactly occlusion.
    r.gap.push_back(costs_.Occlusion() * u);
    r.gap_sum += r.gap.back();
  }
  return r;
}

PreparedQuery AllRotationAlignment::PrepareQuery(const Fingerprint& query) const {
  PreparedQuery q;
  q.n = static_cast<int>(query.size());
  // Lane l of group g reads column 16g + l + j - 1 <= 16·groups + n - 2, and the exact DP of
  // rotation k reads k + j - 1 <= 2n - 2: width covers both.
  const int groups = (q.n + kScreenLanes - 1) / kScreenLanes;
  q.width = std::max(q.n + kScreenLanes * groups, 2 * q.n);
  q.u.resize(q.width);
  q.gap.resize(q.width);
  q.half.resize(static_cast<std::size_t>(kSymbolCount) * q.width);
  for (const Feature& f : query.features) {
    q.symbol.push_back(static_cast<std::uint8_t>(SymbolIndex(f.symbol)));
  }
  for (int t = 0; t < q.width && q.n > 0; ++t) {
    const Feature& f = query.features[t % q.n];
    q.u[t] = options_.with_uncertainty ? f.u : 1.0;
    q.gap[t] = costs_.Occlusion() * q.u[t];
    if (t < q.n) q.gap_sum += q.gap[t];
    for (int s = 0; s < kSymbolCount; ++s) {
      // (cost·0.5)·(u_a + u_b) is the reference's SubstitutionWithUncertainty; with u = 1 it is
      // (cost·0.5)·2, exactly cost.
      q.half[static_cast<std::size_t>(s) * q.width + t] =
          costs_.SubstitutionByIndex(s, q.symbol[t % q.n]) * 0.5;
    }
  }
  return q;
}

double AllRotationAlignment::ExactRotationCost(const PreparedReference& reference,
                                               const PreparedQuery& query, int rotation) const {
  std::vector<double> row;
  return ExactCost(reference, query, query.n == 0 ? 0 : rotation, row);
}

RotationMatch AllRotationAlignment::Best(const Fingerprint& reference,
                                         const Fingerprint& query) const {
  return *BestWithin(PrepareReference(reference), PrepareQuery(query),
                     std::numeric_limits<double>::infinity());
}

double AllRotationAlignment::Cost(const Fingerprint& reference, const Fingerprint& query) const {
  return Best(reference, query).cost;
}

std::optional<RotationMatch> AllRotationAlignment::BestWithin(const PreparedReference& r,
                                                              const PreparedQuery& q,
                                                              double limit) const {
  Scratch& s = ThreadScratch();
  const int m = r.m;
  const int n = q.n;
  std::vector<int>& ks = s.candidates;
  const auto finish = [&](const RotationMatch& best) -> std::optional<RotationMatch> {
    if (best.cost > limit) return std::nullopt;
    return best;
  };
  const int path_length = m + n;
  if (n <= 1 || path_length > kMaxScreenedPathLength) {
    // One rotation (or none): nothing to screen. Huge pairs: no certified int16 bound.
    ks.clear();
    for (int k = 0; k < std::max(n, 1); ++k) ks.push_back(k);
    return finish(ExactBest(r, q, ks, s.exact_row));
  }

  // Upper bound of the best rotation's cost: skipping everything is a path of every rotation;
  // aligning R_t with Q_t at rotation 0 and skipping the rest is another. The factor covers
  // the rounding of these double sums.
  double diagonal = 0.0;
  const int common = std::min(m, n);
  for (int t = 0; t < common; ++t) {
    diagonal += q.half[static_cast<std::size_t>(r.symbol[t]) * q.width + t] * (r.u[t] + q.u[t]);
  }
  for (int t = common; t < m; ++t) diagonal += r.gap[t];
  for (int t = common; t < n; ++t) diagonal += q.gap[t];
  const double upper = std::min(r.gap_sum + q.gap_sum, diagonal) * (1.0 + 1e-9);
  const double scope = std::min(upper, limit);
  if (scope < 0.0) return std::nullopt;  // every cost is >= 0 > limit

  // Quantisation: x = c·inv rounded to the nearest integer (|error| <= 1/2 + 2^-51·(x + 1)
  // per edge, so <= L/2 + 1e-10 per path of L <= m + n edges, and a DP minimum over paths
  // inherits the bound). The reference's double D_k differs from the real-number optimum by
  // < ((1 + 2^-53)^(L+1) − 1)·D_k < 1e-9 steps here. Hence |I_k − D_k·inv| <= h below.
  const double h = 0.5 * path_length + 0.5;
  const double room = kScreenSaturated - 2.0 * h - 2.0;
  // scope·inv <= room keeps any rotation with cost <= scope unsaturated with its interval.
  const double inv = scope > 0.0 ? std::min(room / scope, 1e200) : 1.0;
  const int w = q.width;
  s.sub.resize(static_cast<std::size_t>(m) * w);
  s.gap_q.resize(w);
  s.gap_r.resize(m);
  const auto quantise = [inv](double c) {
    const double x = std::min(c * inv + 0.5, static_cast<double>(kScreenSaturated));
    return static_cast<std::int16_t>(static_cast<int>(x));  // floor, x >= 0
  };
  for (int t = 0; t < n; ++t) s.gap_q[t] = quantise(q.gap[t]);
  for (int t = n; t < w; ++t) s.gap_q[t] = s.gap_q[t - n];
  for (int i = 0; i < m; ++i) {
    s.gap_r[i] = quantise(r.gap[i]);
    const double ua = r.u[i];
    const double* hq = q.half.data() + static_cast<std::size_t>(r.symbol[i]) * w;
    std::int16_t* out = s.sub.data() + static_cast<std::size_t>(i) * w;
    for (int t = 0; t < n; ++t) {
      const double x = std::min(hq[t] * (ua + q.u[t]) * inv + 0.5, double{kScreenSaturated});
      out[t] = static_cast<std::int16_t>(static_cast<int>(x));
    }
    for (int t = n; t < w; ++t) out[t] = out[t - n];  // cyclic columns
  }

  // Early abandon above the limit: a rotation whose screened value exceeds limit·inv + h has
  // D_k > limit.
  detail::ScreenInput in;
  in.m = m;
  in.n = n;
  in.gap_q = s.gap_q.data();
  in.gap_r = s.gap_r.data();
  in.sub = s.sub.data();
  in.width = w;
  const double limit_steps = limit * inv;  // may be +inf
  if (limit_steps + h < kScreenSaturated - 1) {
    in.abandon_above = static_cast<int>(std::floor(limit_steps + h));
  }
  s.row.resize(static_cast<std::size_t>(n + 1) * kScreenLanes);
  std::vector<int>& screened = s.screened;
  screened.resize(n);
  const detail::ScreenFunction screen =
      avx2_ ? detail::ScreenRotationsAvx2 : detail::ScreenRotationsPortable;
  if (!screen(in, s.row.data(), screened.data())) return std::nullopt;

  int lowest = kScreenSaturated;
  for (int k = 0; k < n; ++k) lowest = std::min(lowest, screened[k]);
  if (lowest - h > limit_steps) return std::nullopt;  // every D_k > limit
  if (lowest + 2.0 * h >= kScreenSaturated - 1) {
    // Cannot happen by the choice of inv unless the bound above failed; stay exact anyway.
    ks.clear();
    for (int k = 0; k < n; ++k) ks.push_back(k);
    return finish(ExactBest(r, q, ks, s.exact_row));
  }
  // Rotation k can be the best only if its interval's bottom reaches the best top, and it
  // matters only if that bottom is <= limit.
  const double cut = std::min(lowest + h, limit_steps);
  ks.clear();
  for (int k = 0; k < n; ++k) {
    if (screened[k] - h <= cut) ks.push_back(k);
  }
  return finish(ExactBest(r, q, ks, s.exact_row));
}

}  // namespace fp
