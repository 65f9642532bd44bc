// One query against a whole map (all its nodes' fingerprints) with the global-alignment
// matcher of paper §4.1: the exact top-k, or every node's cost, equal to running the reference
// GlobalAlignment on each node (costs bit for bit; ties by lower node index, rotations lowest
// k first), but fast: the nodes are prepared once, each query once, and a node is skipped as
// soon as a lower bound proves it cannot enter the top-k (alignment_bounds.h: length and
// symbol-histogram bounds in O(alphabet); then the windowed rotation bound, one SIMD DP pass
// over all rotations with per-query rows (windowed_rotation_bound.h); then the uint16
// screening of all rotations, which stops once every rotation is above the current k-th best;
// see all_rotation_alignment.h).
//
// Trade-off against calling a Matcher per node (RankReferences): much faster for one query
// against many nodes and the same results, but the nodes are held prepared (18 bytes per
// feature and about 0.2 KB per node: u, symbols, the bounds' sums, the window's rows) and global
// alignment only; paths and headings are computed with the reference implementation for the
// returned matches only (MatchTopK). Nodes are added and replaced in place (a map that grows
// and whose fingerprints are updated, topo_slam.h), each in O(its features); a node whose u
// leaves the range the windowed bound was built for, or that is longer than its window, rebuilds
// that bound's tables (O(alphabet), not O(total features)).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "fp/matching/all_rotation_alignment.h"
#include "fp/matching/fast/alignment_bounds.h"
#include "fp/matching/fast/windowed_rotation_bound.h"
#include "fp/matching/global_alignment.h"
#include "fp/model/fingerprint.h"

namespace fp {

/// Options of a MapMatcher, fixed at construction.
struct MapMatcherOptions {
  /// Uncertainty-weighted costs (paper §4.1), as GlobalAlignment(costs, true).
  bool with_uncertainty = true;
  ScreenKernel kernel = ScreenKernel::kAuto;
  /// Skip nodes by lower bounds and early abandon; false evaluates every node exactly (same
  /// results, used by tests as the unpruned reference).
  bool prune = true;
  /// Keep a copy of each node's Fingerprint, which node() and MatchTopK read. Costs and the
  /// top-k need only the prepared data: a caller that holds the fingerprints already (topo-slam's
  /// map) sets false and saves the copy (40 bytes per feature, twice the prepared data);
  /// node() and MatchTopK then throw.
  bool keep_fingerprints = true;
};

/// One node's result.
struct MapMatch {
  std::size_t index = 0;  ///< node index in the map
  double cost = 0.0;      ///< == GlobalAlignment::Cost(node, query)
  int rotation = 0;       ///< == GlobalAlignment::Match(node, query).rotation
  friend bool operator==(const MapMatch& a, const MapMatch& b) {
    return a.index == b.index && a.cost == b.cost && a.rotation == b.rotation;
  }
};

/// What a TopK query did (diagnostics for benchmarks and tuning).
struct MapQueryStats {
  std::size_t nodes = 0;
  std::size_t pruned_by_bounds = 0;     ///< skipped by the length / histogram bound
  std::size_t pruned_by_window = 0;     ///< rejected by the windowed rotation bound
  std::size_t pruned_by_screening = 0;  ///< screened (or abandoned) above the k-th best
  std::size_t exact = 0;                ///< evaluated to their exact cost
  std::size_t known = 0;                ///< given with their exact cost by the caller
  std::size_t rotations_rescored = 0;   ///< rotations re-run in double
};

/// A query prepared once for several calls (Cost, TopK).
struct MapQuery {
  PreparedQuery prepared;
  WindowedQuery window;
  BoundProfile profile;
  bool screenable = false;  ///< the bounds apply (u finite and >= 0, < 60000 features)
  /// The matcher's bound when prepared: valid until the next Add or Replace that rebuilds it
  /// (TopK throws for a stale query).
  std::uint64_t generation = 0;
};

struct TopKResult {
  /// At most k matches, by increasing cost, ties by lower index.
  std::vector<MapMatch> matches;
  MapQueryStats stats;
};

class MapMatcher {
 public:
  /// Prepares every node (O(total features)). Nodes may be empty.
  MapMatcher(std::vector<Fingerprint> nodes, const CostModel& costs,
             const MapMatcherOptions& options = MapMatcherOptions());
  MapMatcher(const MapMatcher&) = delete;
  MapMatcher& operator=(const MapMatcher&) = delete;

  std::size_t size() const { return prepared_.size(); }
  /// Node i's fingerprint (keep_fingerprints only).
  const Fingerprint& node(std::size_t i) const;

  /// Room for `nodes` more nodes of `features` features in all (a map loaded node by node then
  /// holds no spare capacity; optional, results do not change).
  void Reserve(std::size_t nodes, std::size_t features);
  /// Appends a node (its index is size() before the call). By reference: without
  /// keep_fingerprints nothing is copied (a map of 100,000 nodes loads without 100,000 copies).
  std::size_t Add(const Fingerprint& node);
  /// Replaces node i's fingerprint (a map update).
  void Replace(std::size_t i, const Fingerprint& node);

  MapQuery PrepareQuery(const Fingerprint& query) const;
  /// Node i's exact cost and best rotation.
  MapMatch Cost(std::size_t i, const MapQuery& query) const;

  /// The k nodes of lowest cost (all nodes if k >= size()), exactly as ranking every node by
  /// the reference GlobalAlignment and sorting by (cost, index). k = 0: empty.
  TopKResult TopK(const Fingerprint& query, std::size_t k) const;
  /// `known`: nodes whose exact costs and rotations (as Cost gives them) the caller has already;
  /// they enter the top-k as given and are not evaluated again (a low k-th cost from the start
  /// lets the bounds skip more nodes). The result is the same.
  TopKResult TopK(const MapQuery& query, std::size_t k,
                  const std::vector<MapMatch>& known = {}) const;

  /// Every node's exact cost and rotation, in node order (no pruning possible).
  std::vector<MapMatch> AllCosts(const Fingerprint& query) const;

  /// TopK with each match's full reference result (path, heading) from
  /// GlobalAlignment::MatchAtRotation; MatchResult equals GlobalAlignment::Match
  /// (keep_fingerprints only).
  std::vector<std::pair<std::size_t, MatchResult>> MatchTopK(const Fingerprint& query,
                                                             std::size_t k) const;

  /// Bytes held per node on average (fingerprints excluded; the prepared data and bounds).
  double PreparedBytesPerNode() const;
  bool uses_avx2() const { return engine_.uses_avx2(); }

 private:
  class TopKSearch;  // the state and steps of one TopK query

  // Node i's prepared data, bound profile and window rows from its fingerprint `f` (i ==
  // size(): a new node).
  void Prepare(std::size_t i, const Fingerprint& f);
  // The windowed bound for the nodes' u range and sizes (the nodes' rows in it stay valid).
  void BuildWindow();

  std::vector<Fingerprint> fingerprints_;  // keep_fingerprints only
  MapMatcherOptions options_;
  AllRotationAlignment engine_;
  AlignmentLowerBound bounds_;
  GlobalAlignment reference_;
  std::vector<PreparedReference> prepared_;
  std::vector<std::vector<std::uint8_t>> window_rows_;  // WindowedRotationBound::RowIndex
  PackedBoundProfiles profiles_;
  std::unique_ptr<WindowedRotationBound> window_;
  CostModel costs_;
  // What window_ was built for: the largest node and the u range.
  int window_size_ = 0;
  double u_min_ = 0.0;
  double u_max_ = 1.0;
  std::uint64_t generation_ = 0;  // BuildWindow calls
  // Every node's u finite and >= 0 (the bounds assume costs >= 0) and < 60000 features;
  // otherwise TopK evaluates every node exactly.
  bool screenable_ = true;
};

}  // namespace fp
