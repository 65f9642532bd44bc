// Lower bounds of the all-rotation global alignment cost (paper §4.1, with or without
// uncertainty) that cost O(alphabet) per pair instead of O(m·n²): the MapMatcher uses them to
// skip nodes that cannot enter a query's top-k. They never exceed the exact cost, for every
// rotation at once (they ignore the order of the features, so rotation does not matter).
//
// Notation: a feature x has uncertainty u_x (1 when uncertainty is off), skip(x) = occ·u_x,
// align(a, b) = T(a, b)·(u_a + u_b)/2 (T the symbol table, T(σ, σ) = 0). Every alignment pairs
// some features and skips the rest, so its cost splits exactly into one share per feature:
//   a skipped feature x carries occ·u_x; an aligned pair (a, b) gives T(a,b)·u_a/2 to a and
//   T(a,b)·u_b/2 to b.
// Length bound: at least |m − n| features of the longer side are skipped, so the cost is at
//   least occ · (sum of the |m − n| smallest u of the longer side).
// Symbol-histogram bound: with c_R(σ), c_Q(σ) the counts of symbol σ, at most min(c_R, c_Q)
//   reference σ-features are aligned with query σ-features (a query feature is aligned at
//   most once). Each of the other >= c_R(σ) − c_Q(σ) reference σ-features is skipped (share
//   occ·u) or aligned with a query feature of another symbol s (share T(σ,s)·u/2), so its share
//   is at least u·δ_R(σ), δ_R(σ) = min(occ, min over symbols s ≠ σ present in Q of T(σ,s)/2).
//   Summing the smallest such u per symbol, on both sides (shares are disjoint), bounds the
//   cost. With uncertainty the bound weights by the cheapest u exactly as the costs do.
// The MapMatcher takes the larger of the two. Both are computed in double; a relative margin
// of 1e-9 (far above the rounding of these short sums and of the reference's DP) keeps them
// below the reference's double result.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "fp/matching/cost_model.h"
#include "fp/model/fingerprint.h"

namespace fp {

/// The per-fingerprint data the bounds need (computed once per map node or query).
struct BoundProfile {
  int size = 0;
  /// Bit σ set when symbol σ occurs.
  std::uint32_t symbols = 0;
  /// count[σ] = features of symbol σ.
  std::array<std::uint16_t, kSymbolCount> count{};
  /// start[σ]: where symbol σ's block begins in symbol_prefix (count[σ] + 1 entries: the sums
  /// of its 0, 1, ... smallest u).
  std::array<std::uint16_t, kSymbolCount> start{};
  std::vector<double> symbol_prefix;
  /// Sums of the 0, 1, ..., size smallest u over all features.
  std::vector<double> u_prefix;

  /// Heap bytes plus the object itself.
  std::size_t bytes() const;
};

/// The profile of a fingerprint; u counts as 1 when `with_uncertainty` is false.
BoundProfile MakeBoundProfile(const Fingerprint& f, bool with_uncertainty);

/// Many references' profiles packed for streaming (one fixed record per reference and one
/// contiguous array of prefix sums, stored as floats rounded down so that the bounds computed
/// from them stay lower bounds). A record's floats: the sums of the 1, 2, ..., size smallest u,
/// then per symbol in index order the sums of its 1, 2, ..., count smallest u (2·size in all).
/// The sums of none (0) and the blocks' starts (the counts' running sum) are not stored: a map
/// node then costs 60 bytes and 8 per feature here, not 104 and 8 per feature plus 92.
class PackedBoundProfiles {
 public:
  /// Room for `references` more references of `features` features in all, so that a map
  /// prepared node by node holds no spare capacity (a vector grown by doubling can hold
  /// almost as much again unused: docs/results.md "Memory per node").
  void Reserve(std::size_t references, std::size_t features);
  /// Appends one reference's profile; its index is size() before the call.
  void Add(const BoundProfile& profile);
  /// Replaces reference i's profile. Its values are appended (the old ones stay unused until
  /// they outweigh the live ones, when the store is compacted), so that no other moves.
  void Replace(std::size_t i, const BoundProfile& profile);
  std::size_t size() const { return records_.size(); }
  /// Bytes held for reference i (its record and its prefix sums).
  std::size_t bytes(std::size_t i) const;

 private:
  friend class AlignmentLowerBound;
  struct Record {
    std::uint32_t offset = 0;  // into values_, as above
    std::uint32_t length = 0;  // floats from offset (2·size; counted, as a count may saturate)
    std::uint32_t symbols = 0;
    std::uint16_t size = 0;
    std::array<std::uint16_t, kSymbolCount> count{};
  };
  // The values of `p` appended to values_, in record `r`.
  void Store(const BoundProfile& p, Record& r);

  std::vector<Record> records_;
  std::vector<float> values_;
  std::size_t unused_values_ = 0;  // replaced records' old values
};

/// The two bounds for one cost table. Immutable; cheap to copy.
class AlignmentLowerBound {
 public:
  explicit AlignmentLowerBound(const CostModel& costs);

  /// occ · (sum of the |m − n| smallest u of the longer side); 0 for equal sizes.
  double Length(const BoundProfile& reference, const BoundProfile& query) const;
  /// The symbol-histogram bound above; 0 for identical multisets of symbols.
  double Histogram(const BoundProfile& reference, const BoundProfile& query) const;
  /// max(Length, Histogram) lowered by the safety margin: <= the exact all-rotation cost.
  double Bound(const BoundProfile& reference, const BoundProfile& query) const;
  /// Bound for packed reference i; never above Bound(reference i, query).
  double Bound(const PackedBoundProfiles& references, std::size_t i,
               const BoundProfile& query) const;

 private:
  // δ(σ) for the symbols present in the other fingerprint (mask), see the file comment.
  double Delta(int symbol, std::uint32_t other_symbols) const;

  double occlusion_;
  // Per symbol σ: the other symbols ordered by increasing T(σ, s)/2, for Delta's early exit.
  std::array<std::array<std::uint8_t, kSymbolCount - 1>, kSymbolCount> order_{};
  std::array<std::array<double, kSymbolCount>, kSymbolCount> half_{};
};

}  // namespace fp
