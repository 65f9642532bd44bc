#include "fp/all_rotation_alignment.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "rotation_screen_kernel.h"

namespace fp {
namespace {

using detail::kScreenLanes;

// Above this many path edges the uint16 resolution gets too coarse to be useful (and h must
// stay far below 65535): such pairs take the exact path on every rotation.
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
  std::vector<std::uint16_t> cost, row;
  std::vector<std::int32_t> prefix, abandon;
  std::vector<int> screened;    // screened value per rotation
  std::vector<int> candidates;  // rotations to re-score exactly
  std::vector<double> exact_row;
  std::vector<double> exact_sub;  // the pair's double substitution costs, m × 2n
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
void ExactStrip(const PreparedReference& r, const PreparedQuery& q, const double* sub, int stride,
                int k, int i, double* row, double* left_edge) {
  const int n = q.n;
  const double* sr[R];
  double gr[R], l[R];
  double edge = *left_edge;
  for (int s = 0; s < R; ++s) {
    sr[s] = sub + static_cast<std::size_t>(i + s) * stride + k;
    gr[s] = r.gap[i + s];
    edge += gr[s];  // the reference's left_edge += gr, row after row
    l[s] = edge;
  }
  const double* gq = q.gap.data() + k;
  double d0 = row[0];
  for (int j = 1; j <= n; ++j) {
    const double g = gq[j - 1];
    const double up = row[j];
    double cur = std::min(std::min(d0 + sr[0][j - 1], up + gr[0]), l[0] + g);
    double diag = l[0];
    l[0] = cur;
    for (int s = 1; s < R; ++s) {
      const double v = std::min(std::min(diag + sr[s][j - 1], cur + gr[s]), l[s] + g);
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

// The pair's substitution costs as the reference computes them, (cost·0.5)·(u_a + u_b), for
// columns [0, 2n) (cyclic), row stride 2n. The quantisation kernels write the same table.
void BuildExactTable(const PreparedReference& r, const PreparedQuery& q, std::vector<double>& t) {
  const int stride = 2 * q.n;
  t.resize(static_cast<std::size_t>(r.m) * stride);
  for (int i = 0; i < r.m; ++i) {
    const double* hq = q.half.data() + static_cast<std::size_t>(r.symbol[i]) * q.n;
    double* out = t.data() + static_cast<std::size_t>(i) * stride;
    for (int c = 0; c < stride; ++c) out[c] = hq[c % q.n] * (r.u[i] + q.u[c]);
  }
}

double ExactCost(const PreparedReference& r, const PreparedQuery& q, const double* sub, int k,
                 std::vector<double>& row) {
  const int n = q.n;
  const int stride = 2 * n;
  row.assign(static_cast<std::size_t>(n) + 1, 0.0);
  for (int j = 1; j <= n; ++j) row[j] = row[j - 1] + q.gap[k + j - 1];
  double edge = 0.0;
  for (int i = 0; i < r.m;) {
    switch (r.m - i) {
      case 1:
        ExactStrip<1>(r, q, sub, stride, k, i, row.data(), &edge);
        i += 1;
        break;
      case 2:
        ExactStrip<2>(r, q, sub, stride, k, i, row.data(), &edge);
        i += 2;
        break;
      case 3:
        ExactStrip<3>(r, q, sub, stride, k, i, row.data(), &edge);
        i += 3;
        break;
      default:
        ExactStrip<4>(r, q, sub, stride, k, i, row.data(), &edge);
        i += 4;
        break;
    }
  }
  return row[n];
}

// Exact minimum over the rotations in `ks` (ascending), strict < so the lowest k wins ties
// as in the reference's BestRotation. With AVX2, four consecutive rotations run per pass (the
// window starting at the first candidate not yet computed); `rescored` counts passes.
RotationMatch ExactBest(const PreparedReference& r, const PreparedQuery& q, const double* sub,
                        const std::vector<int>& ks, bool avx2, std::vector<double>& row) {
  RotationMatch best;
  best.cost = std::numeric_limits<double>::infinity();
  const auto take = [&](int k, double c) {
    if (c < best.cost) {
      best.cost = c;
      best.rotation = k;
    }
  };
  if (!avx2 || q.n < 4 || ks.size() < 2) {
    for (int k : ks) {
      take(k, ExactCost(r, q, sub, k, row));
      ++best.rescored;
    }
    return best;
  }
  detail::ExactInput in;
  in.m = r.m;
  in.n = q.n;
  in.sub = sub;
  in.gap_r = r.gap.data();
  in.gap_q = q.gap.data();
  row.resize(static_cast<std::size_t>(q.n + 1) * 4);
  double lanes[4] = {0, 0, 0, 0};
  int window = -1;  // first rotation of the last computed window
  for (int k : ks) {
    if (window < 0 || k > window + 3) {
      window = std::min(k, q.n - 4);
      detail::ExactRotations4Avx2(in, window, row.data(), lanes);
      ++best.rescored;
    }
    take(k, lanes[k - window]);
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
  PrepareReferenceInto(reference, r);
  return r;
}

void AllRotationAlignment::PrepareReferenceInto(const Fingerprint& reference,
                                                PreparedReference& r) const {
  r.m = static_cast<int>(reference.size());
  r.symbol.clear();
  r.u.clear();
  r.gap.clear();
  r.gap_sum = 0.0;
  r.screenable = true;
  for (const Feature& f : reference.features) {
    const double u = options_.with_uncertainty ? f.u : 1.0;
    r.screenable = r.screenable && std::isfinite(u) && u >= 0.0;
    r.symbol.push_back(static_cast<std::uint8_t>(SymbolIndex(f.symbol)));
    r.u.push_back(u);
    // occlusion·u is the reference's OcclusionWithUncertainty; occlusion·1 is exactly occlusion.
    r.gap.push_back(costs_.Occlusion() * u);
    r.gap_sum += r.gap.back();
  }
}

PreparedQuery AllRotationAlignment::PrepareQuery(const Fingerprint& query) const {
  PreparedQuery q;
  PrepareQueryInto(query, q);
  return q;
}

void AllRotationAlignment::PrepareQueryInto(const Fingerprint& query, PreparedQuery& q,
                                            std::uint32_t symbols) const {
  q.n = static_cast<int>(query.size());
  q.symbol.clear();
  q.gap_sum = 0.0;
  q.screenable = true;
  // Lane l of group g reads column 16g + l + j - 1 <= 16·groups + n - 2, and the exact DP of
  // rotation k reads k + j - 1 <= 2n - 2: width covers both.
  const int groups = (q.n + kScreenLanes - 1) / kScreenLanes;
  q.width = std::max(q.n + kScreenLanes * groups, 2 * q.n);
  q.u.resize(q.width);
  q.gap.resize(q.width);
  q.half.resize(static_cast<std::size_t>(kSymbolCount) * q.n);
  for (const Feature& f : query.features) {
    q.symbol.push_back(static_cast<std::uint8_t>(SymbolIndex(f.symbol)));
  }
  for (int t = 0; t < q.n; ++t) {
    q.u[t] = options_.with_uncertainty ? query.features[t].u : 1.0;
    q.screenable = q.screenable && std::isfinite(q.u[t]) && q.u[t] >= 0.0;
    q.gap[t] = costs_.Occlusion() * q.u[t];
    q.gap_sum += q.gap[t];
    for (int s = 0; s < kSymbolCount; ++s) {
      if (!(symbols & (1u << s))) continue;
      // (cost·0.5)·(u_a + u_b) is the reference's SubstitutionWithUncertainty; with u = 1 it is
      // (cost·0.5)·2, exactly cost.
      q.half[static_cast<std::size_t>(s) * q.n + t] =
          costs_.SubstitutionByIndex(s, q.symbol[t]) * 0.5;
    }
  }
  for (int t = q.n; t < q.width; ++t) {  // cyclic columns
    q.u[t] = q.u[t - q.n];
    q.gap[t] = q.gap[t - q.n];
  }
}

double AllRotationAlignment::ExactRotationCost(const PreparedReference& reference,
                                               const PreparedQuery& query, int rotation) const {
  std::vector<double> row, table;
  BuildExactTable(reference, query, table);
  return ExactCost(reference, query, table.data(), query.n == 0 ? 0 : rotation, row);
}

RotationMatch AllRotationAlignment::Best(const Fingerprint& reference,
                                         const Fingerprint& query) const {
  // Per-thread prepared pair, reused so that a pair costs no allocation once warm.
  static thread_local PreparedReference r;
  static thread_local PreparedQuery q;
  PrepareReferenceInto(reference, r);
  // Only the reference's symbols' rows of the half-cost table are read for this pair.
  std::uint32_t used = 0;
  for (std::uint8_t sym : r.symbol) used |= 1u << sym;
  PrepareQueryInto(query, q, used);
  return *BestWithin(r, q, std::numeric_limits<double>::infinity());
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
  if (n <= 1 || path_length > kMaxScreenedPathLength || !r.screenable || !q.screenable) {
    // One rotation (or none): nothing to screen. Huge pairs or negative/NaN u: no certified
    // bound.
    ks.clear();
    for (int k = 0; k < std::max(n, 1); ++k) ks.push_back(k);
    BuildExactTable(r, q, s.exact_sub);
    return finish(ExactBest(r, q, s.exact_sub.data(), ks, avx2_, s.exact_row));
  }

  // Quantisation (see rotation_screen_kernel.h for the shifted DP). G bounds GR + GQ, hence
  // −V' <= G on every cell, and inv maps G onto the uint16 range with room for the rounding.
  // Per diagonal edge the integer cost c is within 1/2 + 1e-10 steps of −s'·inv; a path has at
  // most min(m, n) diagonal edges, so the integer DP of rotation k, I_k = S_k(m,n) − 65535,
  // satisfies |I_k + C − D_k·inv| <= h with C = (ΣGR + ΣGQ)·inv. The extra 1/2 step of h covers
  // the double arithmetic: the reference's D_k is within ((1 + 2^-53)^(m+n+1) − 1)·D_k of the
  // real optimum (< 1e-7 steps for m + n <= 8000), and C is as close.
  const double gap_total = r.gap_sum + q.gap_sum;
  const double g = gap_total * (1.0 + 1e-9);
  const double h = 0.5 * std::min(m, n) + 0.5;
  const double inv = g > 0.0 ? std::min((detail::kScreenTop - h - 4.0) / g, 1e200) : 1.0;
  const double offset = gap_total * inv;  // C
  const int w = q.width;
  s.cost.resize(static_cast<std::size_t>(m) * w);
  detail::QuantiseInput qi;
  qi.m = m;
  qi.n = n;
  qi.width = w;
  qi.symbol = r.symbol.data();
  qi.u_r = r.u.data();
  qi.gap_r = r.gap.data();
  qi.half = q.half.data();
  qi.u_q = q.u.data();
  qi.gap_q = q.gap.data();
  qi.inv = inv;
  // Without a limit the exact re-scoring always runs: fill its double table in the same pass.
  // With one, most pairs end in the screening, so the table is built only when needed.
  const bool exact_table_now = !(limit < std::numeric_limits<double>::infinity());
  if (exact_table_now) {
    s.exact_sub.resize(static_cast<std::size_t>(m) * 2 * n);
    qi.sub = s.exact_sub.data();
  }

  detail::ScreenInput in;
  in.m = m;
  in.n = n;
  in.width = w;
  in.cost = s.cost.data();
  in.quantise = &qi;
  const double limit_steps = limit * inv - offset;  // the limit in units of I_k; may be +inf
  if (limit_steps < 1e9) {
    // Early abandon (see ScreenInput): after row i, a lane whose
    //   min_j (S(i,j) + P_k(j)) − 65535 + FGR(i) − h − 1/2 > limit_steps + C
    // has D_k > limit, where P_k(j) <= GQ_k(j)·inv and FGR(i) <= GR(i)·inv are floors.
    s.prefix.resize(static_cast<std::size_t>(w) + 1);
    s.abandon.resize(static_cast<std::size_t>(m) + 1);
    const double down = inv * (1.0 - 1e-12);
    s.prefix[0] = 0;
    for (int t = 0; t < w; ++t) {
      s.prefix[t + 1] = s.prefix[t] + static_cast<std::int32_t>(std::floor(q.gap[t] * down));
    }
    double gr_sum = 0.0;
    s.abandon[0] = 0;
    for (int i = 1; i <= m; ++i) {
      gr_sum += r.gap[i - 1];
      const double fgr = std::floor(gr_sum * down);
      s.abandon[i] = static_cast<std::int32_t>(
          std::floor(std::min(limit * inv + detail::kScreenTop - fgr + h + 0.5, 1e9)));
    }
    in.gap_prefix = s.prefix.data();
    in.abandon_above = s.abandon.data();
  }
  s.row.resize(static_cast<std::size_t>(n + 1) * kScreenLanes * 2);
  std::vector<int>& screened = s.screened;
  screened.resize(n);
  const detail::ScreenFunction screen =
      avx2_ ? detail::ScreenRotationsAvx2 : detail::ScreenRotationsPortable;
  if (!screen(in, s.row.data(), screened.data())) return std::nullopt;

  int lowest = detail::kScreenAbandoned;
  for (int k = 0; k < n; ++k) lowest = std::min(lowest, screened[k]);
  if (lowest - h > limit_steps) return std::nullopt;  // every D_k > limit
  // Rotation k can be the best only if the bottom of its interval reaches the top of the best
  // interval, and it matters only if that bottom is <= limit. Abandoned rotations never are.
  const double cut = std::min(lowest + h, limit_steps);
  ks.clear();
  for (int k = 0; k < n; ++k) {
    if (screened[k] != detail::kScreenAbandoned && screened[k] - h <= cut) ks.push_back(k);
  }
  if (!exact_table_now) BuildExactTable(r, q, s.exact_sub);
  return finish(ExactBest(r, q, s.exact_sub.data(), ks, avx2_, s.exact_row));
}

}  // namespace fp
