// What the robot has at one place (paper §5): the fingerprint it took there, the place type and
// doors the lasers saw, its laser scans and the odometry it had driven. The place event rules
// (place_event_trigger.h, place_event_detector.h) decide which frames are places; the SLAM loop
// (slam/topo_slam.h) takes one POMDP step per event.
#pragma once

#include <optional>

#include "fp/common/pose.h"
#include "fp/common/truth_io.h"
#include "fp/model/fingerprint.h"
#include "fp/model/place.h"
#include "fp/model/place_scan.h"

namespace fp {

struct PlaceEvent {
  double timestamp = 0.0;
  /// Odometry-integrated pose at the event (odometry frame).
  Pose2D odometry;
  Fingerprint fingerprint;
  PlaceDescription place;
  /// The place type was told from a part view (one 180° laser: place_topology.h): it changes
  /// with the robot's heading at one place, so the POMDP does not weigh it (it is the map's,
  /// for the pictures and the report).
  bool type_from_part_view = false;
  /// The merged laser scan at the event (robot frame); empty without lasers.
  PlaceScan scan;
  /// The scans of the last few metres driven, in the same frame (sensors/scan_odometry.h): what
  /// a new node keeps to verify later visits; empty: the scan.
  PlaceScan surroundings;
  /// Ground truth, for evaluation only (never used by the loop's decisions).
  std::optional<TruthRecord> truth;
};

}  // namespace fp
