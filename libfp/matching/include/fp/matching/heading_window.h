// Matching when the robot's heading is known: the paper's Table 1 (§6) was measured with "the
// orientation of the robot approximately the same" at every place, its strings matched at that
// orientation rather than over all rotations ("this simplification could be omitted by ...
// considering all rotations"). Over all rotations a room of another, similar shape often
// aligns best at a turn the robot did not make; with a compass, or a heading known from the
// poses, only the rotations that agree with the known one may compete.
#pragma once

#include "fp/matching/matcher.h"
#include "fp/model/fingerprint.h"

namespace fp {

/// The most features a fingerprint matched within a known heading may have. A rotation's
/// heading needs its alignment's path (O(m·n)), and every rotation may need one: the work grows
/// as the cube of the size, so the cap is below kMaxFingerprintFeatures and above what real
/// photos give (docs/tools.md "Exit statuses and limits" has the figures).
inline constexpr std::size_t kMaxHeadingWindowFeatures = 512;

/// The best of `matcher`'s rotations of `query` that agree with `heading` (the query robot's
/// heading relative to the reference robot's) within `window` radians: a rotation agrees when
/// its alignment's heading (MatchResult::heading) lies within the window, or when it reads the
/// query from a feature whose bearing puts it in register with the reference's first feature
/// (bearing(reference[0]) − bearing(query[k]) within the window). The result's heading is its
/// alignment's, which in the second case may lie outside the window. Cost +inf, with rotation 0
/// and no path, when no rotation agrees. A window of π or more is Match. Throws fp::Error for a
/// fingerprint of more than kMaxHeadingWindowFeatures features (below π).
MatchResult MatchWithinHeading(const Matcher& matcher, const Fingerprint& reference,
                               const Fingerprint& query, double heading, double window);

}  // namespace fp
