#include "fp/matching/heading_window.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fp {

MatchResult MatchWithinHeading(const Matcher& matcher, const Fingerprint& reference,
                               const Fingerprint& query, double heading, double window) {
  if (window >= M_PI) return matcher.Match(reference, query);
  const auto in_window = [heading, window](double h) {
    return std::abs(std::remainder(h - heading, 2.0 * M_PI)) <= window;
  };
  // Every rotation with its path: the heading of a rotation's alignment (HeadingFromPath) is
  // only known from its path. O(m·n²) per pair, as Match without the all-rotation engine; meant
  // for evaluation sets, not for a map of thousands of nodes.
  MatchResult best;
  best.cost = std::numeric_limits<double>::infinity();
  const int rotations = std::max<int>(static_cast<int>(query.size()), 1);
  for (int k = 0; k < rotations; ++k) {
    MatchResult m = matcher.MatchAtRotation(reference, query, k);
    // A rotation also competes when it reads both strings from the known heading on: the
    // paper's "strings matched at that orientation". Its alignment's heading alone is not
    // enough: two spots a few metres apart in one office see the near features at bearings
    // that differ by tens of degrees more than the turn, the alignment pairs what it can and
    // the fitted heading falls outside the window at every rotation, so the office's own
    // reference would be ruled out (docs/results.md "Heading from a match"; docs/design.md
    // "Table 1, offices protocol").
    const bool read_from_heading =
        !reference.empty() && !query.empty() &&
        in_window(reference.features.front().bearing - query.features[k].bearing);
    if (!in_window(m.heading) && !read_from_heading) continue;
    if (m.cost < best.cost) best = std::move(m);
  }
  return best;
}

}  // namespace fp
