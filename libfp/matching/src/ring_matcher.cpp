#include "fp/matching/ring_matcher.h"

#include <algorithm>
#include <string>
#include <vector>

#include "fp/common/error.h"
#include "fp/matching/global_alignment.h"

namespace fp {
namespace {

// One ring of a fingerprint as a fingerprint of its own (its id, for the inner matcher's
// messages), with where each of its features is in the whole one.
struct RingPart {
  Fingerprint fingerprint;
  std::vector<int> index;
};

// The rings a pair uses: one more than the highest ring of either fingerprint.
int RingsUsed(const Fingerprint& reference, const Fingerprint& query) {
  int used = 1;
  for (const Fingerprint* f : {&reference, &query}) {
    for (std::size_t i = 0; i < f->features.size(); ++i) {
      // The codec and the builder check rings; a fingerprint made in code may not have been.
      if (f->features[i].ring >= kRingCount) {
        throw Error("fingerprint '" + f->id + "': feature " + std::to_string(i + 1) + " in ring " +
                    std::to_string(f->features[i].ring) + ", not in [0, " +
                    std::to_string(kRingCount - 1) + "]");
      }
      used = std::max(used, f->features[i].ring + 1);
    }
  }
  return used;
}

std::vector<RingPart> SplitRings(const Fingerprint& f, int rings) {
  std::vector<RingPart> parts(static_cast<std::size_t>(rings));
  for (RingPart& part : parts) part.fingerprint.id = f.id;
  for (std::size_t i = 0; i < f.features.size(); ++i) {
    RingPart& part = parts[f.features[i].ring];
    // Ring 0 in the part: it is one string, which the inner matcher checks.
    part.fingerprint.features.push_back(f.features[i]);
    part.fingerprint.features.back().ring = 0;
    part.index.push_back(static_cast<int>(i));
  }
  return parts;
}

// The ring whose alignment gives the heading and the rotation: ring 0 unless one side has
// nothing there.
int LeadingRing(const std::vector<RingPart>& reference, const std::vector<RingPart>& query) {
  for (std::size_t r = 0; r < reference.size(); ++r) {
    if (!reference[r].fingerprint.empty() && !query[r].fingerprint.empty()) {
      return static_cast<int>(r);
    }
  }
  return 0;
}

// Per ring: whether it is matched by the ringed matcher. A band layer's two rings are, when
// either fingerprint has a feature in the layer's lower band; otherwise its wall ring is
// matched by the inner matcher, as the layer alone would be (a fingerprint without a ring 1).
std::vector<bool> RingedRings(const std::vector<RingPart>& reference,
                              const std::vector<RingPart>& query) {
  std::vector<bool> ringed(reference.size(), false);
  for (std::size_t r = 0; r < reference.size(); ++r) {
    const std::size_t lower =
        static_cast<std::size_t>(BandRing(RingLayer(static_cast<int>(r)), true));
    ringed[r] = lower < reference.size() &&
                (!reference[lower].fingerprint.empty() || !query[lower].fingerprint.empty());
  }
  return ringed;
}

// Adds one ring's match to the whole one: its weighted cost, and its path with its indices
// turned into the whole fingerprints'.
void AddRing(const MatchResult& ring_match, double weight, const RingPart& reference,
             const RingPart& query, MatchResult& out) {
  out.cost += weight * ring_match.cost;
  for (const AlignedPair& p : ring_match.path) {
    out.path.push_back({p.reference < 0 ? -1 : reference.index[p.reference],
                        p.query < 0 ? -1 : query.index[p.query]});
  }
}

}  // namespace

RingMatcher::RingMatcher(std::unique_ptr<Matcher> inner, double lower_ring_weight,
                         std::unique_ptr<Matcher> ringed_matcher)
    : inner_(std::move(inner)),
      lower_ring_weight_(lower_ring_weight),
      ringed_(std::move(ringed_matcher)) {
  if (!inner_ || !ringed_) throw Error("RingMatcher: no matcher to match a ring with");
  if (!(lower_ring_weight >= 0.0)) throw Error("RingMatcher: lower_ring_weight must be >= 0");
  if (ringed_->kind() != inner_->kind()) {
    throw Error("RingMatcher: the ringed matcher is not of the inner matcher's kind");
  }
  if (const auto* global = dynamic_cast<const GlobalAlignment*>(&ringed())) {
    engine_.emplace(global->costs(), AllRotationOptions{global->with_uncertainty()});
  }
}

MatchResult RingMatcher::MatchRing(const Fingerprint& reference, const Fingerprint& query,
                                   bool ringed_ring) const {
  if (!ringed_ring) return inner_->Match(reference, query);
  if (!engine_) return ringed().Match(reference, query);
  return ringed().MatchAtRotation(reference, query, engine_->Best(reference, query).rotation);
}

double RingMatcher::CostOfRing(const Fingerprint& reference, const Fingerprint& query,
                               bool ringed_ring) const {
  if (!ringed_ring) return inner_->Cost(reference, query);
  return engine_ ? engine_->Cost(reference, query) : ringed().Cost(reference, query);
}

MatchResult RingMatcher::Match(const Fingerprint& reference, const Fingerprint& query) const {
  if (!HasRings(reference) && !HasRings(query)) return inner_->Match(reference, query);
  const int rings = RingsUsed(reference, query);
  const auto ref = SplitRings(reference, rings);
  const auto qry = SplitRings(query, rings);
  const int lead = LeadingRing(ref, qry);
  const std::vector<bool> ringed_rings = RingedRings(ref, qry);
  MatchResult out;
  for (int r = 0; r < rings; ++r) {
    const MatchResult m = MatchRing(ref[r].fingerprint, qry[r].fingerprint, ringed_rings[r]);
    AddRing(m, RingWeight(r), ref[r], qry[r], out);
    if (r == lead) {
      out.heading = m.heading;
      out.rotation = qry[r].index.empty() ? 0 : qry[r].index[m.rotation];
    }
  }
  return out;
}

double RingMatcher::Cost(const Fingerprint& reference, const Fingerprint& query) const {
  if (!HasRings(reference) && !HasRings(query)) return inner_->Cost(reference, query);
  const int rings = RingsUsed(reference, query);
  const auto ref = SplitRings(reference, rings);
  const auto qry = SplitRings(query, rings);
  const std::vector<bool> ringed_rings = RingedRings(ref, qry);
  double cost = 0.0;
  for (int r = 0; r < rings; ++r) {
    cost += RingWeight(r) * CostOfRing(ref[r].fingerprint, qry[r].fingerprint, ringed_rings[r]);
  }
  return cost;
}

MatchResult RingMatcher::MatchAtRotation(const Fingerprint& reference, const Fingerprint& query,
                                         int rotation) const {
  if (!HasRings(reference) && !HasRings(query)) {
    return inner_->MatchAtRotation(reference, query, rotation);
  }
  const int n = static_cast<int>(query.size());
  if (rotation < 0 || (n > 0 && rotation >= n) || (n == 0 && rotation != 0)) {
    throw Error("MatchAtRotation: rotation " + std::to_string(rotation) + " out of range for " +
                std::to_string(n) + " features");
  }
  const int rings = RingsUsed(reference, query);
  const auto ref = SplitRings(reference, rings);
  const auto qry = SplitRings(query, rings);
  // The ring read from the query's feature `rotation`, and that feature's place in its ring.
  int fixed_ring = 0, fixed_rotation = 0;
  if (n > 0) {
    fixed_ring = query.features[rotation].ring;
    const auto& idx = qry[fixed_ring].index;
    fixed_rotation = static_cast<int>(std::find(idx.begin(), idx.end(), rotation) - idx.begin());
  }
  const std::vector<bool> ringed_rings = RingedRings(ref, qry);
  MatchResult out;
  for (int r = 0; r < rings; ++r) {
    const Matcher& of_ring = ringed_rings[r] ? ringed() : *inner_;
    const MatchResult m =
        r == fixed_ring
            ? of_ring.MatchAtRotation(ref[r].fingerprint, qry[r].fingerprint, fixed_rotation)
            : MatchRing(ref[r].fingerprint, qry[r].fingerprint, ringed_rings[r]);
    AddRing(m, RingWeight(r), ref[r], qry[r], out);
    if (r == fixed_ring) {
      out.heading = m.heading;
      out.rotation = n > 0 ? rotation : 0;
    }
  }
  return out;
}

}  // namespace fp
