#include "fp/pipeline/extraction_run.h"

#include <chrono>
#include <optional>

#include "fp/common/error.h"
#include "fp/common/truth_track.h"
#include "fp/pipeline/place_event_source.h"
#include "fp/sensors/image_list.h"
#include "fp/sensors/place_extractor.h"
#include "fp/sensors/rawlog_io.h"
#include "fp/sensors/scan_odometry.h"

namespace fp {

namespace {
using Clock = std::chrono::steady_clock;
double Seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

void Count(const Fingerprint& f, ExtractionStats& stats) {
  stats.features += f.size();
  stats.empty += f.empty() ? 1 : 0;
}
}  // namespace

std::vector<Fingerprint> ExtractFromRawlog(const std::string& path, const std::string& truth_path,
                                           const Config& cfg, ExtractionStats& stats,
                                           const ProgressCallback& progress,
                                           std::vector<PlaceDescriptor>* descriptors,
                                           OdometrySource odometry) {
  std::optional<TruthTrack> truth;
  if (!truth_path.empty()) truth.emplace(truth_path);
  std::optional<ScanOdometry> scan_odometry;
  if (!truth && odometry == OdometrySource::kScanMatched) {
    scan_odometry.emplace(cfg.scan_odometry, cfg.laser);
  }
  PlaceEventSource places(cfg.PlaceEvents());
  const PlaceExtractorOptions extraction = cfg.Extraction();
  RawlogReader reader(path, cfg.rawlog);
  std::vector<Fingerprint> out;
  SensorFrame frame;
  Fingerprint f;
  while (reader.Next(frame)) {
    ++stats.inputs;
    if (frame.scans.empty() && frame.images.empty()) continue;
    // Every frame is fed (in order), not only the places: the alignment is frame to frame.
    std::optional<Pose2D> refined;
    if (scan_odometry) refined = scan_odometry->Update(frame);
    const bool is_place = places.Consider(frame, path, f);
    stats.extract_seconds = places.extract_seconds() + places.topology_seconds();
    if (!is_place) continue;
    if (truth) {
      const TruthRecord t = truth->At(frame.index, frame.timestamp, path, reader.times_lost());
      f.label = t.room >= 0 ? "room_" + std::to_string(t.room) : "";
      f.pose = t.pose;
    } else if (refined) {
      f.pose = refined;
    } else if (frame.odometry) {
      f.pose = frame.odometry;
    }
    if (cfg.extract.skip_empty && f.empty()) continue;
    if (descriptors) {
      PlaceDescriptor d = DescribeFrame(frame, extraction, path);
      d.id = f.id;
      d.label = f.label;
      descriptors->push_back(std::move(d));
    }
    Count(f, stats);
    out.push_back(std::move(f));
    if (progress) progress(reader.Progress(), out.size());
  }
  reader.CheckSelectedLabelsSeen();
  reader.CheckSensorsSeen();
  if (truth) truth->CheckFrames(reader.frames(), path);
  stats.ranges_dropped = reader.ranges_dropped();
  stats.format = reader.format() == RawlogFormat::kObservationsOnly ? "observations-only"
                                                                    : "actions/sensory-frames";
  return out;
}

std::vector<Fingerprint> ExtractFromImageList(const std::string& csv, const Config& cfg,
                                              ExtractionStats& stats,
                                              const ProgressCallback& progress,
                                              std::vector<PlaceDescriptor>* descriptors) {
  const auto entries = ReadImageList(csv);
  const PlaceExtractor extractor(cfg.Extraction());
  std::vector<Fingerprint> out;
  stats.format = "images";
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const auto& e = entries[i];
    const std::string where = csv + ":" + std::to_string(e.line);
    cv::Mat image;
    try {
      image = LoadImageFile(e.path);
    } catch (const Error& err) {
      throw Error(where + ": " + err.what());
    }
    ++stats.inputs;
    const auto t0 = Clock::now();
    const Panorama panorama = MakePanorama(image, cfg.panorama, where + ": " + e.path);
    Fingerprint f = extractor.FromPanorama(panorama);
    stats.extract_seconds += Seconds(Clock::now() - t0);
    f.id = std::to_string(i);
    f.label = e.label;
    f.pose = e.pose;
    if (descriptors) {
      PlaceDescriptor d;
      d.id = f.id;
      d.label = f.label;
      DescribePanorama(panorama, d);
      descriptors->push_back(std::move(d));
    }
    Count(f, stats);
    out.push_back(std::move(f));
    if (progress) progress(static_cast<double>(i + 1) / entries.size(), out.size());
  }
  return out;
}

}  // namespace fp
