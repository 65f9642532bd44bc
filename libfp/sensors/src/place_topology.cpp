#include "fp/sensors/place_topology.h"

#include <algorithm>
#include <cmath>

#include "fp/common/error.h"
#include "fp/model/feature.h"

namespace fp {
namespace {

struct Run {
  int start;   // first bin
  int length;  // bins
};

// Maximal circular runs of bins where `inside(i)` holds.
template <typename Pred>
std::vector<Run> CircularRuns(int n, Pred inside) {
  std::vector<Run> runs;
  int first_out = -1;
  for (int i = 0; i < n; ++i) {
    if (!inside(i)) {
      first_out = i;
      break;
    }
  }
  if (first_out < 0) return {{0, n}};
  int i = first_out;
  for (int step = 0; step < n; ++step, i = (i + 1) % n) {
    if (inside(i) && !inside((i + n - 1) % n)) {
      int len = 0;
      while (len < n && inside((i + len) % n)) ++len;
      runs.push_back({i, len});
    }
  }
  return runs;
}

Direction DirectionOf(double bearing) {
  const double deg = WrapBearing(bearing) * 180.0 / M_PI;
  if (deg < 45.0 || deg >= 315.0) return Direction::kFront;
  if (deg < 135.0) return Direction::kLeft;
  if (deg < 225.0) return Direction::kBehind;
  return Direction::kRight;
}

// Which of the n bins the lasers' view covers (a bin's middle inside an arc); all of them for an
// empty view or one of 360°.
std::vector<bool> SeenBins(const std::vector<FingerprintBuilder::Arc>& view, int n) {
  std::vector<bool> seen(static_cast<std::size_t>(n), view.empty());
  const double bin_rad = 2.0 * M_PI / n;
  for (const FingerprintBuilder::Arc& arc : view) {
    for (int i = 0; i < n; ++i) {
      const double into = WrapBearing((i + 0.5) * bin_rad - arc.from);
      if (arc.width >= 2.0 * M_PI - bin_rad || into <= arc.width) {
        seen[static_cast<std::size_t>(i)] = true;
      }
    }
  }
  return seen;
}

// The type from a part view (place_topology.h): runs of long bins among the bins seen, a run
// that touches an unseen bin reaching the edge of the view.
PlaceType PartViewType(const std::vector<double>& r, const std::vector<bool>& seen,
                       const PlaceTopologyOptions& o) {
  const int n = o.sectors;
  const double bin_rad = 2.0 * M_PI / n;
  const auto wrap = [n](int i) { return static_cast<std::size_t>(((i % n) + n) % n); };
  const int seen_bins = static_cast<int>(std::count(seen.begin(), seen.end(), true));
  if (seen_bins < n / 4) return PlaceType::kUnknown;
  const auto long_bin = [&](int i) { return seen[wrap(i)] && r[wrap(i)] >= o.passage_range; };
  const std::vector<Run> passages = CircularRuns(n, long_bin);
  int long_bins = 0, widest = 0;
  for (const Run& p : passages) long_bins += p.length, widest = std::max(widest, p.length);
  std::vector<double> walls;
  for (int i = 0; i < n; ++i) {
    if (seen[wrap(i)] && !long_bin(i)) walls.push_back(r[wrap(i)]);
  }
  if (walls.empty()) return PlaceType::kRoom;
  std::nth_element(walls.begin(), walls.begin() + walls.size() / 2, walls.end());
  const double wall_median = walls[walls.size() / 2];
  if (long_bins > o.room_open_fraction * seen_bins ||
      widest * bin_rad * 180.0 / M_PI > o.max_passage_deg ||
      wall_median > o.junction_max_wall_range) {
    return PlaceType::kRoom;
  }
  const auto centre = [&](const Run& p) { return (p.start + 0.5 * p.length) * bin_rad; };
  const double straight = o.corridor_straightness_deg * M_PI / 180.0;
  if (passages.size() == 2 &&
      std::abs(AngularDistance(centre(passages[0]), centre(passages[1])) - M_PI) <= straight) {
    return PlaceType::kCorridor;
  }
  if (passages.size() == 1) {
    const Run& p = passages.front();
    const bool walled = seen[wrap(p.start - 1)] && seen[wrap(p.start + p.length)];
    // The view's middle: the middle of its longest run of bins seen.
    const std::vector<Run> views = CircularRuns(n, [&](int i) { return seen[wrap(i)]; });
    const Run& v = *std::max_element(
        views.begin(), views.end(), [](const Run& a, const Run& b) { return a.length < b.length; });
    // Walls at both edges of the view: the bins at each end of it are short.
    const bool sides = !long_bin(v.start) && !long_bin(v.start + v.length - 1);
    if (walled && sides && AngularDistance(centre(p), centre(v)) <= straight) {
      return PlaceType::kCorridor;
    }
  }
  return PlaceType::kUnknown;
}

// Doors: openings in a wall, bins that are farther than both jambs by door_jump. Each opening
// is found once, from its clockwise-side jamb (bin i-1).
std::vector<Door> Doors(const std::vector<double>& r, const PlaceTopologyOptions& o) {
  const int n = o.sectors;
  const double bin_rad = 2.0 * M_PI / n;
  const auto at = [&](int i) { return r[static_cast<std::size_t>(((i % n) + n) % n)]; };
  std::vector<Door> doors;
  for (int i = 0; i < n; ++i) {
    const double right_jamb = at(i - 1);
    if (at(i) - right_jamb < o.door_jump) continue;
    int len = 0;
    while (len < n / 4 && at(i + len) >= right_jamb + 0.5 * o.door_jump) ++len;
    if (len == 0 || len >= n / 4) continue;
    const double left_jamb = at(i + len);
    if (at(i + len - 1) - left_jamb < o.door_jump) continue;  // no jamb on the other side
    const double jamb = std::min(left_jamb, right_jamb);
    const double width = 2.0 * jamb * std::sin(0.5 * len * bin_rad);
    Door door;
    door.direction = DirectionOf((i + 0.5 * len) * bin_rad);
    if (width >= o.door_min_width && width <= o.door_max_width) {
      door.state = DoorState::kOpen;
    } else if (width >= o.partly_open_min_width && width < o.door_min_width) {
      // The leaf stands out from its hinge towards the robot: the nearer jamb is the leaf's.
      door.state =
          left_jamb < right_jamb ? DoorState::kPartlyOpenLeft : DoorState::kPartlyOpenRight;
    } else {
      continue;
    }
    doors.push_back(door);
    i += len - 1;
  }
  return doors;
}

}  // namespace

const OptionTable<PlaceTopologyOptions>& PlaceTopologyOptions::Table() {
  using O = PlaceTopologyOptions;
  static const OptionTable<O> table{{
      IntegerKey("sectors", &O::sectors, Interval('[', 8, kMaxSectors, ']')),
      RealKey("max_range", &O::max_range, Above(0)),
      RealKey("passage_range", &O::passage_range, Above(0)),
      RealKey("room_open_fraction", &O::room_open_fraction, Interval('(', 0, 1, ']')),
      RealKey("max_passage_deg", &O::max_passage_deg, Above(0)),
      RealKey("junction_max_wall_range", &O::junction_max_wall_range, Above(0)),
      RealKey("corridor_straightness_deg", &O::corridor_straightness_deg),
      RealKey("door_jump", &O::door_jump, Above(0)),
      RealKey("door_min_width", &O::door_min_width, Above(0)),
      RealKey("door_max_width", &O::door_max_width, Above(0)),
      RealKey("partly_open_min_width", &O::partly_open_min_width, Above(0)),
  }};
  return table;
}

void PlaceTopologyOptions::Validate() const {
  Table().Validate(*this);
  Table().RequireBelow(*this, "partly_open_min_width", "door_min_width");
  Table().RequireBelow(*this, "door_min_width", "door_max_width");
}

std::vector<double> RangeProfile(const std::vector<ScanPoint>& points,
                                 const PlaceTopologyOptions& o) {
  std::vector<double> profile(static_cast<std::size_t>(o.sectors), o.max_range);
  for (const ScanPoint& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    const double r = std::hypot(p.x, p.y);
    const double b = WrapBearing(std::atan2(p.y, p.x));
    auto bin = static_cast<int>(b / (2.0 * M_PI) * o.sectors);
    bin = std::clamp(bin, 0, o.sectors - 1);
    profile[static_cast<std::size_t>(bin)] = std::min(profile[static_cast<std::size_t>(bin)], r);
  }
  return profile;
}

bool CoversCircle(const LaserView& view, const PlaceTopologyOptions& o) {
  const std::vector<bool> seen = SeenBins(view.arcs, o.sectors);
  return std::count(seen.begin(), seen.end(), false) == 0;
}

PlaceDescription DescribePlace(const std::vector<ScanPoint>& points, const PlaceTopologyOptions& o,
                               const LaserView& view) {
  PlaceDescription d;
  if (points.size() < 8) return d;
  const std::vector<double> r = RangeProfile(points, o);
  const int n = o.sectors;
  const double bin_rad = 2.0 * M_PI / n;
  const auto at = [&](int i) { return r[static_cast<std::size_t>(((i % n) + n) % n)]; };
  const std::vector<bool> seen = SeenBins(view.arcs, n);
  if (std::count(seen.begin(), seen.end(), false) > 0) {
    std::vector<ScanPoint> from_lasers;
    for (const ScanPoint& p : points) from_lasers.push_back({p.x - view.x, p.y - view.y});
    d.type = PartViewType(RangeProfile(from_lasers, o), seen, o);
    d.doors = Doors(r, o);
    return d;
  }

  // Place type from the passages (long free views).
  const auto long_bin = [&](int i) { return at(i) >= o.passage_range; };
  const std::vector<Run> passages = CircularRuns(n, long_bin);
  int long_bins = 0;
  int widest = 0;
  for (const Run& p : passages) long_bins += p.length, widest = std::max(widest, p.length);
  std::vector<double> walls;
  for (int i = 0; i < n; ++i) {
    if (!long_bin(i)) walls.push_back(at(i));
  }
  double wall_median = o.max_range;
  if (!walls.empty()) {
    std::nth_element(walls.begin(), walls.begin() + walls.size() / 2, walls.end());
    wall_median = walls[walls.size() / 2];
  }
  if (long_bins > o.room_open_fraction * n || widest * bin_rad * 180.0 / M_PI > o.max_passage_deg ||
      wall_median > o.junction_max_wall_range || passages.size() <= 1) {
    d.type = PlaceType::kRoom;
  } else if (passages.size() == 2) {
    const auto centre = [&](const Run& p) { return (p.start + 0.5 * p.length) * bin_rad; };
    const double between = AngularDistance(centre(passages[0]), centre(passages[1]));
    d.type = std::abs(between - M_PI) <= o.corridor_straightness_deg * M_PI / 180.0
                 ? PlaceType::kCorridor
                 : PlaceType::kLIntersection;
  } else if (passages.size() == 3) {
    d.type = PlaceType::kTIntersection;
  } else {
    d.type = PlaceType::kCrossIntersection;
  }

  d.doors = Doors(r, o);
  return d;
}

}  // namespace fp
