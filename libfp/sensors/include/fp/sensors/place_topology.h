// Place type and doors from the lasers' 360° view (paper §5; Tapus, Ramel, Dobler & Siegwart,
// IROS 2004 learn these with Bayesian programming — we use fixed geometric rules on the range
// profile, documented here, so that the result is explainable and needs no training data).
//
// The merged scan points (robot frame) become a polar range profile of `sectors` bins (the
// nearest return per bin; a bin with no return counts as max range). Then:
//  - passages: circular runs of bins whose range is at least `passage_range`. If the long bins
//    cover more than `room_open_fraction` of the circle, or one run is wider than
//    `max_passage_deg`, the place is a room (open space all around). Otherwise the bins outside
//    the passages tell whether walls are near: if their median range is above
//    `junction_max_wall_range`, a room; else by the number of passages: 2 nearly opposite
//    (within `corridor_straightness_deg` of 180°) a corridor, 2 otherwise an L intersection,
//    3 a T, 4 or more a +; 0 or 1 passages a room (an enclosed place or a dead end).
//  - a part view (the lasers' fields of view, `view`, cover less than the circle, as one 180°
//    laser does): what lies outside them is not known, so no bin there counts as a passage or
//    a wall, and a passage that reaches the edge of the view may go on beyond it. The profile
//    is then taken around where the lasers look from (a laser 0.8 m ahead of the robot's origin
//    sees the walls beside it at ±65° from the origin, and no ray of it ever falls between ±65°
//    and ±90°, which from the origin would read as open). Then: open
//    space within the view (the same three room tests on the bins seen) is a room; two
//    passages nearly opposite, or one passage alone within `corridor_straightness_deg` of the
//    view's middle with a wall at both edges of the view (two walls along the robot's sides),
//    a corridor; anything else "unknown" — an L, T or + and an enclosed room differ in what the
//    robot does not see. Less than a quarter of the circle seen: unknown.
//  - doors: runs of bins that jump farther than their neighbours by `door_jump` (an opening in
//    a wall); the opening's chord, at the nearer jamb's range, of width in
//    [door_min_width, door_max_width] is an open door, in [partly_open_min_width,
//    door_min_width) a partly open door whose leaf is on the side of the nearer jamb (left =
//    counter-clockwise side seen from the robot). Direction: the opening's centre bearing,
//    front within ±45°, then left, behind, right. A closed door looks like wall to a laser and
//    is not reported.
#pragma once

#include <vector>

#include "fp/common/option_table.h"
#include "fp/model/fingerprint_builder.h"
#include "fp/model/place.h"
#include "fp/model/place_scan.h"

namespace fp {

/// The most sectors of the polar range profile: 0.01° each. Every frame's profile is built and
/// scanned sector by sector: the time and memory grow with the count.
inline constexpr int kMaxSectors = 36000;

/// INI section [topology].
struct PlaceTopologyOptions : public TableOptions<PlaceTopologyOptions> {
  static constexpr const char* kSection = "topology";
  int sectors = 180;  ///< in [8, kMaxSectors]
  double max_range = 8.0;
  double passage_range = 3.5;
  double room_open_fraction = 0.5;
  double max_passage_deg = 120.0;
  double junction_max_wall_range = 2.0;
  double corridor_straightness_deg = 30.0;
  double door_jump = 1.0;
  double door_min_width = 0.6;
  double door_max_width = 1.3;
  double partly_open_min_width = 0.25;

  void Validate() const;
  /// Its INI keys, which TableOptions loads strictly and saves exactly.
  static const OptionTable<PlaceTopologyOptions>& Table();
};

/// The polar range profile: `sectors` bins from bearing 0, each the nearest return's range,
/// capped at max_range (max_range where there is no return).
std::vector<double> RangeProfile(const std::vector<ScanPoint>& points,
                                 const PlaceTopologyOptions& options);

/// What the lasers of a frame cover: the bearings of their fields of view (robot frame) and
/// where they look from.
struct LaserView {
  std::vector<FingerprintBuilder::Arc> arcs;  ///< empty: all around
  double x = 0.0, y = 0.0;                    ///< the mean of the lasers' origins (robot frame)
};

/// True when `view` covers every bin of the profile (an empty view does).
bool CoversCircle(const LaserView& view, const PlaceTopologyOptions& options);

/// Place type and doors from the robot-frame points of the lasers' view (see the file comment).
/// Fewer than 8 points → an unknown type and no doors.
PlaceDescription DescribePlace(const std::vector<ScanPoint>& points,
                               const PlaceTopologyOptions& options,
                               const LaserView& view = LaserView());

}  // namespace fp
