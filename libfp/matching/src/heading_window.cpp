#include "fp/matching/heading_window.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fp {

MatchResult MatchWithinHeading(const Matcher& matcher, const Fingerprint& reference,
                               const Fingerprint& query, double heading, double window) {
  if (window >= M_PI) return matcher.Match(reference, query);
  // Every rotation with its path: the heading of a rotation is that of its alignment
  // (HeadingFromPath), which only the path gives. O(m·n²) per pair, as Match without the
  // all-rotation engine; meant for evaluation sets, not for a map of thousands of nodes.
  MatchResult best;
  best.cost = std::numeric_limits<double>::infinity();
  const int rotations = std::max<int>(static_cast<int>(query.size()), 1);
  for (int k = 0; k < rotations; ++k) {
    MatchResult m = matcher.MatchAtRotation(reference, query, k);
    if (std::abs(std::remainder(m.heading - heading, 2.0 * M_PI)) > window) continue;
    if (m.cost < best.cost) best = std::move(m);
  }
  return best;
}

}  // namespace fp
