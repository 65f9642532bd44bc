// fp-eval's rows beside the matchers': the peer baselines (colour and range histograms, Fourier
// signature, bag of words) and a matcher fused with the colour histogram, each through the
// protocol (recognition_protocol.h) on the descriptor files that fp-extract --descriptors writes
// (place_descriptor.h, sift_descriptors.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fp/evaluation/recognition_protocol.h"
#include "fp/evaluation/recognition_sets.h"

namespace fp {

/// The row `name` of `matcher` fused (FusedRanker, `weight`) with the colour histogram of the
/// descriptor files (as EvaluateBaselines reads them); nullopt when no reference has a colour
/// descriptor (no camera).
std::optional<RecognitionResult> EvaluateFusedWithColour(
    const std::string& name, const RecognitionSets& sets, const Ranker& matcher,
    const std::string& reference_descriptors, const std::string& query_descriptors, double weight);

/// The peer baselines' rows (colour and range histograms, Fourier signature) for the sets, from the
/// descriptor files of the references and of the queries (fp-extract --descriptors); a baseline
/// whose sensor was not used (no reference has that descriptor) is left out.
std::vector<RecognitionResult> EvaluateBaselines(const RecognitionSets& sets,
                                                 const std::string& reference_descriptors,
                                                 const std::string& query_descriptors);

}  // namespace fp
