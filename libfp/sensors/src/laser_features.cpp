#include "fp/sensors/laser_features.h"

#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/poses/CPose3D.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "fp/common/error.h"

namespace fp {

namespace {
constexpr double kDeg = M_PI / 180.0;

// A total-least-squares line: centroid and unit direction. Closed form for 2D (the principal
// axis of the 2×2 scatter matrix); cheaper than a general eigen solver per segment.
struct Line {
  double cx = 0.0, cy = 0.0, dx = 1.0, dy = 0.0;
  double Distance(double x, double y) const { return std::abs((x - cx) * dy - (y - cy) * dx); }
  void Project(double x, double y, double& px, double& py) const {
    const double t = (x - cx) * dx + (y - cy) * dy;
    px = cx + t * dx;
    py = cy + t * dy;
  }
};

Line FitLine(const std::vector<LaserPoint>& pts, const std::vector<int>& run, int lo, int hi) {
  Line l;
  const int n = hi - lo + 1;
  for (int i = lo; i <= hi; ++i) {
    l.cx += pts[run[i]].x;
    l.cy += pts[run[i]].y;
  }
  l.cx /= n;
  l.cy /= n;
  double sxx = 0, syy = 0, sxy = 0;
  for (int i = lo; i <= hi; ++i) {
    const double ex = pts[run[i]].x - l.cx, ey = pts[run[i]].y - l.cy;
    sxx += ex * ex;
    syy += ey * ey;
    sxy += ex * ey;
  }
  const double a = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  l.dx = std::cos(a);
  l.dy = std::sin(a);
  return l;
}

// Angle between two undirected lines, in [0, π/2].
double LineAngle(const Line& a, const Line& b) {
  return std::acos(std::min(1.0, std::abs(a.dx * b.dx + a.dy * b.dy)));
}

bool Intersect(const Line& a, const Line& b, double& x, double& y) {
  const double det = a.dx * (-b.dy) - a.dy * (-b.dx);
  if (std::abs(det) < 1e-9) return false;
  const double rx = b.cx - a.cx, ry = b.cy - a.cy;
  const double t = (rx * (-b.dy) - ry * (-b.dx)) / det;
  x = a.cx + t * a.dx;
  y = a.cy + t * a.dy;
  return true;
}
}  // namespace

const OptionTable<LaserOptions>& LaserOptions::Table() {
  using O = LaserOptions;
  static const OptionTable<O> table{{
      RealKey("aperture_override_deg", &O::aperture_override_deg, Interval('[', 0, 360, ']'),
              "0 = use each scan's aperture"),
      RealKey("max_range_fraction", &O::max_range_fraction, Interval('(', 0, 1, ']')),
      RealKey("jump_distance_m", &O::jump_distance_m, Above(0)),
      RealKey("jump_relative", &O::jump_relative, AtLeast(0)),
      RealKey("max_bearing_gap_deg", &O::max_bearing_gap_deg, Above(0)),
      RealKey("split_distance_m", &O::split_distance_m, Above(0)),
      RealKey("split_relative", &O::split_relative, AtLeast(0)),
      RealKey("merge_angle_deg", &O::merge_angle_deg, AtLeast(0)),
      IntegerKey("min_segment_points", &O::min_segment_points, AtLeast(2)),
      RealKey("min_segment_length_m", &O::min_segment_length_m, AtLeast(0)),
      RealKey("corner_min_angle_deg", &O::corner_min_angle_deg, Interval('(', 0, 90, ']')),
      RealKey("corner_max_distance_m", &O::corner_max_distance_m, Above(0)),
      BoolKey("segment_ends", &O::segment_ends),
      RealKey("beacon_min_intensity", &O::beacon_min_intensity, AtLeast(0)),
      RealKey("beacon_relative_intensity", &O::beacon_relative_intensity, AtLeast(0)),
      RealKey("beacon_cluster_distance_m", &O::beacon_cluster_distance_m, Above(0)),
      RealKey("duplicate_bearing_deg", &O::duplicate_bearing_deg, AtLeast(0)),
  }};
  return table;
}

void LaserOptions::Validate() const {
  Table().Validate(*this);
}

std::vector<LaserPoint> MergeScans(
    const std::vector<std::shared_ptr<const mrpt::obs::CObservation2DRangeScan>>& scans,
    const LaserOptions& options) {
  std::vector<LaserPoint> points;
  int scan_index = 0;
  for (const auto& scan : scans) {
    if (!scan) continue;
    const std::size_t n = scan->getScanSize();
    const bool intensity = scan->hasIntensity();
    const double max_range = options.max_range_fraction * scan->maxRange;
    const double aperture = options.aperture_override_deg > 0.0
                                ? options.aperture_override_deg * kDeg
                                : static_cast<double>(scan->aperture);
    const double step = n > 1 ? aperture / static_cast<double>(n - 1) : 0.0;
    // A 360° scan: the step between its last and first ray is about one ray step.
    const bool full = n > 2 && aperture + 1.5 * step >= 2.0 * M_PI;
    const std::size_t begin = points.size();
    for (std::size_t i = 0; i < n; ++i) {
      const double r = scan->getScanRange(i);
      if (!scan->getScanRangeValidity(i) || !std::isfinite(r) || r <= 0.0 || r >= max_range) {
        continue;
      }
      double a = n > 1 ? -0.5 * aperture + step * static_cast<double>(i) : 0.0;
      if (!scan->rightToLeft) a = -a;
      double gx = 0, gy = 0, gz = 0;
      scan->sensorPose.composePoint(r * std::cos(a), r * std::sin(a), 0.0, gx, gy, gz);
      LaserPoint p;
      p.x = gx;
      p.y = gy;
      p.range = std::hypot(gx, gy);
      if (!(p.range > 1e-6)) continue;
      p.bearing = WrapBearing(std::atan2(gy, gx));
      p.has_intensity = intensity;
      if (intensity) p.intensity = scan->getScanIntensity(i);
      p.scan = scan_index;
      p.sensor_angle = a;
      p.full_circle = full;
      points.push_back(p);
    }
    // Counter-clockwise ray order (a left-to-right scan is reversed).
    if (!scan->rightToLeft) std::reverse(points.begin() + begin, points.end());
    ++scan_index;
  }
  return points;
}

LaserFeatureExtractor::LaserFeatureExtractor(LaserOptions options, UncertaintyModel model)
    : options_(options), model_(model) {
  options_.Validate();
  model_.Validate();
}

bool LaserFeatureExtractor::IsJump(const LaserPoint& a, const LaserPoint& b) const {
  const double d = std::hypot(a.x - b.x, a.y - b.y);
  return d > options_.jump_distance_m + options_.jump_relative * std::min(a.range, b.range);
}

bool LaserFeatureExtractor::IsGap(const LaserPoint& a, const LaserPoint& b) const {
  return a.scan != b.scan ||
         AngularDistance(a.sensor_angle, b.sensor_angle) > options_.max_bearing_gap_deg * kDeg;
}

std::vector<std::vector<int>> LaserFeatureExtractor::Runs(
    const std::vector<LaserPoint>& points) const {
  std::vector<std::vector<int>> runs;
  const int total = static_cast<int>(points.size());
  for (int begin = 0; begin < total;) {
    int end = begin;  // one scan: [begin, end)
    while (end < total && points[end].scan == points[begin].scan) ++end;
    const int n = end - begin;
    const bool circular = points[begin].full_circle && n > 2;
    // breaks[i]: a run ends between point begin+i and the next one (of this scan).
    std::vector<char> breaks(n, 0);
    int first_break = -1;
    for (int i = 0; i < n; ++i) {
      const bool last = i == n - 1;
      if (last && !circular) {
        breaks[i] = 1;
      } else {
        const LaserPoint& a = points[begin + i];
        const LaserPoint& b = points[begin + (last ? 0 : i + 1)];
        breaks[i] = (IsGap(a, b) || IsJump(a, b)) ? 1 : 0;
      }
      if (breaks[i] && first_break < 0) first_break = i;
    }
    if (first_break < 0) {  // a closed loop of points: cut it anywhere
      runs.emplace_back(n);
      for (int i = 0; i < n; ++i) runs.back()[i] = begin + i;
    } else {
      std::vector<int> current;
      for (int k = 1; k <= n; ++k) {
        const int i = (first_break + k) % n;
        current.push_back(begin + i);
        if (breaks[i]) {
          runs.push_back(std::move(current));
          current.clear();
        }
      }
    }
    begin = end;
  }
  return runs;
}

std::vector<LaserSegment> LaserFeatureExtractor::SegmentRun(const std::vector<LaserPoint>& pts,
                                                            const std::vector<int>& run,
                                                            int run_index) const {
  std::vector<LaserSegment> out;
  const int n = static_cast<int>(run.size());
  if (n < options_.min_segment_points) return out;
  const auto threshold = [&](int i) {
    return options_.split_distance_m + options_.split_relative * pts[run[i]].range;
  };
  // Split: iterative end-point fit (explicit stack, no recursion depth issue on long runs).
  std::vector<std::pair<int, int>> pieces, stack{{0, n - 1}};
  while (!stack.empty()) {
    const auto [lo, hi] = stack.back();
    stack.pop_back();
    const LaserPoint& a = pts[run[lo]];
    const LaserPoint& b = pts[run[hi]];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    int worst = -1;
    double worst_excess = 0.0;
    if (hi - lo >= 2 && len > 1e-9) {
      for (int i = lo + 1; i < hi; ++i) {
        const LaserPoint& p = pts[run[i]];
        const double d = std::abs((p.x - a.x) * (b.y - a.y) - (p.y - a.y) * (b.x - a.x)) / len;
        const double excess = d - threshold(i);
        if (excess > worst_excess) {
          worst_excess = excess;
          worst = i;
        }
      }
    }
    if (worst < 0) {
      pieces.emplace_back(lo, hi);
    } else {
      stack.emplace_back(worst, hi);  // popped after the left half: pieces stay in order
      stack.emplace_back(lo, worst);
    }
  }
  // Merge: neighbouring pieces on one line (split can over-segment noisy walls).
  std::vector<std::pair<int, int>> merged;
  for (const auto& piece : pieces) {
    if (!merged.empty()) {
      auto& prev = merged.back();
      const Line l1 = FitLine(pts, run, prev.first, prev.second);
      const Line l2 = FitLine(pts, run, piece.first, piece.second);
      if (LineAngle(l1, l2) < options_.merge_angle_deg * kDeg) {
        const Line both = FitLine(pts, run, prev.first, piece.second);
        bool ok = true;
        for (int i = prev.first; i <= piece.second && ok; ++i) {
          ok = both.Distance(pts[run[i]].x, pts[run[i]].y) <= threshold(i);
        }
        if (ok) {
          prev.second = piece.second;
          continue;
        }
      }
    }
    merged.push_back(piece);
  }
  for (const auto& [lo, hi] : merged) {
    // A split point is shared by both pieces; give it to the earlier one only.
    const int first = (!out.empty() && out.back().last == lo) ? lo + 1 : lo;
    if (hi - first + 1 < options_.min_segment_points) continue;
    const Line l = FitLine(pts, run, first, hi);
    LaserSegment s;
    l.Project(pts[run[first]].x, pts[run[first]].y, s.x0, s.y0);
    l.Project(pts[run[hi]].x, pts[run[hi]].y, s.x1, s.y1);
    if (std::hypot(s.x1 - s.x0, s.y1 - s.y0) < options_.min_segment_length_m) continue;
    s.run = run_index;
    s.first = first;
    s.last = hi;
    out.push_back(s);
  }
  return out;
}

std::vector<LaserSegment> LaserFeatureExtractor::Segments(
    const std::vector<LaserPoint>& points) const {
  std::vector<LaserSegment> all;
  const auto runs = Runs(points);
  for (int r = 0; r < static_cast<int>(runs.size()); ++r) {
    auto s = SegmentRun(points, runs[r], r);
    all.insert(all.end(), s.begin(), s.end());
  }
  return all;
}

std::vector<Feature> LaserFeatureExtractor::Extract(
    const std::vector<std::shared_ptr<const mrpt::obs::CObservation2DRangeScan>>& scans) const {
  return ExtractFromPoints(MergeScans(scans, options_));
}

namespace {

// Appends the feature `symbol` seen at (x, y) in the robot frame.
void AddFeature(const UncertaintyModel& model, char symbol, double x, double y, double value,
                std::vector<Feature>& features) {
  Feature f;
  f.symbol = symbol;
  f.bearing = WrapBearing(std::atan2(y, x));
  f.value = value;
  f.u = model.ForFeature(symbol, value);
  features.push_back(f);
}

// The neighbour `step` (+1 or -1) of point i within the same scan, wrapping around a 360° scan;
// -1 if there is none.
int ScanNeighbour(const std::vector<LaserPoint>& points, int i, int step) {
  const int np = static_cast<int>(points.size());
  int j = i + step;
  const bool full = points[i].full_circle;
  if (j < 0 || j >= np || points[j].scan != points[i].scan) {
    if (!full) return -1;
    j = i;  // walk to the other end of this scan
    while (j - step >= 0 && j - step < np && points[j - step].scan == points[i].scan) {
      j -= step;
    }
  }
  return j == i ? -1 : j;
}

// Corners 'c': where the lines of consecutive segments of a run meet at a sharp enough angle near
// both segments' ends; a `closed` run's last and first segments meet too.
void AddCorners(const std::vector<LaserPoint>& points, const std::vector<int>& run,
                const std::vector<LaserSegment>& segments, bool closed, const LaserOptions& o,
                const UncertaintyModel& model, std::vector<Feature>& features) {
  const auto line_of = [&](const LaserSegment& s) { return FitLine(points, run, s.first, s.last); };
  const std::size_t pairs = segments.size() < 2 ? 0 : segments.size() - (closed ? 0 : 1);
  for (std::size_t k = 0; k < pairs; ++k) {
    const LaserSegment& s_a = segments[k];
    const LaserSegment& s_b = segments[(k + 1) % segments.size()];
    const Line a = line_of(s_a);
    const Line b = line_of(s_b);
    if (LineAngle(a, b) < o.corner_min_angle_deg * kDeg) continue;
    double x = 0, y = 0;
    if (!Intersect(a, b, x, y)) continue;
    const double da = std::hypot(x - s_a.x1, y - s_a.y1);
    const double db = std::hypot(x - s_b.x0, y - s_b.y0);
    if (da > o.corner_max_distance_m || db > o.corner_max_distance_m) continue;
    AddFeature(model, 'c', x, y, std::hypot(x, y), features);
  }
}

// The beacon threshold of each scan: an absolute floor, or a multiple of its median intensity.
std::map<int, double> BeaconThresholds(const std::vector<LaserPoint>& points,
                                       const LaserOptions& o) {
  std::map<int, std::vector<double>> intensities;
  for (const LaserPoint& p : points) {
    if (p.has_intensity) intensities[p.scan].push_back(p.intensity);
  }
  std::map<int, double> threshold;
  for (auto& [scan, v] : intensities) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    threshold[scan] =
        std::max(o.beacon_min_intensity, o.beacon_relative_intensity * v[v.size() / 2]);
  }
  return threshold;
}

// Beacons 'b': bearing-consecutive high-intensity returns close together form one reflector, at
// their mean position with their mean intensity.
void AddBeacons(const std::vector<LaserPoint>& points, const LaserOptions& o,
                const UncertaintyModel& model, std::vector<Feature>& features) {
  std::map<int, double> threshold = BeaconThresholds(points, o);
  std::vector<int> cluster;
  const auto flush = [&]() {
    if (cluster.empty()) return;
    double sx = 0, sy = 0, si = 0;
    for (int i : cluster) {
      sx += points[i].x;
      sy += points[i].y;
      si += points[i].intensity;
    }
    const double m = static_cast<double>(cluster.size());
    AddFeature(model, 'b', sx / m, sy / m, si / m, features);
    cluster.clear();
  };
  const int np = static_cast<int>(points.size());
  for (int i = 0; i < np; ++i) {
    const LaserPoint& p = points[i];
    if (i > 0 && points[i - 1].scan != p.scan) flush();
    if (!p.has_intensity || p.intensity < threshold[p.scan]) {
      flush();
      continue;
    }
    if (!cluster.empty()) {
      const LaserPoint& q = points[cluster.back()];
      if (std::hypot(p.x - q.x, p.y - q.y) > o.beacon_cluster_distance_m) flush();
    }
    cluster.push_back(i);
  }
  flush();
}

// The features sorted by bearing, each dropped if one of its symbol already kept lies within
// duplicate_bearing_deg.
std::vector<Feature> SortedWithoutDuplicates(std::vector<Feature> features, const LaserOptions& o) {
  std::stable_sort(features.begin(), features.end(),
                   [](const Feature& a, const Feature& b) { return a.bearing < b.bearing; });
  std::vector<Feature> unique;
  for (const Feature& f : features) {
    bool duplicate = false;
    for (const Feature& g : unique) {
      if (g.symbol == f.symbol &&
          AngularDistance(g.bearing, f.bearing) < o.duplicate_bearing_deg * kDeg) {
        duplicate = true;
        break;
      }
    }
    if (!duplicate) unique.push_back(f);
  }
  return unique;
}

}  // namespace

void LaserFeatureExtractor::AddRunFeatures(const std::vector<LaserPoint>& points,
                                           const std::vector<int>& run, int run_index,
                                           std::vector<Feature>& features) const {
  const int np = static_cast<int>(points.size());
  const auto segments = SegmentRun(points, run, run_index);
  // A run that closes on itself (a 360° scan without any jump) has no free end, and its last
  // and first segments meet too.
  const int across = ScanNeighbour(points, run.back(), +1);
  const bool closed = across == run.front() && !IsGap(points[run.back()], points[across]) &&
                      !IsJump(points[run.back()], points[across]);
  AddCorners(points, run, segments, closed, options_, model_, features);
  if (options_.segment_ends && !closed && !segments.empty() && np > 1) {
    // The neighbour across the run's boundary must be close in bearing (not the edge of the
    // field of view) and farther away (this run occludes it).
    const auto occluding = [&](int own, int other) {
      return !IsGap(points[own], points[other]) && points[other].range > points[own].range;
    };
    const auto& s0 = segments.front();
    const int before = ScanNeighbour(points, run.front(), -1);
    if (s0.first <= 1 && before >= 0 && occluding(run.front(), before)) {
      AddFeature(model_, 'e', s0.x0, s0.y0, std::hypot(s0.x0, s0.y0), features);
    }
    const auto& s1 = segments.back();
    const int after = ScanNeighbour(points, run.back(), +1);
    if (s1.last >= static_cast<int>(run.size()) - 2 && after >= 0 && occluding(run.back(), after)) {
      AddFeature(model_, 'e', s1.x1, s1.y1, std::hypot(s1.x1, s1.y1), features);
    }
  }
}

std::vector<Feature> LaserFeatureExtractor::ExtractFromPoints(
    const std::vector<LaserPoint>& points) const {
  std::vector<Feature> features;
  const auto runs = Runs(points);
  for (int r = 0; r < static_cast<int>(runs.size()); ++r) {
    AddRunFeatures(points, runs[r], r, features);
  }
  AddBeacons(points, options_, model_, features);
  return SortedWithoutDuplicates(std::move(features), options_);
}

}  // namespace fp
