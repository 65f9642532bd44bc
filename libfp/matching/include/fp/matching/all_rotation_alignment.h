// Exact all-rotation global alignment, fast on one core: the same minimum over every cyclic
// rotation of the query as GlobalAlignment (Needleman–Wunsch at minimum cost, paper §4.1, with
// or without uncertainty), bit for bit, including the rotation chosen on ties (lowest k).
//
// Two stages. (1) Screening: the pair's costs are quantised to integer steps and the DP of all
// rotations runs at once, one rotation per uint16 SIMD lane (32 per vector with AVX-512BW,
// 16 with AVX2 or the portable kernel, chosen at run time; all compute the same integers), in
// the gap-shifted form where skips are free and only diagonal moves carry a cost
// (rotation_screen_kernel.h). A path has at most min(m, n) diagonal moves, each rounded by
// <= 1/2 step (plus the quantisation's own double rounding), so the rotation's integer value is
// within h ≈ min(m, n)/2 + 1/2 steps of the reference's double result D_k (the extra 1/2 step
// covers the double arithmetic). (2) Exact re-scoring: only the rotations whose interval
// reaches below the best interval's top are run again in double with the reference's
// operations (eight consecutive rotations per AVX-512 pass, four per AVX2 pass, or one at a
// time), so their D_k are the reference's bits; the others are provably worse. Pairs whose
// bound cannot be certified (huge lengths, one rotation) take the exact DP on every rotation.
// With a limit (BestWithin), the screening also stops once every rotation is provably above it.
//
// Trade-off against GlobalAlignment: much faster (docs/results.md "Matching costs") with
// identical costs and rotations, but no alignment path (use GlobalAlignment::MatchAtRotation for
// that) and a per-query preparation that pays off only when one query meets many references
// (MapMatcher). Fingerprints whose features carry appearances (cost_model.h) have per-feature
// costs: such a pair skips the screening and runs the exact DP on every rotation (still the
// reference's bits).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "fp/matching/cost_model.h"
#include "fp/model/fingerprint.h"

namespace fp {

/// Which instruction set the screening and exact kernels use. Every choice gives the same
/// results (tested); they differ only in speed.
enum class ScreenKernel {
  /// The widest the CPU supports: AVX-512BW, else AVX2, else portable; FP_KERNEL=avx2 or
  /// FP_KERNEL=portable in the environment caps it (to compare kernels on one machine).
  kAuto,
  kAvx2,      ///< AVX2 when the CPU supports it, else portable (never AVX-512)
  kPortable,  ///< the portable kernel, always (tests use it to check the fallback path)
};

/// Options of AllRotationAlignment, fixed at construction.
struct AllRotationOptions {
  /// Uncertainty-weighted costs (paper §4.1) as GlobalAlignment(costs, true); else plain.
  bool with_uncertainty = true;
  ScreenKernel kernel = ScreenKernel::kAuto;
};

/// A reference fingerprint (the DP's rows) in the engine's layout. Built by
/// AllRotationAlignment::PrepareReference; valid only with the engine that built it.
struct PreparedReference {
  int m = 0;
  std::vector<std::uint8_t> symbol;  ///< SymbolIndex per feature
  std::vector<double> u;             ///< uncertainty, or 1 when uncertainty is off
  /// The skip cost of feature i, as the reference computes it, is occlusion·u[i]: formed where
  /// it is used rather than stored, since a stored copy would cost 8 bytes per feature of every
  /// map node and the product is the same bits either way.
  double occlusion = 0.0;
  double gap_sum = 0.0;  ///< sum of the skip costs (double, in feature order)
  double max_u = 0.0;    ///< largest u (0 for an empty reference)
  /// All u finite and >= 0, so every cost is >= 0, which the screening's bounds assume;
  /// otherwise the engine runs the exact DP on every rotation.
  bool screenable = true;
  /// The features, kept only when the cost model uses appearance and one of them has one:
  /// a pair of two such fingerprints has per-feature costs (cost_model.h), which the
  /// symbol-indexed screening cannot express, so it takes the exact DP on every rotation.
  std::vector<Feature> appearance_features;
};

/// A query fingerprint (the DP's columns, rotated) in the engine's layout: per-column data
/// repeated cyclically over `width` >= 2n columns so every rotation reads contiguous memory.
/// For each of the kSymbolCount reference symbols σ (only those a caller asked for are
/// filled): HalfRow(σ)[t] = cost(σ, Q_t)·0.5 for t < 2n (cyclic), the factor of the reference's
/// substitution cost (cost·0.5)·(u_a + u_b), and QueryTermRow(σ)[t] = skip(Q_t) −
/// HalfRow(σ)[t]·u(Q_t) for t < n, the part of −s' (rotation_screen_kernel.h) that depends on
/// the query alone, so that the screening quantises −s' = skip(R_i) + QueryTermRow − half·u(R_i).
struct PreparedQuery {
  int n = 0;
  int width = 0;
  std::vector<std::uint8_t> symbol;          ///< n entries
  std::vector<double> u;                     ///< width entries
  std::vector<double> gap;                   ///< width entries
  std::vector<double> half;                  ///< kSymbolCount rows of 2n entries
  std::vector<double> query_term;            ///< kSymbolCount rows of n entries
  double gap_sum = 0.0;                      ///< sum of the n gaps (double)
  double max_u = 0.0;                        ///< largest u (0 for an empty query)
  bool screenable = true;                    ///< as PreparedReference::screenable
  std::vector<Feature> appearance_features;  ///< as PreparedReference::appearance_features

  const double* HalfRow(int symbol_index) const {
    return half.data() + static_cast<std::size_t>(symbol_index) * 2 * n;
  }
  const double* QueryTermRow(int symbol_index) const {
    return query_term.data() + static_cast<std::size_t>(symbol_index) * n;
  }
};

/// The result of an all-rotation alignment.
struct RotationMatch {
  double cost = 0.0;  ///< == GlobalAlignment::Cost, bit for bit
  int rotation = 0;   ///< == GlobalAlignment::Match(...).rotation (lowest k on ties)
  int rescored = 0;   ///< rotations re-run exactly in double (diagnostic)
};

class AllRotationAlignment {
 public:
  explicit AllRotationAlignment(const CostModel& costs,
                                const AllRotationOptions& options = AllRotationOptions());

  /// The reference in the engine's layout (any size, 0 included).
  PreparedReference PrepareReference(const Fingerprint& reference) const;
  /// The query in the engine's layout (any size, 0 included).
  PreparedQuery PrepareQuery(const Fingerprint& query) const;

  /// Minimum cost over all rotations of the query and the best rotation; equals
  /// GlobalAlignment(costs, with_uncertainty) exactly. Empty query: rotation 0.
  RotationMatch Best(const Fingerprint& reference, const Fingerprint& query) const;
  /// Best(...).cost.
  double Cost(const Fingerprint& reference, const Fingerprint& query) const;

  /// As Best, on prepared fingerprints, with a limit: returns the exact result when its cost
  /// is <= limit, std::nullopt when the cost is provably > limit (then nothing exact is run for
  /// rotations above the limit, and the DP stops early once every rotation is above it).
  /// limit = +infinity gives Best. Thread-safe (per-thread scratch).
  std::optional<RotationMatch> BestWithin(const PreparedReference& reference,
                                          const PreparedQuery& query, double limit) const;

  /// Exact cost of one rotation k in [0, max(n, 1)), the reference's double arithmetic.
  double ExactRotationCost(const PreparedReference& reference, const PreparedQuery& query,
                           int rotation) const;

  /// True when the CPU's AVX2 may be used (the AVX2 or AVX-512 kernels run).
  bool uses_avx2() const { return level_ >= 1; }
  /// True when the AVX-512BW kernels run.
  bool uses_avx512() const { return level_ >= 2; }
  /// The kernels that run: "avx512bw", "avx2" or "portable".
  const char* kernel_name() const;
  bool with_uncertainty() const { return options_.with_uncertainty; }
  const CostModel& costs() const { return costs_; }

 private:
  void PrepareReferenceInto(const Fingerprint& reference, PreparedReference& out) const;
  // Fills `out`; rows of the half-cost table for symbols outside `symbols` (a bit mask) are
  // left as they were, for a caller that pairs the query with references using only those.
  void PrepareQueryInto(const Fingerprint& query, PreparedQuery& out,
                        std::uint32_t symbols = ~0u) const;
  // The features of `f` when they carry appearances the cost model uses, else nothing.
  void KeepAppearances(const Fingerprint& f, std::vector<Feature>& out) const;
  static bool HasAppearancePair(const PreparedReference& r, const PreparedQuery& q);
  void FillPairHalf(const PreparedReference& r, const PreparedQuery& q,
                    std::vector<double>& out) const;

  CostModel costs_;
  AllRotationOptions options_;
  int level_ = 0;  // 0 portable, 1 AVX2, 2 AVX-512BW (rotation_screen_kernel.h KernelSet)
  // cost(a, b)·0.5 for symbol indices a, b (a of the reference), and its largest value.
  std::vector<double> half_table_;
  double max_half_ = 0.0;
};

}  // namespace fp
