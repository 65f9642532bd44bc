#include "fp/pipeline/place_event_source.h"

#include <chrono>
#include <vector>

#include "fp/sensors/laser_features.h"
#include "fp/sensors/place_topology.h"

namespace fp {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

PlaceEventSource::PlaceEventSource(const PlaceEventSourceOptions& options,
                                   std::optional<PlaceMode> mode)
    : options_(options),
      mode_(mode.value_or(options.extraction.extract.place_mode)),
      extractor_(options.extraction),
      detector_(mode_ == PlaceMode::kEveryFrame, options.extraction.extract.place_distance_m),
      trigger_(options.events, options.matching) {}

PlaceDescription PlaceEventSource::Describe(const SensorFrame& frame) {
  const auto start = Clock::now();
  merged_.clear();
  std::vector<ScanPoint> points;
  if (options_.extraction.extract.use_laser) {
    merged_ = MergeScans(frame.scans, options_.extraction.laser);
    for (const LaserPoint& p : merged_) points.push_back({p.x, p.y});
  }
  // The view the lasers had: a single 180° laser leaves half the circle unknown.
  const LaserView view = extractor_.LaserViewOf(frame);
  part_view_ = !CoversCircle(view, options_.topology);
  PlaceDescription place = DescribePlace(points, options_.topology, view);
  topology_seconds_ += SecondsSince(start);
  return place;
}

Fingerprint PlaceEventSource::Extract(const SensorFrame& frame, const std::string& source,
                                      bool merged) {
  const auto start = Clock::now();
  Fingerprint f =
      merged ? extractor_.FromFrame(frame, source, merged_) : extractor_.FromFrame(frame, source);
  extract_seconds_ += SecondsSince(start);
  return f;
}

bool PlaceEventSource::Consider(const SensorFrame& frame, const std::string& source,
                                Fingerprint& fingerprint, PlaceDescription* place) {
  if (mode_ != PlaceMode::kEvents) {
    if (!detector_.IsPlace(frame.odometry)) return false;
    if (place) *place = Describe(frame);
    fingerprint = Extract(frame, source, place != nullptr);
    return true;
  }
  const PlaceDescription described = Describe(frame);
  // A type told from a part view changes with the heading (a corridor seen along, then across
  // a door, then unknown at its end): such changes start no event, as "unknown" starts none
  // (and the POMDP does not weigh it either: place_event.h).
  const PlaceType trigger_type = part_view_ ? PlaceType::kUnknown : described.type;
  bool needs_fingerprint = false;
  const bool event = trigger_.Decide(frame.odometry, trigger_type, &needs_fingerprint);
  if (!event && !needs_fingerprint) return false;
  fingerprint = Extract(frame, source, true);
  if (!event && !trigger_.IsDissimilar(fingerprint)) return false;
  trigger_.Accept(frame.odometry, trigger_type, fingerprint);
  if (place) *place = described;
  return true;
}

}  // namespace fp
