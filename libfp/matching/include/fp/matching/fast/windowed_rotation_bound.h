// A lower bound of the all-rotation global alignment cost (paper §4.1) that keeps the order of the
// features, at a fraction of the exact screening's cost (docs/results.md "Matching costs") and with
// no per-pair cost table: the MapMatcher's second filter, after the order-free bounds of
// alignment_bounds.h.
//
// It relaxes the exact problem twice, each time to a minimum over more paths or lower costs:
// (1) Rotation windows: in the gap-shifted DP (rotation_screen_kernel.h) skips are free and a
//     rotation's cost is GR + GQ + the sum of s' = sub − skip_a − skip_b over its diagonal
//     moves. One DP over n + W − 1 columns starting at column W·l contains every path of the
//     rotations W·l .. W·l + W − 1 (prolonged by free skips), so its value is <= each of
//     theirs. 16 lanes × W >= n rotations: one SIMD pass covers all rotations.
// (2) Symbol-level rows: s' = u_a·(T/2 − occ) + u_b·T/2 − skip_b is linear in the reference
//     feature's u_a; over a band of u (6 bands: <= 0.6, 0.7, 0.8, 0.9, 0.99, 1) its minimum is
//     at the band's upper end when T/2 <= occ, else at its lower end. So one row per (symbol,
//     band) and query column, built once per query, lower-bounds every node's s'.
// The integer DP has the screening's rounding bound (1/2 step per diagonal move plus 1/2);
// the bound is returned only as "provably above the limit".
//
// Trade-off against the exact screening (AllRotationAlignment::BestWithin): a cheaper pass and
// no per-node quantisation, but looser by up to W − 1 extra diagonal moves and the u bands, so
// it only rejects; survivors go through the exact path.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "fp/matching/all_rotation_alignment.h"
#include "fp/matching/cost_model.h"

namespace fp {

/// A query in the bound's layout (per-query rows for every symbol and u band).
struct WindowedQuery {
  int n = 0;
  int window = 1;   ///< W
  int columns = 0;  ///< n + W − 1
  int row_stride = 0;
  double inv = 1.0;  ///< steps per cost unit
  double gap_sum = 0.0;
  std::vector<std::uint16_t> rows;  ///< kSymbolCount·kBands rows, then one row of zeros
  std::vector<int> offset;
};

class WindowedRotationBound {
 public:
  static constexpr int kBands = 6;

  /// For references of at most `max_reference_size` features whose u lie in [u_min, u_max]
  /// (u counts as 1 without uncertainty). `avx512`: AbovePair runs two references per pass.
  WindowedRotationBound(const CostModel& costs, bool with_uncertainty, bool avx2,
                        int max_reference_size, double u_min, double u_max, bool avx512 = false);

  /// Per reference feature: its (symbol, u band) row, symbol·kBands + band < 133. A byte each (a
  /// map keeps them for every node). The bands' inner edges are fixed, so a reference's rows stay
  /// valid when the bound is rebuilt for a wider u range or larger references.
  std::vector<std::uint8_t> RowIndex(const PreparedReference& reference) const;
  /// The query's rows (O(22·6·n)).
  WindowedQuery Prepare(const PreparedQuery& query) const;
  /// True only if the exact all-rotation cost (as GlobalAlignment computes it) is > limit.
  /// False for empty or one-feature queries and empty references (no screening).
  bool Above(const PreparedReference& reference, const std::vector<std::uint8_t>& row_index,
             const WindowedQuery& query, double limit) const;
  /// Above for two references: {Above(a), Above(b)}, in one SIMD pass with AVX-512 (the two
  /// DPs side by side; on Zen 5 class CPUs a 512-bit operation costs what a 256-bit one does).
  std::array<bool, 2> AbovePair(const PreparedReference& a, const std::vector<std::uint8_t>& rows_a,
                                const PreparedReference& b, const std::vector<std::uint8_t>& rows_b,
                                const WindowedQuery& query, double limit) const;

 private:
  // The verdict from the DP's smallest lane value.
  static bool Rejects(const PreparedReference& r, const WindowedQuery& q, int lowest, double limit);

  CostModel costs_;
  bool with_uncertainty_;
  bool avx2_;
  bool avx512_;
  int max_reference_size_;
  std::array<double, kBands> band_low_{};
  std::array<double, kBands> band_high_{};
};

}  // namespace fp
