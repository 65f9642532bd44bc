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

TopKResult MapMatcher::TopK(const Fingerprint& query, std::size_t k) const {
  TopKResult out;
  MapQueryStats& st = out.stats;
  st.nodes = nodes_.size();
  if (k == 0 || nodes_.empty()) {
    st.pruned_by_bounds = nodes_.size();
    return out;
  }
  const PreparedQuery q = engine_.PrepareQuery(query);
  const WindowedQuery wq = window_->Prepare(q);
  // Max-heap of the best k so far: front() is the worst kept match.
  std::vector<MapMatch>& heap = out.matches;
  const auto limit = [&] { return heap.size() < k ? kInfinity : heap.front().cost; };
  // The bounds assume costs >= 0; with a negative or NaN u anywhere, evaluate everything.
  const bool prune = options_.prune && screenable_ && q.screenable && query.size() < 60000;
  // BestWithin returns the exact result when cost <= limit (a node tying the k-th cost may
  // still win on its lower index), nothing when the cost is provably above it.
  const auto evaluate = [&](std::size_t i) {
    const std::optional<RotationMatch> r = engine_.BestWithin(prepared_[i], q, limit());
    if (!r) {
      ++st.pruned_by_screening;
      return;
    }
    ++st.exact;
    st.rotations_rescored += static_cast<std::size_t>(r->rescored);
    const MapMatch m{i, r->cost, r->rotation};
    if (heap.size() < k) {
      heap.push_back(m);
      std::push_heap(heap.begin(), heap.end(), Better);
    } else if (Better(m, heap.front())) {
      std::pop_heap(heap.begin(), heap.end(), Better);
      heap.back() = m;
      std::push_heap(heap.begin(), heap.end(), Better);
    }
  };
  const auto offer = [&](std::size_t i) {
    if (prune && heap.size() == k && window_->Above(prepared_[i], window_rows_[i], wq, limit())) {
      ++st.pruned_by_window;
      return;
    }
    evaluate(i);
  };
  // The sweep's nodes go through the windowed bound two at a time (one SIMD pass for both
  // with AVX-512; the limit used is the one when the second arrives, as low or lower than at
  // the first, so still one that no member of the top-k exceeds).
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::size_t pending = kNone;  // a node waiting for a partner
  const auto offer_paired = [&](std::size_t i) {
    if (!(prune && heap.size() == k)) {
      offer(i);
      return;
    }
    if (pending == kNone) {
      pending = i;
      return;
    }
    const std::size_t first = pending;
    pending = kNone;
    const std::array<bool, 2> above = window_->AbovePair(
        prepared_[first], window_rows_[first], prepared_[i], window_rows_[i], wq, limit());
    for (int t = 0; t < 2; ++t) {
      const std::size_t node = t == 0 ? first : i;
      if (above[t]) {
        ++st.pruned_by_window;
      } else {
        evaluate(node);
      }
    }
  };

  if (!prune) {
    for (std::size_t i = 0; i < nodes_.size(); ++i) offer(i);
  } else {
    // Bounds of every node (O(alphabet) each). A node whose bound exceeds the k-th best cost
    // so far cannot enter the top-k (its cost >= its bound > the k-th cost; a node whose cost
    // equals the k-th may still win on its lower index, so equality is evaluated).
    const BoundProfile qp = MakeBoundProfile(query, options_.with_uncertainty);
    // Per-thread buffers: a fresh 100k-entry vector per query costs page faults.
    static thread_local std::vector<double> bound;
    static thread_local std::vector<std::pair<double, std::uint32_t>> order;
    bound.resize(nodes_.size());
    order.resize(nodes_.size());
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      bound[i] = bounds_.Bound(profiles_, i, qp);
      order[i] = {bound[i], static_cast<std::uint32_t>(i)};
    }
    // Seed with the nodes of lowest bound (the k-th cost falls fast), then sweep the rest in
    // node order, which streams memory, skipping every node whose bound exceeds the k-th cost
    // reached so far.
    const std::size_t seed = std::min(order.size(), std::max<std::size_t>(4 * k, 64));
    std::nth_element(order.begin(), order.begin() + (seed - 1), order.end());
    std::sort(order.begin(), order.begin() + seed);
    std::size_t evaluated = 0;
    for (std::size_t t = 0; t < seed; ++t) {
      const std::uint32_t i = order[t].second;
      if (bound[i] <= limit()) {
        offer(i);
        ++evaluated;
      }
      bound[i] = kInfinity;  // done (real bounds are finite)
    }
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      if (bound[i] < kInfinity && bound[i] <= limit()) {
        offer_paired(i);
        ++evaluated;
      }
    }
    if (pending != kNone) offer(pending);
    st.pruned_by_bounds = nodes_.size() - evaluated;
  }
  std::sort(heap.begin(), heap.end(), Better);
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
