// INI section [localization]: the options of the components the SLAM loop (topo_slam.h) is made
// of, one struct each — the motion and observation models (pomdp.h), which nodes an event aligns
// (below), the scan check (scan_verification.h), the re-anchoring of the odometry's frame
// (odometry_frame.h) and the gate of map writes (below). The section's keys are those of all of
// them, flat, as one table (localization_options.cpp): a component takes only its own struct.
#pragma once

#include "fp/common/option_table.h"
#include "fp/slam/odometry_frame.h"
#include "fp/slam/pomdp.h"
#include "fp/slam/scan_verification.h"

namespace fp {

/// Which nodes' fingerprints an event aligns with its own (topo_slam.h, "At scale").
enum class NodeAlignment {
  /// Every node, every event: the dense loop, the reference (O(nodes) alignments per event).
  kAll,
  /// The nodes the motion model reaches, the new-place sample, the nodes nearest the robot
  /// and, when the robot was not sure at the previous event, the top_k of lowest cost; the
  /// other nodes' mass is pooled (belief_floor).
  kPlausible,
};

/// Which nodes an event aligns exactly, and what becomes of the others' mass.
struct NodeSearchOptions {
  NodeAlignment align_nodes = NodeAlignment::kPlausible;
  /// With align_nodes = plausible: the nodes of lowest fingerprint cost aligned exactly when the
  /// robot may be lost: it was not sure at the previous event and at least lost_pooled_mass of
  /// its belief was pooled then (the nodes it tracks explained that event little better than an
  /// average place does: global localization, a kidnapping).
  int top_k = 16;
  double lost_pooled_mass = 0.01;
  /// With align_nodes = plausible: a node whose belief falls below this is pooled — its mass
  /// kept, spread over every node at the next prediction, as an unmodelled move is.
  double belief_floor = 1e-6;
};

/// When the map may be written (paper §5: only while the robot is sure where it is).
struct MapWriteGateOptions {
  /// Entropy threshold α (nats): the map is written only while H(b) < α.
  double entropy_threshold = 0.5;
  /// The drive from the last node the robot was sure of is recorded (an edge) when it is sure
  /// again, if that was at most this many place events ago: so a loop closes even when the first
  /// sight of the known place was not yet sure enough.
  int max_unsure_events = 3;
};

/// INI section [localization].
struct LocalizationOptions : public TableOptions<LocalizationOptions> {
  static constexpr const char* kSection = "localization";
  MotionModelOptions motion;
  ObservationOptions observation;
  NodeSearchOptions search;
  ScanCheckOptions scan_check;
  AnchoringOptions anchoring;
  MapWriteGateOptions gate;

  void Validate() const;
  /// Its INI keys, which TableOptions loads strictly and saves exactly.
  static const OptionTable<LocalizationOptions>& Table();
};

}  // namespace fp
