// Reading MRPT rawlogs as a sequence of sensory frames, one per place the robot perceived
// (paper §2: a fingerprint is built from everything the robot's sensors see at one place).
// Both rawlog formats are read as a stream, so long logs need no memory for the whole file:
//  - actions/sensory-frames: each CSensoryFrame is one frame; the CActionCollection before it
//    carries the odometry increment, accumulated into the frame's odometry pose;
//  - observations-only: consecutive observations whose timestamps lie within
//    `frame_window_s` of the frame's first observation form one frame (a second scan from the
//    same sensor label starts a new frame); CObservationOdometry sets the odometry pose. An
//    odometry reading that comes after the frame's scans or images, when the frame has had one
//    already, starts the next frame: each is the pose of the scans that follow it (where the
//    times cannot tell, as in carmen2rawlog's rawlogs, the order does).
// The faults of carmen2rawlog's rawlogs are undone as they are read (converted_log_faults.h).
// Externally stored images are looked up in "<folder>/<rawlog name>_Images" (docs/design.md "MRPT
// pitfalls": CRawlog::detectImagesDirectory() gets that path wrong).
#pragma once

#include <mrpt/obs/obs_frwds.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "fp/common/option_table.h"
#include "fp/model/fingerprint.h"
#include "fp/sensors/converted_log_faults.h"

namespace mrpt::serialization {
class CSerializable;
}

namespace fp {

class GzipInputStream;

/// The largest one allocation that reading one rawlog object may make (an AllocationCap around
/// MRPT's deserialisation): a length read from corrupt bytes would otherwise allocate up to
/// 4 GiB for a string and more for a vector before the read notices the data is short. The
/// largest valid object expected, an 8192x8192 colour image, takes 192 MiB.
inline constexpr std::size_t kMaxRawlogAllocation = std::size_t{256} << 20;

/// The farthest laser range believed (m): a range beyond it, or not finite, is made invalid as
/// it is read (a corrupt or hostile log; MRPT's ICP crashes on ranges near 1e25, whose squares
/// overflow a float), and a scan's maxRange beyond it is lowered to it. 2D laser scanners reach
/// a few hundred metres at most.
inline constexpr float kMaxLaserRange = 1000.0f;

/// The farthest a scan's sensor may sit from the robot's origin (m): a sensorPose farther, or
/// not finite, is corrupt data (a laser offset of 1e300 puts every point there, and MRPT's ICP
/// crashes on them), refused as it is read.
inline constexpr double kMaxSensorOffset = 100.0;

/// INI section [rawlog].
struct RawlogOptions : public TableOptions<RawlogOptions> {
  static constexpr const char* kSection = "rawlog";
  /// Observations-only logs: observations within this many seconds of a frame's first
  /// observation belong to that frame (key frame_window_s).
  double frame_window_s = 0.1;
  /// Which sensors to read, by the sensorLabel of their observations: comma-separated lists
  /// of labels (blanks around a label ignored); empty = every 2D laser scanner / every camera.
  /// The others' observations are skipped as if absent (keys laser_labels, camera_labels).
  std::string laser_labels;
  std::string camera_labels;

  /// Throws fp::Error naming the key of an invalid value.
  void Validate() const;
  /// Its INI keys, which TableOptions loads strictly and saves exactly.
  static const OptionTable<RawlogOptions>& Table();
};

/// What the sensors saw at one place: the laser scans and camera images of one frame.
struct SensorFrame {
  /// 0-based index of the frame in the rawlog.
  std::size_t index = 0;
  /// Timestamp of the frame's first observation (seconds, mrpt::Clock::toDouble); 0 if none.
  double timestamp = 0.0;
  std::vector<std::shared_ptr<const mrpt::obs::CObservation2DRangeScan>> scans;
  std::vector<std::shared_ptr<const mrpt::obs::CObservationImage>> images;
  /// Odometry pose at the frame (accumulated increments, or the last CObservationOdometry),
  /// when the log has odometry.
  std::optional<Pose2D> odometry;
};

enum class RawlogFormat { kUnknown, kActionsSensoryFrames, kObservationsOnly };

/// Streams the frames of a rawlog (plain or gzip-compressed).
class RawlogReader {
 public:
  /// Opens `path`; throws fp::Error naming it when it is missing or cannot be opened.
  RawlogReader(const std::string& path, RawlogOptions options = RawlogOptions());
  ~RawlogReader();
  RawlogReader(const RawlogReader&) = delete;
  RawlogReader& operator=(const RawlogReader&) = delete;

  /// The next frame into `frame`; false at the end of the log. Throws fp::Error
  /// "PATH: rawlog entry N: reason" on a truncated or corrupt file, an object that is not
  /// rawlog content or a scan whose sensor pose is not on the robot (kMaxSensorOffset). Frames
  /// without any scan or image are still returned (callers skip them).
  bool Next(SensorFrame& frame);

  /// The format, known after the first Next() (kUnknown before, and for an empty log).
  RawlogFormat format() const { return format_; }
  /// Fraction of the file consumed so far, in [0, 1] (for progress reports).
  double Progress() const;
  const std::string& path() const { return path_; }
  /// The sensor labels of the 2D scans / camera images read so far (selected or not).
  const std::set<std::string>& laser_labels_seen() const { return lasers_seen_; }
  const std::set<std::string>& camera_labels_seen() const { return cameras_seen_; }
  /// After the whole log: throws fp::Error naming the rawlog, the key and the labels it has
  /// when a label of laser_labels or camera_labels never appeared (a typo would otherwise
  /// read as a robot without that sensor).
  void CheckSelectedLabelsSeen() const;
  /// What was found wrong with the rawlog so far and undone or worked round, one line each
  /// (converted_log_faults.h), for the tools to print as warnings.
  const std::vector<std::string>& warnings() const { return faults_.warnings(); }
  /// True when the rawlog's times do not tell its frames apart (converted_log_faults.h).
  bool times_lost() const { return faults_.times_lost(); }
  /// After the whole log: throws fp::Error naming the rawlog when none of its frames had a 2D
  /// laser scan or a camera image (an empty log, or one of other sensors only: nothing
  /// describes a place, and an empty result would look like a run).
  void CheckSensorsSeen() const;
  /// Frames returned so far, and of them those with a scan / with an image.
  std::size_t frames() const { return next_index_; }
  std::size_t frames_with_scans() const { return frames_with_scans_; }
  std::size_t frames_with_images() const { return frames_with_images_; }
  /// Laser ranges read so far that were marked valid but were not finite, negative or beyond
  /// kMaxLaserRange, made invalid.
  std::size_t ranges_dropped() const { return ranges_dropped_; }

 private:
  /// Reads one object; nullptr at a clean end of file.
  std::shared_ptr<mrpt::serialization::CSerializable> ReadObject();
  void AddObservation(SensorFrame& frame, const std::shared_ptr<mrpt::obs::CObservation>& obs);

  std::string path_;
  RawlogOptions options_;
  std::unique_ptr<GzipInputStream> stream_;
  std::uint64_t file_size_ = 0;
  std::size_t entry_ = 0;
  std::size_t next_index_ = 0;
  std::size_t frames_with_scans_ = 0, frames_with_images_ = 0, ranges_dropped_ = 0;
  RawlogFormat format_ = RawlogFormat::kUnknown;
  std::optional<Pose2D> odometry_;
  std::set<std::string> lasers_wanted_, cameras_wanted_;  ///< empty: all
  std::set<std::string> lasers_seen_, cameras_seen_;
  /// Observations-only logs: the observation read ahead that starts the next frame.
  std::shared_ptr<mrpt::obs::CObservation> pending_;
  ConvertedLogFaults faults_;
};

/// Reads every frame of a rawlog (convenience for tests and small logs).
std::vector<SensorFrame> ReadRawlog(const std::string& path,
                                    const RawlogOptions& options = RawlogOptions());

}  // namespace fp
