// Matching fingerprints of more than one ring (feature.h: the camera's lower band is ring 1,
// further band layers rings 2 and up, vision_features.h). Each ring is a circular string of
// its own; it is matched with the same ring of the other fingerprint by the matcher of the
// kind asked for, over all of that ring's rotations, and the costs add, a lower band's rings
// (the odd ones) weighted by CostOptions::lower_ring_weight. A band layer is one more pair of
// rings, so its cost adds like the others': the costs of a camera with five layers are about
// five times those of one (only their order matters to the rankings).
//
// Why apart and not one string: the two bands' features at nearly one bearing come in either
// order, and the order is what the alignment relies on (docs/design.md "The lower band";
// docs/results.md "Camera features"). The rings are not forced to one common rotation: each finds
// its own, which also lets a ring with few features lose little.
//
// A pair in which neither fingerprint has a feature outside ring 0 (every fingerprint of the
// lasers, of the default camera and of files without rings) is matched by the inner
// matcher unchanged, bit for bit; the rings of a band layer in whose lower band either
// fingerprint has a feature by the ringed matcher, which MakeMatcher gives the lower occlusion
// cost of photos (CostOptions::ringed_occlusion_cost), the wall ring of another layer by the
// inner matcher. So each layer costs what it would cost alone, as a fingerprint of its own. When
// the inner matcher is a global alignment each ring's cost comes from the exact all-rotation engine
// (all_rotation_alignment.h, equal to it bit for bit) and only the best rotation's path is traced,
// as RankReferences does for one ring.
#pragma once

#include <memory>
#include <optional>

#include "fp/matching/all_rotation_alignment.h"
#include "fp/matching/matcher.h"

namespace fp {

class RingMatcher : public Matcher {
 public:
  /// `inner` matches a pair with nothing outside ring 0, and the wall ring of a band layer in
  /// whose lower band neither has a feature; `ringed_matcher` the rings of every other layer
  /// (MakeMatcher gives it CostOptions::ringed_occlusion_cost). Both must be of one kind.
  /// `lower_ring_weight` (>= 0) multiplies the cost of each lower band's ring.
  RingMatcher(std::unique_ptr<Matcher> inner, double lower_ring_weight,
              std::unique_ptr<Matcher> ringed_matcher);

  MatcherKind kind() const override { return inner_->kind(); }
  /// Cost: Σ over rings of weight · the ring's cost. Heading: ring 0's alignment (the first ring
  /// in which both have features when either has nothing in ring 0). Path: every ring's path, in
  /// ring order, its indices into the fingerprints as given. Rotation: ring 0's, as an index into
  /// `query`.
  MatchResult Match(const Fingerprint& reference, const Fingerprint& query) const override;
  double Cost(const Fingerprint& reference, const Fingerprint& query) const override;
  /// The ring of query feature `rotation` is read from that feature; the other rings take
  /// their best rotations (the rings have no common rotation, see above).
  MatchResult MatchAtRotation(const Fingerprint& reference, const Fingerprint& query,
                              int rotation) const override;

  /// The matcher of a pair without rings.
  const Matcher& inner() const { return *inner_; }
  /// The matcher of the rings of a band layer with a lower-band feature.
  const Matcher& ringed() const { return *ringed_; }

 private:
  /// One ring's match / cost by the ringed matcher (through engine_ when it has one) when
  /// `ringed_ring`, else by the inner matcher.
  MatchResult MatchRing(const Fingerprint& reference, const Fingerprint& query,
                        bool ringed_ring) const;
  double CostOfRing(const Fingerprint& reference, const Fingerprint& query, bool ringed_ring) const;
  /// A ring's weight in the pair's cost: lower_ring_weight for a lower band's ring, else 1.
  double RingWeight(int ring) const { return IsLowerBandRing(ring) ? lower_ring_weight_ : 1.0; }

  std::unique_ptr<Matcher> inner_;
  double lower_ring_weight_;
  std::unique_ptr<Matcher> ringed_;
  /// The all-rotation engine of a global-alignment ringed() matcher; none for minimum energy.
  std::optional<AllRotationAlignment> engine_;
};

}  // namespace fp
