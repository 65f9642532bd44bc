// The rankers of the place-recognition protocol (recognition_protocol.h): a fingerprint matcher
// (all rotations, or within a known heading), a peer baseline's descriptor distance, the Fourier
// signature, a matcher fused with an order-free appearance term, and a memo of any of them.
#pragma once

#include <optional>
#include <vector>

#include "fp/evaluation/recognition_protocol.h"
#include "fp/matching/matcher.h"
#include "fp/model/fingerprint.h"

namespace fp {

/// The ranker of a matcher (all rotations; heading from the match). With `heading_window`
/// (radians): the robot's heading is known to within it — the query's relative to a reference
/// is query.pose.phi − reference.pose.phi — and only the rotations that agree with it compete
/// (MatchWithinHeading, heading_window.h; the paper's Table 1). Then every fingerprint needs a
/// pose: a missing one is an fp::Error naming it.
Ranker MatcherRanker(const Matcher& matcher, const std::vector<Fingerprint>& references,
                     const std::vector<Fingerprint>& queries,
                     std::optional<double> heading_window = std::nullopt);

/// A ranker that scores each query once and gives the same scores when asked again (copies
/// share them; one thread at a time): a matcher's row and the fused row below then align
/// each pair once.
Ranker Memoised(Ranker ranker);

/// A matcher's costs fused with an order-free appearance term (docs/design.md "Fused with
/// colour"): per query, each ranker's finite costs are divided by their median over the
/// references (the upper one of an even count; the query's own entry `held_out[q]` left out,
/// leave-one-out) and mixed as
/// (1 − weight) · order + weight · appearance; a cost that is +inf in either stays +inf; the
/// headings are `order`'s. The medians put the two on one scale without a fitted constant:
/// the string alignment's costs grow with the number of features, the χ² of histograms does
/// not. Throws fp::Error for a weight outside [0, 1].
Ranker FusedRanker(Ranker order, Ranker appearance, double weight, std::vector<int> held_out = {});

/// The ranker of a peer baseline: the χ² distance between descriptors (place_descriptor.h),
/// no heading. `references[r]` and `queries[q]` are the descriptors of the r-th reference and
/// the q-th query.
Ranker DescriptorRanker(const std::vector<std::vector<float>>& references,
                        const std::vector<std::vector<float>>& queries);

/// The ranker of the Fourier-signature baseline (fourier_signature.h): the L1 distance of the
/// magnitudes, the heading from the phases. Signatures as the .desc files store them
/// (kFourierCoefficients per band).
Ranker FourierSignatureRanker(const std::vector<std::vector<float>>& references,
                              const std::vector<std::vector<float>>& queries);

}  // namespace fp
