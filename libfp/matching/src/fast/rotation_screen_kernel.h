// Private to libfp: the uint16 screening kernel of the all-rotation alignment
// (all_rotation_alignment.h), written once over a vector type `Ops` of L uint16 lanes
// (rotation_screen_kernel.inc) and instantiated three times: with AVX-512BW intrinsics, L = 32
// (rotation_screen_avx512.cpp, compiled with -mavx512f -mavx512bw), with AVX2 intrinsics,
// L = 16 (rotation_screen_avx2.cpp, compiled with -mavx2), and with SSE2 or plain arrays,
// L = 16 (rotation_screen_portable.cpp, any CPU). Each of the first two TUs holds nothing
// else, so no wide instruction can leak into code that runs on CPUs without it. All compute
// the same integer per rotation (a lane's DP does not depend on its neighbours), so the
// dispatch cannot change a result.
//
// The DP is Needleman–Wunsch at minimum cost in the gap-shifted form
//   V'(i,j) = V(i,j) − GR(i) − GQ(j),  GR, GQ the prefix sums of the skip costs,
//   V'(i,j) = min(V'(i−1,j−1) + s'(i,j), V'(i−1,j), V'(i,j−1)),  s' = sub − gap_r − gap_q,
// whose borders are all 0 and whose skip moves are free: 3 operations per cell instead of 5.
// s' may be clamped to <= 0 without changing V (if sub > gap_r + gap_q the diagonal move is
// dominated by skipping both), so the kernel stores S = 65535 + V'·inv as uint16 and the cost
// as c = −s'·inv >= 0: S(i,j) = min(S(i−1,j−1) ⊖ c(i,j), S(i−1,j), S(i,j−1)) with a
// saturating subtract ⊖. V' >= −(GR + GQ) and the caller picks inv so that S never reaches 0.
//
// Lane l of vector group g is rotation k = L·g + l of the query (lanes past the last rotation
// repeat rotations k − n: the columns are cyclic, so they are valid, merely redundant). Rows
// are processed in strips of four: four independent dependency chains per column, and the
// row buffer is read and written once per strip.
#pragma once

#include <cstdint>

namespace fp {
namespace detail {

/// Border value of the shifted DP (V' = 0).
inline constexpr int kScreenTop = 65535;
/// Lanes of the windowed kernel (rotation windows per pass, windowed_rotation_bound.h).
inline constexpr int kWindowLanes = 16;
/// The most lanes (rotations per group) of any screening kernel.
inline constexpr int kMaxScreenLanes = 32;
/// Marks a rotation whose DP was abandoned (its cost is provably above the limit).
inline constexpr int kScreenAbandoned = 1 << 30;

/// Inputs of the quantisation of one pair's costs (see all_rotation_alignment.cpp):
///   cost[i·width + t] = floor(clamp((gap_r[i] + term_σ[t] − half_σ[t]·u_r[i])·inv + 1/2,
///                                   0, 65535)),   σ = symbol[i], gap_r[i] = occlusion·u_r[i],
/// in double without FMA (the same integers in both instantiations), where term_σ and half_σ
/// are PreparedQuery::QueryTermRow(σ) and HalfRow(σ): −s'(i, t)·inv rounded to nearest.
struct QuantiseInput {
  int m = 0, n = 0, width = 0;
  const std::uint8_t* symbol = nullptr;  ///< reference symbols, m
  const double* u_r = nullptr;           ///< reference u, m
  double occlusion = 0.0;                ///< reference skip i = occlusion·u_r[i]
  const double* half = nullptr;          ///< query half-costs, kSymbolCount rows of 2n
  const double* query_term = nullptr;    ///< kSymbolCount rows of n
  double inv = 1.0;                      ///< steps per cost unit
};

/// Inputs of one (reference, query) screening, quantised to integer steps by the caller.
struct ScreenInput {
  int m = 0;      ///< reference features (DP rows)
  int n = 0;      ///< query features (DP columns), >= 1
  int width = 0;  ///< columns per row of `cost`, >= n + L·groups
  /// cost[i·width + t] = c(R_i, Q_{t mod n}) >= 0 as QuantiseInput says. The kernel fills the
  /// rows from `quantise` as the DP reaches them (an abandoned DP never quantises the rest).
  std::uint16_t* cost = nullptr;
  const QuantiseInput* quantise = nullptr;
  /// Early abandon (optional, nullptr: never). gap_prefix[t] (t <= width) is a lower bound of
  /// the quantised sum of the query skips of columns [0, t), cyclic; after row i (1-based) of
  /// a strip's end, lane k is provably above the limit if
  ///   min_j (S(i,j) + gap_prefix[k + j] − gap_prefix[k]) > abandon_above[i].
  const std::int32_t* gap_prefix = nullptr;
  const std::int32_t* abandon_above = nullptr;
};

/// Inputs of the exact double DP of rotations (the reference's arithmetic): the substitution
/// cost of cell (i, t) is computed where it is used, half_σ[t]·(u_r[i] + u_q[t]) with
/// σ = symbol[i], as the reference's (cost·0.5)·(u_a + u_b).
struct ExactInput {
  int m = 0, n = 0;
  const std::uint8_t* symbol = nullptr;  ///< reference symbols, m
  const double* u_r = nullptr;           ///< m
  double occlusion = 0.0;                ///< reference skip i = occlusion·u_r[i]
  const double* half = nullptr;          ///< kSymbolCount rows of 2n (cyclic)
  const double* u_q = nullptr;           ///< >= 2n, cyclic
  const double* gap_q = nullptr;         ///< >= 2n, cyclic
  /// Features with appearances: m rows of 2n (cyclic), the half cost of each reference
  /// feature against each query column, used instead of half[symbol]. Only the portable
  /// exact DP (all_rotation_alignment.cpp ExactCost) reads it; the SIMD kernels never see it.
  const double* pair_half = nullptr;
};

/// out[l] = the reference's double cost of rotation k + l, l in [0, 4) (AVX2) or [0, 8)
/// (AVX-512), for 0 <= k <= n − lanes: the reference's operations per lane (add, then min;
/// IEEE, no FMA), so each lane holds the bits of GlobalAlignment's RotationCost. `row` holds
/// (n + 1)·lanes doubles.
using ExactFunction = void (*)(const ExactInput& in, int k, double* row, double* out);
void ExactRotations4Avx2(const ExactInput& in, int k, double* row, double* out);
void ExactRotations8Avx512(const ExactInput& in, int k, double* row, double* out);

/// Writes out[k] for k in [0, n): S_k(m, n) − 65535 (<= 0), or kScreenAbandoned for rotations
/// abandoned early. Returns false when every rotation was abandoned. `scratch` holds
/// (n + 1)·lanes·2 uint16.
using ScreenFunction = bool (*)(const ScreenInput& in, std::uint16_t* scratch, int* out);

bool ScreenRotationsPortable(const ScreenInput& in, std::uint16_t* scratch, int* out);
bool ScreenRotationsAvx2(const ScreenInput& in, std::uint16_t* scratch, int* out);
bool ScreenRotationsAvx512(const ScreenInput& in, std::uint16_t* scratch, int* out);

/// One instruction set's kernels, as the engine dispatches them.
struct KernelSet {
  const char* name;  ///< "avx512bw", "avx2" or "portable"
  int screen_lanes;  ///< rotations per screening group
  ScreenFunction screen;
  int exact_lanes;  ///< rotations per exact pass; 1: the scalar DP (exact == nullptr)
  ExactFunction exact;
};

/// Inputs of the windowed screening (windowed_rotation_bound.h): lane l covers the rotations
/// [W·l, W·l + W) in one DP over n + W − 1 columns, with per-query cost rows shared by all
/// nodes; cell (i, j) reads rows[row_index[i]·row_stride + offset[j]].
struct WindowInput {
  int m = 0;
  int columns = 0;  ///< n + W − 1
  const std::uint16_t* rows = nullptr;
  int row_stride = 0;
  const std::uint8_t* row_index = nullptr;  ///< m entries
  const int* offset = nullptr;              ///< columns + 1 entries, offset[0] unused
};

/// Two references' windowed DPs against one query at once, A in lanes 0–15 and B in lanes
/// 16–31 of a 512-bit vector: each row reads A's and B's row tables (`zero_row`, a row of
/// zeros, past the shorter one's last row: a zero cost leaves its final value unchanged, as
/// S is non-increasing along rows and columns).
struct WindowPairInput {
  int m_a = 0, m_b = 0;
  int columns = 0;
  const std::uint16_t* rows = nullptr;
  int row_stride = 0;
  const std::uint8_t* row_index_a = nullptr;  ///< m_a entries
  const std::uint8_t* row_index_b = nullptr;  ///< m_b entries
  int zero_row = 0;
  const int* offset = nullptr;
};

/// The smallest lane value S(m, columns) − 65535 (<= 0) of the windowed DP. `scratch` holds
/// (columns + 1)·kWindowLanes uint16.
using WindowFunction = int (*)(const WindowInput& in, std::uint16_t* scratch);
int WindowScreenPortable(const WindowInput& in, std::uint16_t* scratch);
int WindowScreenAvx2(const WindowInput& in, std::uint16_t* scratch);
/// WindowScreen of A and of B (AVX-512BW only); `scratch` holds (columns + 1)·32 uint16.
void WindowScreenPairAvx512(const WindowPairInput& in, std::uint16_t* scratch, int* lowest_a,
                            int* lowest_b);

}  // namespace detail
}  // namespace fp
