// Room tours planned with A* on the free cells (see the header).
#include "fp/simulation/tour_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "fp/common/error.h"
#include "fp/common/text_format.h"

namespace fp {

const OptionTable<TourOptions>& TourOptions::Table() {
  using O = TourOptions;
  static const OptionTable<O> table{{
      RealKey("step", &O::step, AtLeast(0.01), "1 cm: a step below is no drive of a robot"),
      RealKey("clearance", &O::clearance, AtLeast(0)),
      RealKey("comfort", &O::comfort, Above(0)),
      RealKey("wall_cost", &O::wall_cost, AtLeast(0)),
      RealKey("smoothing", &O::smoothing, AtLeast(0)),
      IntegerKey("revisits", &O::revisits, AtLeast(1), "a tour without loops"),
      IntegerKey("max_rooms", &O::max_rooms, AtLeast(0)),
  }};
  return table;
}

void TourOptions::Validate() const {
  Table().Validate(*this);
}

namespace {

class GridPlanner {
 public:
  GridPlanner(const FloorplanWorld& world, const TourOptions& o) : world_(world), o_(o) {
    const std::size_t n = static_cast<std::size_t>(world.width()) * world.height();
    g_.assign(n, std::numeric_limits<float>::infinity());
    parent_.assign(n, -1);
    closed_.assign(n, 0);
  }

  bool Traversable(int i) const { return world_.clearance()[i] >= o_.clearance; }

  // Cells from `from` to `to` (both included); empty if unreachable.
  std::vector<int> Plan(int from, int to) {
    for (int i : touched_) {
      g_[i] = std::numeric_limits<float>::infinity();
      parent_[i] = -1;
      closed_[i] = 0;
    }
    touched_.clear();
    const int w = world_.width(), h = world_.height();
    const int tc = to % w, tr = to / w;
    const auto heuristic = [&](int i) {
      return static_cast<float>(std::hypot(i % w - tc, i / w - tr));
    };
    using Item = std::pair<float, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
    g_[from] = 0;
    touched_.push_back(from);
    open.push({heuristic(from), from});
    while (!open.empty()) {
      const int cur = open.top().second;
      open.pop();
      if (closed_[cur]) continue;
      closed_[cur] = 1;
      if (cur == to) break;
      const int c = cur % w, r = cur / w;
      for (int dr = -1; dr <= 1; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          if (!dr && !dc) continue;
          const int cc = c + dc, rr = r + dr;
          if (cc < 0 || rr < 0 || cc >= w || rr >= h) continue;
          const int j = rr * w + cc;
          if (closed_[j] || !Traversable(j)) continue;
          const float clear = world_.clearance()[j];
          const float penalty = static_cast<float>(
              1.0 + o_.wall_cost * std::max(0.0, (o_.comfort - clear) / o_.comfort));
          const float step = (dr && dc) ? 1.41421356f : 1.0f;
          const float g = g_[cur] + step * penalty;
          if (g < g_[j]) {
            if (std::isinf(g_[j])) touched_.push_back(j);
            g_[j] = g;
            parent_[j] = cur;
            open.push({g + heuristic(j), j});
          }
        }
      }
    }
    std::vector<int> path;
    if (!closed_[to]) return path;
    for (int i = to; i != -1; i = parent_[i]) path.push_back(i);
    std::reverse(path.begin(), path.end());
    return path;
  }

 private:
  const FloorplanWorld& world_;
  const TourOptions& o_;
  std::vector<float> g_;
  std::vector<int> parent_;
  std::vector<std::uint8_t> closed_;
  std::vector<int> touched_;
};

// Each room's goal: its cell farthest from walls (lowest index on ties).
std::vector<int> RoomGoals(const FloorplanWorld& world) {
  std::vector<int> goal(world.rooms().size(), -1);
  std::vector<float> best(world.rooms().size(), -1.0f);
  for (int i = 0; i < world.width() * world.height(); ++i) {
    const int r = world.RoomOfCell(i);
    if (r >= 0 && world.clearance()[i] > best[r]) {
      best[r] = world.clearance()[i];
      goal[r] = i;
    }
  }
  return goal;
}

// The rooms to tour: `rooms`, or every room of the world if it is empty.
std::vector<int> CandidateRooms(const FloorplanWorld& world, const std::vector<int>& rooms) {
  std::vector<int> candidates = rooms;
  if (candidates.empty()) {
    for (std::size_t r = 0; r < world.rooms().size(); ++r)
      candidates.push_back(static_cast<int>(r));
  }
  return candidates;
}

// Appends the A* leg from the goal of the last room of `room_order` to that of room `next`;
// false (nothing appended) if `next` is not reachable with the clearance.
bool AppendLeg(GridPlanner& planner, const std::vector<int>& goals, int next,
               std::vector<int>& room_order, std::vector<int>& cells) {
  std::vector<int> leg = planner.Plan(goals[room_order.back()], goals[next]);
  if (leg.empty()) return false;
  cells.insert(cells.end(), leg.begin() + 1, leg.end());
  room_order.push_back(next);
  return true;
}

// Greedy nearest-next order (straight-line distance between goals) from the last room of
// `room_order` through `remaining`; a room that A* cannot reach with the clearance is dropped.
void VisitGreedily(int w, const std::vector<int>& goals, std::vector<int> remaining, int max_rooms,
                   GridPlanner& planner, std::vector<int>& room_order, std::vector<int>& cells) {
  while (!remaining.empty()) {
    if (max_rooms > 0 && static_cast<int>(room_order.size()) >= max_rooms) break;
    const int current = room_order.back();
    const int cc = goals[current] % w, cr = goals[current] / w;
    std::sort(remaining.begin(), remaining.end(), [&](int a, int b) {
      const double da = std::hypot(goals[a] % w - cc, goals[a] / w - cr);
      const double db = std::hypot(goals[b] % w - cc, goals[b] / w - cr);
      return da != db ? da < db : a < b;
    });
    bool moved = false;
    while (!remaining.empty()) {
      const int next = remaining.front();
      remaining.erase(remaining.begin());
      // Not reachable with the clearance: skip the room.
      if (AppendLeg(planner, goals, next, room_order, cells)) {
        moved = true;
        break;
      }
    }
    if (!moved) break;
  }
}

// Revisits: back to the first `revisits` rooms of the tour, closing loops.
void Revisit(const std::vector<int>& goals, int revisits, GridPlanner& planner,
             std::vector<int>& room_order, std::vector<int>& cells) {
  const int n_visit = static_cast<int>(room_order.size());
  for (int k = 0; k < std::min(revisits, n_visit); ++k) {
    const int next = room_order[k];
    if (next == room_order.back()) continue;
    AppendLeg(planner, goals, next, room_order, cells);
  }
}

using Polyline = std::vector<std::pair<double, double>>;

// The metric polyline through the cells' centres, smoothed by a moving average; a smoothed point
// that would come closer than half the clearance to a wall keeps its cell centre.
Polyline SmoothedPolyline(const FloorplanWorld& world, const std::vector<int>& cells,
                          const TourOptions& o) {
  const int w = world.width();
  Polyline pts(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    world.CellCentre(cells[i] % w, cells[i] / w, pts[i].first, pts[i].second);
  }
  const int half = static_cast<int>(std::lround(o.smoothing / world.resolution()));
  Polyline smooth(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const int lo = std::max(0, static_cast<int>(i) - half);
    const int hi = std::min(static_cast<int>(pts.size()) - 1, static_cast<int>(i) + half);
    double sx = 0, sy = 0;
    for (int k = lo; k <= hi; ++k) {
      sx += pts[k].first;
      sy += pts[k].second;
    }
    smooth[i] = {sx / (hi - lo + 1), sy / (hi - lo + 1)};
    int c = 0, r = 0;
    if (!world.CellOf(smooth[i].first, smooth[i].second, c, r) ||
        world.clearance()[r * w + c] < 0.5 * o.clearance) {
      smooth[i] = pts[i];
    }
  }
  return smooth;
}

// Sample every `step` metres of arc length; heading towards the point a little ahead on the
// path (the previous heading where that point coincides). Sets tour.length and tour.poses.
void SampleAlongPath(const Polyline& smooth, double step, Tour& tour) {
  std::vector<double> arc(smooth.size(), 0.0);
  for (std::size_t i = 1; i < smooth.size(); ++i) {
    arc[i] = arc[i - 1] + std::hypot(smooth[i].first - smooth[i - 1].first,
                                     smooth[i].second - smooth[i - 1].second);
  }
  tour.length = arc.back();
  if (tour.length / step + 1.0 > kMaxTourFrames) {
    throw Error(
        Printf("[path] step=%g: the tour of %g m would take %.0f frames, more than %.0f "
               "(a larger step, or a plan's resolution?)",
               step, tour.length, std::floor(tour.length / step) + 1.0, kMaxTourFrames));
  }
  const double look = std::max(0.3, 0.5 * step);
  std::size_t j = 0, ahead = 0;
  for (double s = 0.0; s <= tour.length + 1e-9; s += step) {
    while (j + 1 < smooth.size() && arc[j + 1] <= s) ++j;
    ahead = std::max(ahead, j);
    while (ahead + 1 < smooth.size() && arc[ahead] < s + look) ++ahead;
    Pose2D p;
    p.x = smooth[j].first;
    p.y = smooth[j].second;
    const double dx = smooth[ahead].first - p.x, dy = smooth[ahead].second - p.y;
    if (std::hypot(dx, dy) > 1e-6) {
      p.phi = std::atan2(dy, dx);
    } else if (!tour.poses.empty()) {
      p.phi = tour.poses.back().phi;
    }
    tour.poses.push_back(p);
  }
}

}  // namespace

Tour PlanTour(const FloorplanWorld& world, const std::vector<int>& rooms, const TourOptions& o) {
  o.Validate();
  const std::vector<int> goals = RoomGoals(world);
  const std::vector<int> candidates = CandidateRooms(world, rooms);
  GridPlanner planner(world, o);
  // Keep rooms whose goal is traversable and reachable from the first candidate.
  const auto goal_ok = [&](int r) { return goals[r] >= 0 && planner.Traversable(goals[r]); };
  int start = -1;
  for (int r : candidates) {
    if (goal_ok(r)) {
      start = r;
      break;
    }
  }
  if (start < 0) {
    throw Error("path: no room has a cell at clearance=" + std::to_string(o.clearance) +
                " m from the walls");
  }
  std::vector<int> remaining;
  for (int r : candidates) {
    if (r != start && goal_ok(r)) remaining.push_back(r);
  }
  Tour tour;
  tour.room_order.push_back(start);
  std::vector<int> cells = {goals[start]};
  VisitGreedily(world.width(), goals, std::move(remaining), o.max_rooms, planner, tour.room_order,
                cells);
  if (tour.room_order.size() < 2) {
    throw Error("path: fewer than two rooms are reachable from each other at clearance=" +
                std::to_string(o.clearance) + " m");
  }
  Revisit(goals, o.revisits, planner, tour.room_order, cells);
  SampleAlongPath(SmoothedPolyline(world, cells, o), o.step, tour);
  return tour;
}

}  // namespace fp
