#include "fp/matching/map_matcher.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <string>

#include "fp/common/error.h"

namespace fp {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Heap order of the top-k: a is better than b (lower cost, then lower index).
bool Better(const MapMatch& a, const MapMatch& b) {
  return a.cost < b.cost || (a.cost == b.cost && a.index < b.index);
}

std::size_t PreparedBytes(const PreparedReference& p) {
  return sizeof(p) + p.symbol.capacity() + sizeof(double) * p.u.capacity();
}

}  // namespace

MapMatcher::MapMatcher(std::vector<Fingerprint> nodes, const CostModel& costs,
                       const MapMatcherOptions& options)
    : options_(options),
      engine_(costs, {options.with_uncertainty, options.kernel}),
      bounds_(costs),
      reference_(costs, options.with_uncertainty),
      costs_(costs) {
  prepared_.reserve(nodes.size());
  for (const Fingerprint& f : nodes) {
    prepared_.push_back(engine_.PrepareReference(f));
    profiles_.Add(MakeBoundProfile(f, options_.with_uncertainty));
    window_size_ = std::max(window_size_, static_cast<int>(f.size()));
    // The packed bound profiles count features in 16 bits.
    screenable_ = screenable_ && prepared_.back().screenable && f.size() < 60000;
    for (double u : prepared_.back().u) {
      u_min_ = std::min(u_min_, u);
      u_max_ = std::max(u_max_, u);
    }
  }
  if (options_.keep_fingerprints) fingerprints_ = std::move(nodes);
  BuildWindow();
  window_rows_.reserve(prepared_.size());
  for (const PreparedReference& p : prepared_) window_rows_.push_back(window_->RowIndex(p));
}

void MapMatcher::BuildWindow() {
  window_ = std::make_unique<WindowedRotationBound>(costs_, options_.with_uncertainty,
                                                    engine_.uses_avx2(), window_size_, u_min_,
                                                    u_max_, engine_.uses_avx512());
  ++generation_;
}

void MapMatcher::Prepare(std::size_t i, const Fingerprint& f) {
  PreparedReference p = engine_.PrepareReference(f);
  const BoundProfile profile = MakeBoundProfile(f, options_.with_uncertainty);
  if (i == prepared_.size()) {
    prepared_.push_back(std::move(p));
    profiles_.Add(profile);
    window_rows_.emplace_back();
  } else {
    prepared_[i] = std::move(p);
    profiles_.Replace(i, profile);
  }
  screenable_ = screenable_ && prepared_[i].screenable && f.size() < 60000;
  // The windowed bound's u bands must cover every node's u (else it would not bound); a node
  // longer than it was built for is only not window-screened, so its size doubles, rarely.
  bool rebuild = false;
  for (double u : prepared_[i].u) {
    if (u < u_min_ || u > u_max_) {
      u_min_ = std::min(u_min_, u);
      u_max_ = std::max(u_max_, u);
      rebuild = true;
    }
  }
  if (static_cast<int>(f.size()) > window_size_) {
    window_size_ = std::max(2 * window_size_, static_cast<int>(f.size()));
    rebuild = true;
  }
  // A node's rows do not depend on what the bound was built for (RowIndex).
  if (rebuild) BuildWindow();
  window_rows_[i] = window_->RowIndex(prepared_[i]);
}

void MapMatcher::Reserve(std::size_t nodes, std::size_t features) {
  prepared_.reserve(prepared_.size() + nodes);
  window_rows_.reserve(window_rows_.size() + nodes);
  profiles_.Reserve(nodes, features);
  if (options_.keep_fingerprints) fingerprints_.reserve(fingerprints_.size() + nodes);
}

std::size_t MapMatcher::Add(const Fingerprint& node) {
  const std::size_t i = size();
  Prepare(i, node);
  if (options_.keep_fingerprints) fingerprints_.push_back(node);
  return i;
}

void MapMatcher::Replace(std::size_t i, const Fingerprint& node) {
  if (i >= size()) throw Error("MapMatcher::Replace: no node " + std::to_string(i));
  Prepare(i, node);
  if (options_.keep_fingerprints) fingerprints_[i] = node;
}

const Fingerprint& MapMatcher::node(std::size_t i) const {
  if (!options_.keep_fingerprints) {
    throw Error("MapMatcher::node: the matcher keeps no fingerprints (keep_fingerprints)");
  }
  if (i >= size()) throw Error("MapMatcher::node: no node " + std::to_string(i));
  return fingerprints_[i];
}

MapQuery MapMatcher::PrepareQuery(const Fingerprint& query) const {
  MapQuery q;
  q.prepared = engine_.PrepareQuery(query);
  q.window = window_->Prepare(q.prepared);
  q.profile = MakeBoundProfile(query, options_.with_uncertainty);
  q.screenable = q.prepared.screenable && query.size() < 60000;
  q.generation = generation_;
  return q;
}

MapMatch MapMatcher::Cost(std::size_t i, const MapQuery& query) const {
  const RotationMatch r = *engine_.BestWithin(prepared_[i], query.prepared, kInfinity);
  return {i, r.cost, r.rotation};
}

double MapMatcher::PreparedBytesPerNode() const {
  if (prepared_.empty()) return 0.0;
  double total = 0.0;
  for (std::size_t i = 0; i < size(); ++i) {
    total += static_cast<double>(PreparedBytes(prepared_[i]) + profiles_.bytes(i) +
                                 sizeof(window_rows_[i]) + window_rows_[i].capacity());
  }
  return total / static_cast<double>(size());
}

std::vector<MapMatch> MapMatcher::AllCosts(const Fingerprint& query) const {
  const PreparedQuery q = engine_.PrepareQuery(query);
  std::vector<MapMatch> all(size());
  for (std::size_t i = 0; i < size(); ++i) {
    const RotationMatch r = *engine_.BestWithin(prepared_[i], q, kInfinity);
    all[i] = {i, r.cost, r.rotation};
  }
  return all;
}

// One TopK query: the max-heap of the best k so far (front() is the worst kept match) and the
// stats, with the steps that offer nodes to it.
class MapMatcher::TopKSearch {
 public:
  TopKSearch(const MapMatcher& m, const MapQuery& query, std::size_t k, TopKResult& out)
      : m_(m),
        query_(query),
        q_(query.prepared),
        wq_(query.window),
        k_(k),
        heap_(out.matches),
        st_(out.stats),
        // The bounds assume costs >= 0; with a negative or NaN u anywhere, evaluate everything.
        prune_(m.options_.prune && m.screenable_ && query.screenable) {}

  // Offers every node, in node order, or (prune_) those the bounds cannot exclude; the known
  // matches go straight into the top-k (a low k-th cost from the start prunes more).
  void Run(std::vector<MapMatch> known) {
    std::sort(known.begin(), known.end(),
              [](const MapMatch& a, const MapMatch& b) { return a.index < b.index; });
    known.erase(
        std::unique(known.begin(), known.end(),
                    [](const MapMatch& a, const MapMatch& b) { return a.index == b.index; }),
        known.end());
    for (const MapMatch& match : known) Keep(match);
    st_.known = known.size();
    const auto is_known = [&](std::size_t i) {
      return std::binary_search(
          known.begin(), known.end(), MapMatch{i, 0.0, 0},
          [](const MapMatch& a, const MapMatch& b) { return a.index < b.index; });
    };
    if (!prune_) {
      for (std::size_t i = 0; i < m_.size(); ++i) {
        if (!is_known(i)) Offer(i);
      }
    } else {
      SweepByBounds(known);
    }
  }

 private:
  static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

  double Limit() const { return heap_.size() < k_ ? kInfinity : heap_.front().cost; }
  bool HeapFull() const { return heap_.size() == k_; }

  // BestWithin returns the exact result when cost <= limit (a node tying the k-th cost may
  // still win on its lower index), nothing when the cost is provably above it.
  void Evaluate(std::size_t i) {
    const std::optional<RotationMatch> r = m_.engine_.BestWithin(m_.prepared_[i], q_, Limit());
    if (!r) {
      ++st_.pruned_by_screening;
      return;
    }
    ++st_.exact;
    st_.rotations_rescored += static_cast<std::size_t>(r->rescored);
    Keep({i, r->cost, r->rotation});
  }

  void Keep(const MapMatch& match) {
    if (heap_.size() < k_) {
      heap_.push_back(match);
      std::push_heap(heap_.begin(), heap_.end(), Better);
    } else if (Better(match, heap_.front())) {
      std::pop_heap(heap_.begin(), heap_.end(), Better);
      heap_.back() = match;
      std::push_heap(heap_.begin(), heap_.end(), Better);
    }
  }

  void Offer(std::size_t i) {
    if (prune_ && HeapFull() &&
        m_.window_->Above(m_.prepared_[i], m_.window_rows_[i], wq_, Limit())) {
      ++st_.pruned_by_window;
      return;
    }
    Evaluate(i);
  }

  // The sweep's nodes go through the windowed bound two at a time (one SIMD pass for both
  // with AVX-512; the limit used is the one when the second arrives, as low or lower than at
  // the first, so still one that no member of the top-k exceeds).
  void OfferPaired(std::size_t i) {
    if (!(prune_ && HeapFull())) {
      Offer(i);
      return;
    }
    if (pending_ == kNone) {
      pending_ = i;
      return;
    }
    const std::size_t first = pending_;
    pending_ = kNone;
    const std::array<bool, 2> above =
        m_.window_->AbovePair(m_.prepared_[first], m_.window_rows_[first], m_.prepared_[i],
                              m_.window_rows_[i], wq_, Limit());
    for (int t = 0; t < 2; ++t) {
      const std::size_t node = t == 0 ? first : i;
      if (above[t]) {
        ++st_.pruned_by_window;
      } else {
        Evaluate(node);
      }
    }
  }

  // Bounds of every node (O(alphabet) each). A node whose bound exceeds the k-th best cost so
  // far cannot enter the top-k (its cost >= its bound > the k-th cost; a node whose cost equals
  // the k-th may still win on its lower index, so equality is evaluated).
  void SweepByBounds(const std::vector<MapMatch>& known) {
    const std::size_t nodes = m_.size();
    const BoundProfile& qp = query_.profile;
    // Per-thread buffers: a fresh 100k-entry vector per query costs page faults.
    static thread_local std::vector<double> bound;
    static thread_local std::vector<std::pair<double, std::uint32_t>> order;
    bound.resize(nodes);
    order.resize(nodes);
    for (std::size_t i = 0; i < nodes; ++i) {
      bound[i] = m_.bounds_.Bound(m_.profiles_, i, qp);
      order[i] = {bound[i], static_cast<std::uint32_t>(i)};
    }
    for (const MapMatch& m : known) bound[m.index] = order[m.index].first = kInfinity;  // kept
    // Seed with the nodes of lowest bound (the k-th cost falls fast), then sweep the rest in
    // node order, which streams memory, skipping every node whose bound exceeds the k-th cost
    // reached so far.
    const std::size_t seed = std::min(order.size(), std::max<std::size_t>(4 * k_, 64));
    std::nth_element(order.begin(), order.begin() + (seed - 1), order.end());
    std::sort(order.begin(), order.begin() + seed);
    std::size_t evaluated = 0;
    for (std::size_t t = 0; t < seed; ++t) {
      const std::uint32_t i = order[t].second;
      if (bound[i] <= Limit()) {
        Offer(i);
        ++evaluated;
      }
      bound[i] = kInfinity;  // done (real bounds are finite)
    }
    for (std::size_t i = 0; i < nodes; ++i) {
      if (bound[i] < kInfinity && bound[i] <= Limit()) {
        OfferPaired(i);
        ++evaluated;
      }
    }
    if (pending_ != kNone) Offer(pending_);
    st_.pruned_by_bounds = nodes - evaluated - known.size();
  }

  const MapMatcher& m_;
  const MapQuery& query_;
  const PreparedQuery& q_;
  const WindowedQuery& wq_;
  const std::size_t k_;
  std::vector<MapMatch>& heap_;
  MapQueryStats& st_;
  const bool prune_;
  std::size_t pending_ = kNone;  // a node waiting for a partner
};

TopKResult MapMatcher::TopK(const Fingerprint& query, std::size_t k) const {
  return TopK(PrepareQuery(query), k);
}

TopKResult MapMatcher::TopK(const MapQuery& query, std::size_t k,
                            const std::vector<MapMatch>& known) const {
  if (query.generation != generation_) {
    throw Error("MapMatcher::TopK: the query was prepared before the nodes' bound was rebuilt");
  }
  TopKResult out;
  out.stats.nodes = size();
  if (k == 0 || prepared_.empty()) {
    out.stats.pruned_by_bounds = size();
    return out;
  }
  for (const MapMatch& m : known) {
    if (m.index >= size()) throw Error("MapMatcher::TopK: no node " + std::to_string(m.index));
  }
  TopKSearch search(*this, query, k, out);
  search.Run(known);
  std::sort(out.matches.begin(), out.matches.end(), Better);
  return out;
}

std::vector<std::pair<std::size_t, MatchResult>> MapMatcher::MatchTopK(const Fingerprint& query,
                                                                       std::size_t k) const {
  std::vector<std::pair<std::size_t, MatchResult>> out;
  for (const MapMatch& m : TopK(query, k).matches) {
    out.emplace_back(m.index, reference_.MatchAtRotation(node(m.index), query, m.rotation));
  }
  return out;
}

}  // namespace fp
