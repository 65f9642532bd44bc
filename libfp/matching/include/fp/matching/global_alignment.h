// Global alignment (Needleman & Wunsch 1970) of two fingerprints at minimum cost, paper §4.1,
// with or without the feature uncertainties weighting the costs (see cost_model.h).
//
// V(0,j) and V(i,0) accumulate occlusions; V(i,j) = min(V(i-1,j-1) + align(R_i, Q_j),
// V(i-1,j) + skip(R_i), V(i,j-1) + skip(Q_j)); the cost of a rotation is V(m,n). The query is
// rotated cyclically (all n rotations, O(m·n²) per pair); the pairwise cost table is computed
// once per pair and shared by all rotations, and rotations only re-index its columns.
#pragma once

#include <functional>

#include "fp/matching/cost_model.h"
#include "fp/matching/matcher.h"

namespace fp {

class GlobalAlignment : public Matcher {
 public:
  GlobalAlignment(const CostModel& costs, bool with_uncertainty);

  MatcherKind kind() const override {
    return with_uncertainty_ ? MatcherKind::kGlobalAlignmentWithUncertainty
                             : MatcherKind::kGlobalAlignment;
  }
  MatchResult Match(const Fingerprint& reference, const Fingerprint& query) const override;
  double Cost(const Fingerprint& reference, const Fingerprint& query) const override;

  /// The result of Match restricted to one rotation (cost, path and heading of that rotation):
  /// Match(r, q) == MatchAtRotation(r, q, Match(r, q).rotation). Callers that already know the
  /// best rotation (MapMatcher, RankReferences) get the path in O(m·n) instead of O(m·n²).
  /// Throws fp::Error for a rotation out of range (as CostAtRotation).
  MatchResult MatchAtRotation(const Fingerprint& reference, const Fingerprint& query,
                              int rotation) const override;

  /// The cheapest rotation (lowest k on ties) whose match `agrees` accepts, with its path and
  /// heading; cost +inf, rotation 0 and no path when none does. The pair's cost table is made
  /// once and every rotation's cost computed without a path; paths are traced cheapest first
  /// only until one agrees (MatchWithinHeading: the heading is only known from a path).
  MatchResult BestAgreeing(const Fingerprint& reference, const Fingerprint& query,
                           const std::function<bool(const MatchResult&)>& agrees) const;

  /// Cost of aligning the reference with the query read from its feature `rotation`
  /// (0 <= rotation < query.size(), or 0 for an empty query).
  double CostAtRotation(const Fingerprint& reference, const Fingerprint& query, int rotation) const;

  const CostModel& costs() const { return costs_; }
  bool with_uncertainty() const { return with_uncertainty_; }

 private:
  struct PairTable;
  PairTable Tabulate(const Fingerprint& reference, const Fingerprint& query) const;
  double RotationCost(const PairTable& t, int rotation, std::vector<double>& row) const;
  int BestRotation(const PairTable& t, double* best_cost) const;
  MatchResult Traceback(const PairTable& t, const Fingerprint& reference, const Fingerprint& query,
                        int rotation) const;
  static void CheckRotation(const Fingerprint& query, int rotation);

  CostModel costs_;
  bool with_uncertainty_;
};

}  // namespace fp
