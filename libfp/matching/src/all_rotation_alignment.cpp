#include "fp/matching/all_rotation_alignment.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

#include "fast/rotation_screen_kernel.h"

namespace fp {
namespace {

// Above this many path edges the uint16 resolution gets too coarse to be useful (and h must
// stay far below 65535): such pairs take the exact path on every rotation.
constexpr int kMaxScreenedPathLength = 8000;

// The kernels per level (AllRotationAlignment::level_).
const detail::KernelSet kKernelSets[] = {
    {"portable", 16, detail::ScreenRotationsPortable, 1, nullptr},
    {"avx2", 16, detail::ScreenRotationsAvx2, 4, detail::ExactRotations4Avx2},
    {"avx512bw", 32, detail::ScreenRotationsAvx512, 8, detail::ExactRotations8Avx512},
};

// The widest level the CPU runs (its OS included: __builtin_cpu_supports checks that the
// registers are enabled).
int CpuLevel() {
#if defined(__x86_64__) || defined(__i386__)
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw")) return 2;
  if (__builtin_cpu_supports("avx2")) return 1;
#endif
  return 0;
}

// FP_KERNEL=portable|avx2 caps the level (anything else, or unset: no cap).
int EnvironmentCap() {
  const char* v = std::getenv("FP_KERNEL");
  if (v == nullptr) return 2;
  const std::string name(v);
  if (name == "portable") return 0;
  if (name == "avx2") return 1;
  return 2;
}

// Per-thread scratch of the screening (sizes grow to the largest pair seen).
struct Scratch {
  std::vector<double> pair_half;  // per-feature half costs of an appearance pair
  std::vector<std::uint16_t> cost, row;
  std::vector<std::int32_t> prefix, abandon;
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
// diag + sub, up + gap_r, left + gap_q and their minimum, with sub = (cost·0.5)·(u_a + u_b)
// formed in place and gaps occlusion·u, so every cell holds the reference's bits whatever the
// traversal order (a cell's value depends only on its three neighbours). Processing R rows per
// column sweep gives R independent dependency chains instead of one.
// One column j of an exact strip: prev holds the strip's values at column j − 1, next gets
// those at column j; diag is the row above the strip at column j − 1 on entry, at j on exit.
template <int R>
inline void ExactColumn(const double* sub, int n, const double (&gr)[R], double g, int j,
                        double* row, const double (&prev)[R], double (&next)[R], double& diag) {
  const double up = row[j];
  double cur = std::min(std::min(diag + sub[j - 1], up + gr[0]), prev[0] + g);
  next[0] = cur;
  for (int s = 1; s < R; ++s) {
    cur =
        std::min(std::min(prev[s - 1] + sub[static_cast<std::size_t>(s) * n + j - 1], cur + gr[s]),
                 prev[s] + g);
    next[s] = cur;
  }
  row[j] = cur;
  diag = up;
}

template <int R>
void ExactStrip(const detail::ExactInput& in, int k, int i, double* row, double* left_edge,
                double* sub) {
  const int n = in.n;
  const double* uq = in.u_q + k;
  double gr[R], a[R], b[R];
  double edge = *left_edge;
  for (int s = 0; s < R; ++s) {
    // The strip's substitution costs first, in a loop that vectorises (the DP below is bound
    // by its additions, so it should not also form the products).
    const double* hr =
        (in.pair_half != nullptr ? in.pair_half + static_cast<std::size_t>(i + s) * 2 * n
                                 : in.half + static_cast<std::size_t>(in.symbol[i + s]) * 2 * n) +
        k;
    const double ur = in.u_r[i + s];
    double* out = sub + static_cast<std::size_t>(s) * n;
    for (int j = 0; j < n; ++j) out[j] = hr[j] * (ur + uq[j]);
    gr[s] = in.occlusion * ur;
    edge += gr[s];  // the reference's left_edge += gr, row after row
    b[s] = edge;
  }
  const double* gq = in.gap_q + k;
  double diag = row[0];
  // Two columns per iteration with the roles of a and b swapped: no copies between columns.
  int j = 1;
  for (; j < n; j += 2) {
    ExactColumn<R>(sub, n, gr, gq[j - 1], j, row, b, a, diag);
    ExactColumn<R>(sub, n, gr, gq[j], j + 1, row, a, b, diag);
  }
  if (j == n) ExactColumn<R>(sub, n, gr, gq[j - 1], j, row, b, a, diag);
  row[0] = edge;
  *left_edge = edge;
}

detail::ExactInput MakeExactInput(const PreparedReference& r, const PreparedQuery& q) {
  detail::ExactInput in;
  in.m = r.m;
  in.n = q.n;
  in.symbol = r.symbol.data();
  in.u_r = r.u.data();
  in.occlusion = r.occlusion;
  in.half = q.half.data();
  in.u_q = q.u.data();
  in.gap_q = q.gap.data();
  return in;
}

double ExactCost(const detail::ExactInput& in, int k, std::vector<double>& buffer) {
  const int n = in.n;
  buffer.assign(static_cast<std::size_t>(n) + 1 + 4 * static_cast<std::size_t>(n), 0.0);
  double* row = buffer.data();
  double* sub = row + n + 1;
  for (int j = 1; j <= n; ++j) row[j] = row[j - 1] + in.gap_q[k + j - 1];
  double edge = 0.0;
  for (int i = 0; i < in.m;) {
    switch (in.m - i) {
      case 1:
        ExactStrip<1>(in, k, i, row, &edge, sub);
        i += 1;
        break;
      case 2:
        ExactStrip<2>(in, k, i, row, &edge, sub);
        i += 2;
        break;
      case 3:
        ExactStrip<3>(in, k, i, row, &edge, sub);
        i += 3;
        break;
      default:
        ExactStrip<4>(in, k, i, row, &edge, sub);
        i += 4;
        break;
    }
  }
  return row[n];
}

// Exact minimum over the rotations in `ks` (ascending), strict < so the lowest k wins ties
// as in the reference's BestRotation. A vector pass computes `lanes` consecutive rotations for
// the price of one (the window starting at the first candidate not yet computed), so it runs
// when two or more candidates remain; the widest pass of `level` or below that fits n is used.
// `rescored` counts passes.
RotationMatch ExactBest(const detail::ExactInput& in, const std::vector<int>& ks, int level,
                        std::vector<double>& row) {
  RotationMatch best;
  best.cost = std::numeric_limits<double>::infinity();
  const auto take = [&](int k, double c) {
    if (c < best.cost) {
      best.cost = c;
      best.rotation = k;
    }
  };
  while (level > 0 && in.n < kKernelSets[level].exact_lanes) --level;
  if (level == 0 || ks.size() < 2) {
    for (int k : ks) {
      take(k, ExactCost(in, k, row));
      ++best.rescored;
    }
    return best;
  }
  const int lanes = kKernelSets[level].exact_lanes;
  const detail::ExactFunction pass = kKernelSets[level].exact;
  row.resize(static_cast<std::size_t>(in.n + 1) * lanes);
  double values[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  int window = -1;  // first rotation of the last computed window
  for (int k : ks) {
    if (window < 0 || k > window + lanes - 1) {
      window = std::min(k, in.n - lanes);
      pass(in, window, row.data(), values);
      ++best.rescored;
    }
    take(k, values[k - window]);
  }
  return best;
}

}  // namespace

AllRotationAlignment::AllRotationAlignment(const CostModel& costs,
                                           const AllRotationOptions& options)
    : costs_(costs), options_(options) {
  const int cap = options_.kernel == ScreenKernel::kPortable ? 0
                  : options_.kernel == ScreenKernel::kAvx2   ? 1
                                                             : EnvironmentCap();
  level_ = std::min(CpuLevel(), cap);
  half_table_.resize(static_cast<std::size_t>(kSymbolCount) * kSymbolCount);
  for (int a = 0; a < kSymbolCount; ++a) {
    for (int b = 0; b < kSymbolCount; ++b) {
      // (cost·0.5)·(u_a + u_b) is the reference's SubstitutionWithUncertainty; with u = 1 it
      // is (cost·0.5)·2, exactly cost.
      const double half = costs_.SubstitutionByIndex(a, b) * 0.5;
      half_table_[static_cast<std::size_t>(a) * kSymbolCount + b] = half;
      max_half_ = std::max(max_half_, std::abs(half));
    }
  }
}

PreparedReference AllRotationAlignment::PrepareReference(const Fingerprint& reference) const {
  PreparedReference r;
  PrepareReferenceInto(reference, r);
  return r;
}

void AllRotationAlignment::PrepareReferenceInto(const Fingerprint& reference,
                                                PreparedReference& r) const {
  r.m = static_cast<int>(reference.size());
  r.symbol.resize(r.m);
  r.u.resize(r.m);
  r.occlusion = costs_.Occlusion();
  r.gap_sum = 0.0;
  r.max_u = 0.0;
  r.screenable = true;
  for (int i = 0; i < r.m; ++i) {
    const Feature& f = reference.features[i];
    const double u = options_.with_uncertainty ? f.u : 1.0;
    r.screenable = r.screenable && std::isfinite(u) && u >= 0.0;
    r.symbol[i] = static_cast<std::uint8_t>(SymbolIndex(f.symbol));
    r.u[i] = u;
    r.max_u = std::max(r.max_u, u);
    // occlusion·u is the reference's OcclusionWithUncertainty; occlusion·1 is exactly occlusion.
    const double gap = r.occlusion * u;
    r.gap_sum += gap;
  }
  KeepAppearances(reference, r.appearance_features);
}

PreparedQuery AllRotationAlignment::PrepareQuery(const Fingerprint& query) const {
  PreparedQuery q;
  PrepareQueryInto(query, q);
  return q;
}

void AllRotationAlignment::PrepareQueryInto(const Fingerprint& query, PreparedQuery& q,
                                            std::uint32_t symbols) const {
  const int n = static_cast<int>(query.size());
  q.n = n;
  q.gap_sum = 0.0;
  q.max_u = 0.0;
  q.screenable = true;
  // Lane l of group g reads column L·g + l + j - 1 <= L·groups + n - 2, and the exact DP of
  // rotation k reads k + j - 1 <= 2n - 2: width covers both.
  const int lanes = kKernelSets[level_].screen_lanes;
  const int groups = (n + lanes - 1) / lanes;
  q.width = std::max(n + lanes * groups, 2 * n);
  q.symbol.resize(n);
  q.u.resize(q.width);
  q.gap.resize(q.width);
  q.half.resize(static_cast<std::size_t>(kSymbolCount) * 2 * n);
  q.query_term.resize(static_cast<std::size_t>(kSymbolCount) * n);
  for (int t = 0; t < n; ++t) {
    const Feature& f = query.features[t];
    q.symbol[t] = static_cast<std::uint8_t>(SymbolIndex(f.symbol));
    q.u[t] = options_.with_uncertainty ? f.u : 1.0;
    q.screenable = q.screenable && std::isfinite(q.u[t]) && q.u[t] >= 0.0;
    q.max_u = std::max(q.max_u, q.u[t]);
    q.gap[t] = costs_.Occlusion() * q.u[t];
    q.gap_sum += q.gap[t];
  }
  KeepAppearances(query, q.appearance_features);
  for (int t = n; t < q.width; ++t) {  // cyclic columns
    q.u[t] = q.u[t - n];
    q.gap[t] = q.gap[t - n];
  }
  // One row per requested symbol: a gather from the cost table, then two loops the compiler
  // vectorises (the cyclic copy and the query term).
  for (std::uint32_t left = symbols & ((1u << kSymbolCount) - 1); left != 0; left &= left - 1) {
    const int s = __builtin_ctz(left);
    const double* costs = half_table_.data() + static_cast<std::size_t>(s) * kSymbolCount;
    double* __restrict half = q.half.data() + static_cast<std::size_t>(s) * 2 * n;
    double* __restrict term = q.query_term.data() + static_cast<std::size_t>(s) * n;
    const double* __restrict u = q.u.data();
    const double* __restrict gap = q.gap.data();
    for (int t = 0; t < n; ++t) half[t] = costs[q.symbol[t]];
    std::copy(half, half + n, half + n);
    for (int t = 0; t < n; ++t) term[t] = gap[t] - half[t] * u[t];
  }
}

void AllRotationAlignment::KeepAppearances(const Fingerprint& f, std::vector<Feature>& out) const {
  out.clear();
  if (!costs_.uses_appearance()) return;
  const bool any = std::any_of(f.features.begin(), f.features.end(),
                               [](const Feature& x) { return !x.appearance.empty(); });
  if (any) out = f.features;
}

const char* AllRotationAlignment::kernel_name() const {
  return kKernelSets[level_].name;
}

bool AllRotationAlignment::HasAppearancePair(const PreparedReference& r, const PreparedQuery& q) {
  return !r.appearance_features.empty() && !q.appearance_features.empty();
}

// The per-feature half costs of an appearance pair: FeatureSubstitution·0.5, the factor of the
// reference's (cost·0.5)·(u_a + u_b), m rows of 2n cyclic columns.
void AllRotationAlignment::FillPairHalf(const PreparedReference& r, const PreparedQuery& q,
                                        std::vector<double>& out) const {
  const int m = r.m, n = q.n;
  out.resize(static_cast<std::size_t>(m) * 2 * n);
  for (int i = 0; i < m; ++i) {
    double* row = out.data() + static_cast<std::size_t>(i) * 2 * n;
    for (int t = 0; t < n; ++t) {
      row[t] = costs_.FeatureSubstitution(r.appearance_features[i], q.appearance_features[t]) * 0.5;
    }
    std::copy(row, row + n, row + n);
  }
}

double AllRotationAlignment::ExactRotationCost(const PreparedReference& reference,
                                               const PreparedQuery& query, int rotation) const {
  std::vector<double> row;
  detail::ExactInput in = MakeExactInput(reference, query);
  std::vector<double> pair_half;
  if (HasAppearancePair(reference, query)) {
    FillPairHalf(reference, query, pair_half);
    in.pair_half = pair_half.data();
  }
  return ExactCost(in, query.n == 0 ? 0 : rotation, row);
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

namespace {

// Exact minimum over the rotations 0 .. count − 1, for pairs the screening cannot certify.
RotationMatch ExactAllRotations(const PreparedReference& r, const PreparedQuery& q, int count,
                                int level, Scratch& s) {
  std::vector<int>& ks = s.candidates;
  ks.clear();
  for (int k = 0; k < count; ++k) ks.push_back(k);
  return ExactBest(MakeExactInput(r, q), ks, level, s.exact_row);
}

// The quantisation of one pair's screening.
struct ScreenScale {
  double gap_total;  // ΣGR + ΣGQ
  double h;          // bound of |I_k + C − D_k·inv|, in steps
  double inv;        // steps per cost unit
};

// Quantisation (see rotation_screen_kernel.h for the shifted DP). G bounds GR + GQ, hence
// −V' <= G on every cell, and inv maps G onto the uint16 range with room for the rounding.
// Per diagonal edge the integer cost c is within 1/2 + δ steps of −s'·inv, δ the double
// rounding of the quantisation (QuantiseInput: about eight roundings, each within 2^-53 of
// a magnitude <= M = (2·max skip + max half·(u_max,r + u_max,q))·inv + 1 steps, the
// reference's own rounding of sub included); a path has at most min(m, n) diagonal edges,
// so the integer DP of rotation k, I_k = S_k(m,n) − 65535, satisfies |I_k + C − D_k·inv| <= h
// with C = (ΣGR + ΣGQ)·inv. The extra 1/2 step of h covers the double arithmetic of the DP:
// the reference's D_k is within ((1 + 2^-53)^(m+n+1) − 1)·D_k of the real optimum (< 1e-7
// steps for m + n <= 8000), and C is as close.
ScreenScale ScaleFor(const PreparedReference& r, const PreparedQuery& q, double occlusion,
                     double max_half) {
  const int m = r.m;
  const int n = q.n;
  ScreenScale sc;
  sc.gap_total = r.gap_sum + q.gap_sum;
  const double g = sc.gap_total * (1.0 + 1e-9);
  const double inv_max = g > 0.0 ? std::min(detail::kScreenTop / g, 1e200) : 1.0;
  const double max_skip = std::abs(occlusion) * std::max(r.max_u, q.max_u);
  const double magnitude = (2.0 * max_skip + max_half * (r.max_u + q.max_u)) * inv_max + 1.0;
  const double delta = 2e-15 * magnitude;
  sc.h = (0.5 + delta) * std::min(m, n) + 0.5;
  sc.inv = g > 0.0 ? std::min((detail::kScreenTop - sc.h - 4.0) / g, 1e200) : 1.0;
  return sc;
}

detail::QuantiseInput QuantiseInputFor(const PreparedReference& r, const PreparedQuery& q,
                                       double inv) {
  detail::QuantiseInput qi;
  qi.m = r.m;
  qi.n = q.n;
  qi.width = q.width;
  qi.symbol = r.symbol.data();
  qi.u_r = r.u.data();
  qi.occlusion = r.occlusion;
  qi.half = q.half.data();
  qi.query_term = q.query_term.data();
  qi.inv = inv;
  return qi;
}

// The screening of `qi`'s pair, its cost rows in s.cost (filled by the kernel); no early abandon.
detail::ScreenInput ScreenInputFor(const detail::QuantiseInput& qi, Scratch& s) {
  s.cost.resize(static_cast<std::size_t>(qi.m) * qi.width);
  detail::ScreenInput in;
  in.m = qi.m;
  in.n = qi.n;
  in.width = qi.width;
  in.cost = s.cost.data();
  in.quantise = &qi;
  return in;
}

// Early abandon (see ScreenInput): after row i, a lane whose
//   min_j (S(i,j) + P_k(j)) − 65535 + FGR(i) − h − 1/2 > limit_steps + C
// has D_k > limit, where P_k(j) <= GQ_k(j)·inv and FGR(i) <= GR(i)·inv are floors.
void SetEarlyAbandon(const PreparedReference& r, const PreparedQuery& q, double limit,
                     const ScreenScale& sc, Scratch& s, detail::ScreenInput& in) {
  const int m = r.m;
  const int w = q.width;
  const double inv = sc.inv, h = sc.h;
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
    const double gap = r.occlusion * r.u[i - 1];
    gr_sum += gap;
    const double fgr = std::floor(gr_sum * down);
    s.abandon[i] = static_cast<std::int32_t>(
        std::floor(std::min(limit * inv + detail::kScreenTop - fgr + h + 0.5, 1e9)));
  }
  in.gap_prefix = s.prefix.data();
  in.abandon_above = s.abandon.data();
}

// Screens every rotation of `in`; false when every one is provably above the limit, else true
// with the rotations to re-score exactly in s.candidates (ascending).
bool ScreenCandidates(const detail::ScreenInput& in, double h, double limit_steps,
                      const detail::KernelSet& kernels, Scratch& s) {
  const int n = in.n;
  s.row.resize(static_cast<std::size_t>(n + 1) * kernels.screen_lanes * 2);
  std::vector<int>& screened = s.screened;
  screened.resize(n);
  if (!kernels.screen(in, s.row.data(), screened.data())) return false;

  int lowest = detail::kScreenAbandoned;
  for (int k = 0; k < n; ++k) lowest = std::min(lowest, screened[k]);
  if (lowest - h > limit_steps) return false;  // every D_k > limit
  // Rotation k can be the best only if the bottom of its interval reaches the top of the best
  // interval, and it matters only if that bottom is <= limit. Abandoned rotations never are.
  const double cut = std::min(lowest + h, limit_steps);
  std::vector<int>& ks = s.candidates;
  ks.clear();
  for (int k = 0; k < n; ++k) {
    if (screened[k] != detail::kScreenAbandoned && screened[k] - h <= cut) ks.push_back(k);
  }
  return true;
}

}  // namespace

std::optional<RotationMatch> AllRotationAlignment::BestWithin(const PreparedReference& r,
                                                              const PreparedQuery& q,
                                                              double limit) const {
  Scratch& s = ThreadScratch();
  const int m = r.m;
  const int n = q.n;
  const auto finish = [&](const RotationMatch& best) -> std::optional<RotationMatch> {
    if (best.cost > limit) return std::nullopt;
    return best;
  };
  if (HasAppearancePair(r, q)) {
    // Per-feature costs: no symbol-indexed screening; the portable exact DP on every rotation.
    FillPairHalf(r, q, s.pair_half);
    detail::ExactInput in = MakeExactInput(r, q);
    in.pair_half = s.pair_half.data();
    std::vector<int>& ks = s.candidates;
    ks.clear();
    for (int k = 0; k < std::max(n, 1); ++k) ks.push_back(k);
    return finish(ExactBest(in, ks, 0, s.exact_row));
  }
  const int path_length = m + n;
  if (n <= 1 || path_length > kMaxScreenedPathLength || !r.screenable || !q.screenable) {
    // One rotation (or none): nothing to screen. Huge pairs or negative/NaN u: no certified
    // bound.
    return finish(ExactAllRotations(r, q, std::max(n, 1), level_, s));
  }
  const ScreenScale sc = ScaleFor(r, q, costs_.Occlusion(), max_half_);
  if (!(sc.h < 0.25 * detail::kScreenTop) || !(sc.inv > 0.0)) {
    // Costs so large against the skips that the rounding bound is useless: exact everywhere.
    return finish(ExactAllRotations(r, q, n, level_, s));
  }
  const double offset = sc.gap_total * sc.inv;  // C
  const detail::QuantiseInput qi = QuantiseInputFor(r, q, sc.inv);
  detail::ScreenInput in = ScreenInputFor(qi, s);
  const double limit_steps = limit * sc.inv - offset;  // the limit in units of I_k; may be +inf
  if (limit_steps < 1e9) SetEarlyAbandon(r, q, limit, sc, s, in);
  if (!ScreenCandidates(in, sc.h, limit_steps, kKernelSets[level_], s)) return std::nullopt;
  return finish(ExactBest(MakeExactInput(r, q), s.candidates, level_, s.exact_row));
}

}  // namespace fp
