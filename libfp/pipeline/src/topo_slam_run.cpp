#include "fp/pipeline/topo_slam_run.h"

#include <chrono>
#include <optional>

#include "fp/common/error.h"
#include "fp/common/truth_track.h"
#include "fp/pipeline/place_event_source.h"
#include "fp/sensors/rawlog_io.h"
#include "fp/sensors/scan_odometry.h"

namespace fp {
namespace {

using Clock = std::chrono::steady_clock;

// Accumulates the time of one stage.
class StageTimer {
 public:
  explicit StageTimer(double& total) : total_(total), start_(Clock::now()) {}
  ~StageTimer() { total_ += std::chrono::duration<double>(Clock::now() - start_).count(); }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

 private:
  double& total_;
  Clock::time_point start_;
};

}  // namespace

void CheckTopoSlamConfig(const Config& cfg) {
  if (cfg.camera.lower_band) {
    // A map's nodes hold one ring (packed_fingerprint.h); matching and updating a node ring by
    // ring is not built.
    throw Error(
        "[camera] lower_band = true: topo-slam does not support the camera's lower band yet "
        "(fp-extract, fp-match and fp-eval do); set it to false for topo-slam");
  }
  if (cfg.camera.band_layers != 1) {
    // The same: each layer is two more rings.
    throw Error("[camera] band_layers = " + std::to_string(cfg.camera.band_layers) +
                ": topo-slam does not support the camera's band layers yet (fp-extract, "
                "fp-match and fp-eval do); set it to 1 for topo-slam");
  }
}

TopoSlamRunResult RunTopoSlam(const Config& cfg, const TopoSlamInputs& in,
                              const std::function<void(double, int)>& progress) {
  CheckTopoSlamConfig(cfg);
  double t_read = 0, t_odometry = 0, t_slam = 0;
  const auto start = Clock::now();
  std::optional<TruthTrack> truth;
  if (!in.truth.empty()) truth.emplace(in.truth);

  TopoSlamOptions so;
  so.mapping = in.mapping;
  so.localization = cfg.localization;
  so.map_update = cfg.map_update;
  so.relaxation = cfg.relaxation;
  so.matching = cfg.matching;
  TopoSlam slam(so, in.initial);
  PlaceEventSource places(cfg.PlaceEvents(), PlaceMode::kEvents);
  RawlogReader reader(in.rawlog, cfg.rawlog);
  ScanOdometry odometry(cfg.scan_odometry, cfg.laser);

  TopoSlamRunResult result;
  SensorFrame frame;
  Pose2D integrated;  // frames without odometry keep the last pose (scan_odometry.h)
  Fingerprint fingerprint;
  PlaceDescription place;
  while (true) {
    bool more;
    {
      StageTimer t(t_read);
      more = reader.Next(frame);
    }
    if (!more) break;
    ++result.summary.frames;
    result.summary.frames_with_scans += frame.scans.empty() ? 0 : 1;
    result.summary.frames_with_images += frame.images.empty() ? 0 : 1;
    if (frame.scans.empty() && frame.images.empty()) continue;
    {
      StageTimer t(t_odometry);
      integrated = odometry.Update(frame);
    }
    // Wheels that never move know no distance: the scans' drive spaces the events then.
    if (odometry.wheels_still()) frame.odometry = integrated;
    if (!places.Consider(frame, in.rawlog, fingerprint, &place)) continue;

    PlaceEvent e;
    e.timestamp = frame.timestamp;
    e.odometry = integrated;
    e.fingerprint = std::move(fingerprint);
    e.place = place;
    e.type_from_part_view = places.part_view();
    for (const LaserPoint& p : odometry.last_scan()) e.scan.push_back({p.x, p.y});
    e.surroundings = odometry.Surroundings();
    if (truth) {
      e.truth = truth->At(frame.index, frame.timestamp, in.rawlog, reader.times_lost());
    }
    {
      StageTimer t(t_slam);
      result.trace.push_back(slam.Process(e));
    }
    if (progress) progress(reader.Progress(), static_cast<int>(result.trace.size()));
  }

  reader.CheckSelectedLabelsSeen();
  reader.CheckSensorsSeen();
  if (truth) truth->CheckFrames(reader.frames(), in.rawlog);
  result.warnings = reader.warnings();
  if (odometry.wheels_still()) {
    result.warnings.push_back(in.rawlog +
                              ": the wheel odometry never moves while the scans do: the drive "
                              "is the scan matching's alone ([scan_odometry])");
  }
  SlamRunSummary& s = result.summary;
  s.ranges_dropped = static_cast<long long>(reader.ranges_dropped());
  result.map = slam.map();
  s.input = in.rawlog;
  s.events = static_cast<int>(result.trace.size());
  s.loop_closures = slam.loop_closures();
  for (const auto& o : result.trace) s.map_writes += o.map_written ? 1 : 0;
  s.accuracy_radius = in.accuracy_radius;
  s.relaxations = slam.relaxations();
  s.node_pose_error = EvaluateNodePoses(result.map, slam.poses_as_made());
  s.evaluation = EvaluateSlam(result.map, result.trace, in.accuracy_radius,
                              cfg.localization.gate.entropy_threshold);
  s.timings = {{"read", t_read},
               {"odometry", t_odometry},
               {"topology", places.topology_seconds()},
               {"extraction", places.extract_seconds()},
               {"localization", t_slam},
               {"relaxation", slam.relaxation_seconds()},
               {"total", std::chrono::duration<double>(Clock::now() - start).count()}};
  return result;
}

}  // namespace fp
