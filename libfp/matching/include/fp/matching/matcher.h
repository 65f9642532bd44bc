// The common face of the fingerprint matchers (paper §4): a matcher compares a reference
// fingerprint (from the map) with a query (the observation) over every cyclic rotation of the
// query, since the robot's heading is unknown, and returns the lowest cost with the rotation,
// the heading it implies and the alignment path.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fp/matching/cost_model.h"
#include "fp/model/fingerprint.h"

namespace fp {

enum class MatcherKind { kMinimumEnergy, kGlobalAlignment, kGlobalAlignmentWithUncertainty };

/// "min_energy", "global_alignment", "global_alignment_uncertainty".
std::string_view MatcherName(MatcherKind kind);
/// Inverse of MatcherName; std::nullopt for an unknown name.
std::optional<MatcherKind> ParseMatcherName(std::string_view name);
/// The three, in the paper's Table 1 order.
std::vector<MatcherKind> AllMatcherKinds();
/// "all" or a comma list of names → kinds; throws fp::Error naming `option` and the bad name.
std::vector<MatcherKind> ParseMatcherList(const std::string& list, const std::string& option);

/// One step of an alignment: reference feature `reference` aligned with query feature
/// `query`; -1 on one side is an occlusion (the other side's feature is skipped). Indices
/// are into the fingerprints as given (not rotated).
struct AlignedPair {
  int reference = -1;
  int query = -1;
  friend bool operator==(const AlignedPair& a, const AlignedPair& b) {
    return a.reference == b.reference && a.query == b.query;
  }
};

struct MatchResult {
  /// Minimum cost (or energy) over all rotations; 0 for identical fingerprints.
  double cost = 0.0;
  /// The best rotation k: the query read from its feature k aligns with the reference read
  /// from its feature 0. The smallest k wins ties.
  int rotation = 0;
  /// Heading of the query robot relative to the reference robot (radians, in [0, 2π)):
  /// HeadingFromPath of the alignment path.
  double heading = 0.0;
  /// The alignment of the best rotation, in order.
  std::vector<AlignedPair> path;
};

class Matcher {
 public:
  virtual ~Matcher() = default;
  virtual MatcherKind kind() const = 0;
  /// Best match over all rotations of `query`, with its path.
  virtual MatchResult Match(const Fingerprint& reference, const Fingerprint& query) const = 0;
  /// The cost of Match(reference, query) without the path (faster).
  virtual double Cost(const Fingerprint& reference, const Fingerprint& query) const = 0;
  /// Match restricted to one rotation (0 <= rotation < query.size(), or 0 for an empty query):
  /// that rotation's cost, path and heading. Throws fp::Error for a rotation out of range.
  virtual MatchResult MatchAtRotation(const Fingerprint& reference, const Fingerprint& query,
                                      int rotation) const = 0;
};

/// The matcher of a kind with the given costs.
std::unique_ptr<Matcher> MakeMatcher(MatcherKind kind, const CostOptions& options);

/// The documented cost → probability mapping: the likelihood exp(-cost / τ) of the query being
/// taken at the reference's place (τ = CostOptions::probability_temperature, 1 by default).
/// It is 1 at cost 0 and halves every τ·ln 2 of cost; normalised over the map it is the POMDP's
/// observation model.
double MatchLikelihood(double cost, double temperature);

/// The temperature for a query of `features` features when a fingerprint counts as at most
/// `evidence_features` features' worth of evidence: τ·max(1, features / evidence_features)
/// (τ itself for evidence_features <= 0). topo-slam's per-event temperature
/// ([localization] fingerprint_evidence_features, pomdp.h) and fp-calibrate's new-place fit,
/// which models it, both take it from here.
double EvidenceTemperature(double temperature, std::size_t features, double evidence_features);

/// One reference's result in a ranking.
struct RankedReference {
  std::size_t index = 0;  ///< index into the reference list
  MatchResult match;
  double likelihood = 0.0;   ///< MatchLikelihood(cost)
  double probability = 0.0;  ///< likelihood normalised over all references (in log space)
};

/// Matches `query` against every reference; sorted by increasing cost (ties: lower index).
/// Each match equals matcher.Match(reference, query); for a GlobalAlignment the cost and
/// rotation come from the exact all-rotation engine (all_rotation_alignment.h) and only the
/// best rotation's path is traced, which is much faster with the same results. For one query
/// against a large map and only the best k, use MapMatcher (map_matcher.h).
std::vector<RankedReference> RankReferences(const Matcher& matcher,
                                            const std::vector<Fingerprint>& references,
                                            const Fingerprint& query, double temperature);

/// Heading implied by an alignment: over the aligned pairs of identical symbols (all aligned
/// pairs if none are identical), the heading that, with a translation between the two robots,
/// best explains the reference bearings of the features placed at their ranges (the parallax
/// between two spots of one place; matcher.cpp); the pairs' circular mean of bearing(reference)
/// - bearing(query) when fewer than six pairs (empty space left out) remain or their bearings
/// cannot tell a turn from a translation; 0 if nothing is aligned.
double HeadingFromPath(const Fingerprint& reference, const Fingerprint& query,
                       const std::vector<AlignedPair>& path);

/// cost / ((m + n) / 2): the mean cost per feature of a match, 0 for two empty fingerprints.
double Dissimilarity(double cost, std::size_t m, std::size_t n);

}  // namespace fp
