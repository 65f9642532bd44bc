// Matching every query of a file against every reference of another with one or more matchers,
// and the report of it as text (for people) and JSON (for scripts). Used by fp-match.
#pragma once

#include <string>
#include <vector>

#include "fp/matching/matcher.h"

namespace fp {

struct QueryRanking {
  std::size_t query = 0;  ///< index into the query list
  MatcherKind matcher = MatcherKind::kGlobalAlignmentWithUncertainty;
  std::vector<RankedReference> ranked;  ///< best first
  /// The ranking's name in the reports when it is not the matcher's own (a ranking that fuses
  /// the matcher with something else); empty: MatcherName(matcher).
  std::string name;
};

/// The name the reports give a ranking.
std::string RankingName(const QueryRanking& ranking);

/// For each query and each matcher kind, the ranked references.
std::vector<QueryRanking> MatchAll(const std::vector<Fingerprint>& references,
                                   const std::vector<Fingerprint>& queries,
                                   const std::vector<MatcherKind>& kinds,
                                   const CostOptions& options);

/// Where the fingerprints of a list were read: the file and each one's line in it
/// (ReadFingerprintFile's line numbers); empty when not known.
struct FingerprintSources {
  std::string file;
  std::vector<std::size_t> lines;
  /// "FILE:LINE" of fingerprint `index`, or "" when not known.
  std::string Where(std::size_t index) const;
};

/// Text report; at most `top` references per ranking (0 = all). It opens with a line saying that
/// p is a relative score; each query's block names it (id, label, features, file:line) and lists
/// its references in aligned columns, by label first, then id and file:line, cost, p and heading.
std::string FormatMatchText(const std::vector<Fingerprint>& references,
                            const std::vector<Fingerprint>& queries,
                            const std::vector<QueryRanking>& rankings, std::size_t top,
                            const FingerprintSources& reference_sources = {},
                            const FingerprintSources& query_sources = {});

/// JSON report (schema in the README, "fp-match"); at most `top` references per ranking. With
/// sources, each query and each ranked reference also has its "file" and "line".
std::string FormatMatchJson(const std::vector<Fingerprint>& references,
                            const std::vector<Fingerprint>& queries,
                            const std::vector<QueryRanking>& rankings, std::size_t top,
                            const FingerprintSources& reference_sources = {},
                            const FingerprintSources& query_sources = {});

}  // namespace fp
