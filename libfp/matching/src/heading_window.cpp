#include "fp/matching/heading_window.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "fp/common/error.h"
#include "fp/matching/global_alignment.h"
#include "fp/matching/ring_matcher.h"

namespace fp {

MatchResult MatchWithinHeading(const Matcher& matcher, const Fingerprint& reference,
                               const Fingerprint& query, double heading, double window) {
  if (window >= M_PI) return matcher.Match(reference, query);
  const auto in_window = [heading, window](double h) {
    return std::abs(std::remainder(h - heading, 2.0 * M_PI)) <= window;
  };
  // A rotation also competes when it reads both strings from the known heading on: the
  // paper's "strings matched at that orientation". Its alignment's heading alone is not
  // enough: two spots a few metres apart in one office see the near features at bearings
  // that differ by tens of degrees more than the turn, the alignment pairs what it can and
  // the fitted heading falls outside the window at every rotation, so the office's own
  // reference would be ruled out (docs/results.md "Heading from a match"; docs/design.md
  // "Table 1, offices protocol").
  const auto read_from_heading = [&](int k) {
    return !reference.empty() && !query.empty() &&
           in_window(reference.features.front().bearing - query.features[k].bearing);
  };
  for (const Fingerprint* f : {&reference, &query}) {
    if (f->size() > kMaxHeadingWindowFeatures) {
      throw Error("fingerprint '" + f->id + "' has " + std::to_string(f->size()) +
                  " features: matching within a known heading takes at most " +
                  std::to_string(kMaxHeadingWindowFeatures));
    }
  }
  // The heading of a rotation's alignment (HeadingFromPath) is only known from its path, an
  // O(m·n) traceback per rotation. A global alignment costs every rotation without a path and
  // traces them cheapest first until one agrees (GlobalAlignment::BestAgreeing), the same
  // result as tracing every rotation.
  const Matcher* one_ring = &matcher;
  if (const auto* rings = dynamic_cast<const RingMatcher*>(&matcher);
      rings != nullptr && !HasRings(reference) && !HasRings(query)) {
    one_ring = &rings->inner();  // a RingMatcher on one ring is its inner matcher
  }
  if (const auto* global = dynamic_cast<const GlobalAlignment*>(one_ring)) {
    return global->BestAgreeing(reference, query, [&](const MatchResult& m) {
      return read_from_heading(m.rotation) || in_window(m.heading);
    });
  }
  const int rotations = std::max<int>(static_cast<int>(query.size()), 1);
  MatchResult best;
  best.cost = std::numeric_limits<double>::infinity();
  // Every rotation with its path: O(m·n²) per pair.
  for (int k = 0; k < rotations; ++k) {
    MatchResult m = matcher.MatchAtRotation(reference, query, k);
    if (!in_window(m.heading) && !read_from_heading(k)) continue;
    if (m.cost < best.cost) best = std::move(m);
  }
  return best;
}

}  // namespace fp
