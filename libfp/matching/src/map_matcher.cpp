#include "fp/matching/map_matcher.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>

namespace fp {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Heap order of the top-k: a is better than b (lower cost, then lower index).
bool Better(const MapMatch& a, const MapMatch& b) {
  return a.cost < b.cost || (a.cost == b.cost && a.index < b.index);
}

std::size_t PreparedBytes(const PreparedReference& p) {
  return sizeof(p) + p.symbol.capacity() + sizeof(double) * (p.u.capacity() + p.gap.capacity());
}

}  // namespace

MapMatcher::MapMatcher(std::vector<Fingerprint> nodes, const CostModel& costs,
                       const MapMatcherOptions& options)
    : nodes_(std::move(nodes)),
      options_(options),
      engine_(costs, {options.with_uncertainty, options.kernel}),
      bounds_(costs),
      reference_(costs, options.with_uncertainty) {
  prepared_.reserve(nodes_.size());
  int largest = 0;
  double u_min = 0.0, u_max = 1.0;
  for (const Fingerprint& f : nodes_) {
    prepared_.push_back(engine_.PrepareReference(f));
    profiles_.Add(MakeBoundProfile(f, options_.with_uncertainty));
    largest = std::max(largest, static_cast<int>(f.size()));
    // The packed bound profiles count features in 16 bits.
    screenable_ = screenable_ && prepared_.back().screenable && f.size() < 60000;
    for (double u : prepared_.back().u) {
      u_min = std::min(u_min, u);
      u_max = std::max(u_max, u);
    }
  }
  window_ =
      std::make_unique<WindowedRotationBound>(costs, options_.with_uncertainty, engine_.uses_avx2(),
                                              largest, u_min, u_max, engine_.uses_avx512());
  window_rows_.reserve(nodes_.size());
  for (const PreparedReference& p : prepared_) window_rows_.push_back(window_->RowIndex(p));
}

double MapMatcher::PreparedBytesPerNode() const {
  if (nodes_.empty()) return 0.0;
  double total = 0.0;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    total += static_cast<double>(PreparedBytes(prepared_[i]) + profiles_.bytes(i) +
                                 sizeof(window_rows_[i]) +
                                 window_rows_[i].capacity() * sizeof(std::uint16_t));
  }
  return total / static_cast<double>(nodes_.size());
}

std::vector<MapMatch> MapMatcher::AllCosts(const Fingerprint& query) const {
  const PreparedQuery q = engine_.PrepareQuery(query);
  std::vector<MapMatch> all(nodes_.size());
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const RotationMatch r = *engine_.BestWithin(prepared_[i], q, kInfinity);
    all[i] = {i, r.cost, r.rotation};
  }
  return all;
}

// One TopK query: the max-heap of the best k so far (front() is the worst kept match) and the
// stats, with the steps that offer nodes to it.
class MapMatcher::TopKSearch {
 public:
  TopKSearch(const MapMatcher& m, const Fingerprint& query, std::size_t k, TopKResult& out)
      : m_(m),
        q_(m.engine_.PrepareQuery(query)),
        wq_(m.window_->Prepare(q_)),
        k_(k),
        heap_(out.matches),
        st_(out.stats),
        // The bounds assume costs >= 0; with a negative or NaN u anywhere, evaluate everything.
        prune_(m.options_.prune && m.screenable_ && q_.screenable && query.size() < 60000) {}

  // Offers every node, in node order, or (prune_) those the bounds cannot exclude.
  void Run(const Fingerprint& query) {
    if (!prune_) {
      for (std::size_t i = 0; i < m_.nodes_.size(); ++i) Offer(i);
    } else {
      SweepByBounds(query);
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
    const MapMatch match{i, r->cost, r->rotation};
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
  void SweepByBounds(const Fingerprint& query) {
    const std::size_t nodes = m_.nodes_.size();
    const BoundProfile qp = MakeBoundProfile(query, m_.options_.with_uncertainty);
    // Per-thread buffers: a fresh 100k-entry vector per query costs page faults.
    static thread_local std::vector<double> bound;
    static thread_local std::vector<std::pair<double, std::uint32_t>> order;
    bound.resize(nodes);
    order.resize(nodes);
    for (std::size_t i = 0; i < nodes; ++i) {
      bound[i] = m_.bounds_.Bound(m_.profiles_, i, qp);
      order[i] = {bound[i], static_cast<std::uint32_t>(i)};
    }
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
    st_.pruned_by_bounds = nodes - evaluated;
  }

  const MapMatcher& m_;
  const PreparedQuery q_;
  const WindowedQuery wq_;
  const std::size_t k_;
  std::vector<MapMatch>& heap_;
  MapQueryStats& st_;
  const bool prune_;
  std::size_t pending_ = kNone;  // a node waiting for a partner
};

TopKResult MapMatcher::TopK(const Fingerprint& query, std::size_t k) const {
  TopKResult out;
  out.stats.nodes = nodes_.size();
  if (k == 0 || nodes_.empty()) {
    out.stats.pruned_by_bounds = nodes_.size();
    return out;
  }
  TopKSearch search(*this, query, k, out);
  search.Run(query);
  std::sort(out.matches.begin(), out.matches.end(), Better);
  return out;
}

std::vector<std::pair<std::size_t, MatchResult>> MapMatcher::MatchTopK(const Fingerprint& query,
                                                                       std::size_t k) const {
  std::vector<std::pair<std::size_t, MatchResult>> out;
  for (const MapMatch& m : TopK(query, k).matches) {
    out.emplace_back(m.index, reference_.MatchAtRotation(nodes_[m.index], query, m.rotation));
  }
  return out;
}

}  // namespace fp
