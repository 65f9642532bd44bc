// The minimum-energy matcher: the older baseline of the fingerprint lineage (Lamon et al.
// 2001), which borrowed ordered matching from stereo correspondence. Features are matched in
// order (no crossings) and every choice adds energy:
//   matched pair (r, q):  mismatch·[sym(r) != sym(q)] + λ · |angle(bearing(r) − bearing(q) − ψ)| /
//   π occluded feature:     κ
// with κ = min_energy_occlusion, mismatch = min_energy_mismatch, λ =
// min_energy_displacement_weight (CostOptions) and ψ the heading hypothesis. Unlike global
// alignment it knows nothing of feature similarity (any two different symbols cost the same)
// nor of uncertainty, but it does penalise angular displacement, as disparity in stereo.
// For each cyclic rotation k of the query, ψ is estimated by a first ordered matching without
// the displacement term (circular mean of the bearing differences of its identical pairs;
// ψ = bearing(R_0) − bearing(Q_k) when there are none); the energy of rotation k is then the
// minimum of the full energy with that ψ. The result is the minimum over k.
#pragma once

#include "fp/matching/cost_model.h"
#include "fp/matching/matcher.h"

namespace fp {

class MinimumEnergy : public Matcher {
 public:
  explicit MinimumEnergy(const CostOptions& options);

  MatcherKind kind() const override { return MatcherKind::kMinimumEnergy; }
  MatchResult Match(const Fingerprint& reference, const Fingerprint& query) const override;
  double Cost(const Fingerprint& reference, const Fingerprint& query) const override;
  MatchResult MatchAtRotation(const Fingerprint& reference, const Fingerprint& query,
                              int rotation) const override;

 private:
  struct Rotation {
    double energy;
    double psi;
    std::vector<AlignedPair> path;
  };
  Rotation MatchRotation(const Fingerprint& r, const Fingerprint& q, int k,
                         std::vector<double>& scratch) const;

  double occlusion_;
  double mismatch_;
  double displacement_weight_;
};

}  // namespace fp
