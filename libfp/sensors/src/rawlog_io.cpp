#include "fp/sensors/rawlog_io.h"

#include <mrpt/img/CImage.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationImage.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt/system/filesystem.h>

#include <cmath>

#include "fp/common/allocation_cap.h"
#include "fp/common/error.h"
#include "fp/common/error_text.h"
#include "fp/common/input_file.h"
#include "fp/common/text_format.h"
#include "fp/sensors/gzip_stream.h"

namespace fp {

const OptionTable<RawlogOptions>& RawlogOptions::Table() {
  static const OptionTable<RawlogOptions> table{{
      RealKey("frame_window_s", &RawlogOptions::frame_window_s, AtLeast(0)),
      StringKey("laser_labels", &RawlogOptions::laser_labels),
      StringKey("camera_labels", &RawlogOptions::camera_labels),
  }};
  return table;
}

namespace {

// The labels of a comma-separated list, blanks around each trimmed; throws fp::Error naming
// `key` for an empty item ("a,,b").
std::set<std::string> LabelList(const std::string& list, const char* key) {
  std::set<std::string> out;
  if (list.find_first_not_of(" \t") == std::string::npos) return out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = list.find(',', start);
    std::string item = list.substr(start, comma == std::string::npos ? comma : comma - start);
    const std::size_t a = item.find_first_not_of(" \t");
    const std::size_t b = item.find_last_not_of(" \t");
    if (a == std::string::npos) {
      throw Error(std::string("[rawlog] ") + key + ": empty label in '" + list + "'");
    }
    out.insert(item.substr(a, b - a + 1));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

}  // namespace

void RawlogOptions::Validate() const {
  Table().Validate(*this);
  LabelList(laser_labels, "laser_labels");
  LabelList(camera_labels, "camera_labels");
}

namespace {

Pose2D ToPose(const mrpt::poses::CPose2D& p) {
  return Pose2D{p.x(), p.y(), p.phi()};
}

// Makes the ranges that cannot be true invalid (rawlog_io.h kMaxLaserRange); returns how many.
std::size_t DropAbsurdRanges(mrpt::obs::CObservation2DRangeScan& scan) {
  if (!(scan.maxRange > 0.0f && scan.maxRange <= kMaxLaserRange)) scan.maxRange = kMaxLaserRange;
  std::size_t dropped = 0;
  for (std::size_t i = 0; i < scan.getScanSize(); ++i) {
    const float r = scan.getScanRange(i);
    if (r >= 0.0f && r <= kMaxLaserRange) continue;
    // An invalid ray keeps a finite range too, as simulated and replayed scans do.
    scan.setScanRange(i, scan.maxRange);
    if (scan.getScanRangeValidity(i)) ++dropped;
    scan.setScanRangeValidity(i, false);
  }
  return dropped;
}

}  // namespace

RawlogReader::RawlogReader(const std::string& path, RawlogOptions options)
    : path_(path), options_(options), faults_(path) {
  options_.Validate();
  lasers_wanted_ = LabelList(options_.laser_labels, "laser_labels");
  cameras_wanted_ = LabelList(options_.camera_labels, "camera_labels");
  RequireRegularFile(path, "rawlog file");
  stream_ = std::make_unique<GzipInputStream>(path);
  file_size_ = stream_->getTotalBytesCount();
  if (file_size_ == 0) throw Error(path + ": rawlog file is empty");
  // External images live in "<folder>/<name>_Images" (docs/design.md "MRPT pitfalls").
  const std::string folder = mrpt::system::extractFileDirectory(path);
  const std::string images = (folder.empty() ? std::string(".") : folder) + "/" +
                             mrpt::system::extractFileName(path) + "_Images";
  mrpt::img::CImage::setImagesPathBase(images);
}

RawlogReader::~RawlogReader() = default;

double RawlogReader::Progress() const {
  if (!stream_ || file_size_ == 0) return 1.0;
  // In compressed bytes, as the file size is: the uncompressed position of a gzip rawlog would
  // pass 100 % early.
  return std::min(1.0, static_cast<double>(stream_->compressed_position()) / file_size_);
}

std::shared_ptr<mrpt::serialization::CSerializable> RawlogReader::ReadObject() {
  auto archive = mrpt::serialization::archiveFrom(*stream_);
  const std::string where = path_ + ": rawlog entry " + std::to_string(entry_) + ": ";
  const uint64_t start = stream_->getPosition();
  // A gzip stream cut short or corrupt stops the stream (MRPT then sees an end of file): that is
  // the error to report, whatever MRPT made of the bytes before it.
  const auto stream_failure = [&]() {
    if (!stream_->failure().empty()) throw Error(path_ + ": " + stream_->failure());
  };
  try {
    std::shared_ptr<mrpt::serialization::CSerializable> obj;
    {
      const AllocationCap cap(kMaxRawlogAllocation);
      obj = archive.ReadObject();
    }
    stream_failure();
    ++entry_;
    if (!obj) throw Error(where + "null object in the rawlog");
    return obj;
  } catch (const Error&) {
    throw;
  } catch (const mrpt::serialization::CExceptionEOF&) {
    stream_failure();
    if (stream_->getPosition() == start) return nullptr;
    throw Error(where + "file is truncated (end of file inside an object)");
  } catch (const AllocationCapExceeded& e) {
    stream_failure();
    throw Error(where + "corrupt data (an object " + e.what() + ")");
  } catch (const std::bad_alloc&) {
    stream_failure();
    throw Error(where + "corrupt data (an object claims more memory than there is)");
  } catch (const std::exception& e) {
    stream_failure();
    if (stream_->getPosition() == start) return nullptr;
    throw Error(where + "corrupt data (not an MRPT rawlog?): " + OneLineMessage(e.what(), 200));
  }
}

void RawlogReader::AddObservation(SensorFrame& frame,
                                  const std::shared_ptr<mrpt::obs::CObservation>& obs) {
  // A sensor not selected is skipped as if the log did not have it.
  const auto selected = [&](const std::set<std::string>& wanted, std::set<std::string>& seen) {
    seen.insert(obs->sensorLabel);
    return wanted.empty() || wanted.count(obs->sensorLabel) > 0;
  };
  if (dynamic_cast<const mrpt::obs::CObservation2DRangeScan*>(obs.get()) &&
      !selected(lasers_wanted_, lasers_seen_)) {
    return;
  }
  if (dynamic_cast<const mrpt::obs::CObservationImage*>(obs.get()) &&
      !selected(cameras_wanted_, cameras_seen_)) {
    return;
  }
  if (frame.scans.empty() && frame.images.empty() && frame.timestamp == 0.0) {
    frame.timestamp = mrpt::Clock::toDouble(obs->timestamp);
  }
  if (auto scan = std::dynamic_pointer_cast<mrpt::obs::CObservation2DRangeScan>(obs)) {
    const mrpt::poses::CPose3D& at = scan->sensorPose;
    const bool on_robot = std::abs(at.x()) <= kMaxSensorOffset &&
                          std::abs(at.y()) <= kMaxSensorOffset &&
                          std::abs(at.z()) <= kMaxSensorOffset && std::isfinite(at.yaw()) &&
                          std::isfinite(at.pitch()) && std::isfinite(at.roll());
    if (!on_robot) {
      throw Error(path_ + ": rawlog entry " + std::to_string(entry_ - 1) + ": 2D scan '" +
                  scan->sensorLabel + "' has its sensor at " +
                  Printf("(%g, %g, %g)", at.x(), at.y(), at.z()) +
                  " on the robot: more than 100 m off or not finite (corrupt data?)");
    }
    // The converter's faults undone first: its max range is a default that marks no echo.
    scan = faults_.Repair(scan);
    ranges_dropped_ += DropAbsurdRanges(*scan);
    frame.scans.push_back(scan);
  } else if (auto image = std::dynamic_pointer_cast<mrpt::obs::CObservationImage>(obs)) {
    frame.images.push_back(image);
  } else if (auto odo = std::dynamic_pointer_cast<mrpt::obs::CObservationOdometry>(obs)) {
    odometry_ = ToPose(odo->odometry);
    frame.odometry = odometry_;
  }
}

bool RawlogReader::Next(SensorFrame& frame) {
  frame = SensorFrame();
  frame.index = next_index_;
  bool have_observation = false;
  const auto close_frame = [&]() {
    ++next_index_;
    frames_with_scans_ += frame.scans.empty() ? 0 : 1;
    frames_with_images_ += frame.images.empty() ? 0 : 1;
    if (!frame.odometry) frame.odometry = odometry_;
    return true;
  };

  // An observations-only log: the observation read ahead starts this frame.
  if (pending_) {
    AddObservation(frame, pending_);
    pending_.reset();
    have_observation = true;
  }
  while (true) {
    auto obj = ReadObject();
    if (!obj) return have_observation ? close_frame() : false;

    if (auto actions = std::dynamic_pointer_cast<mrpt::obs::CActionCollection>(obj)) {
      format_ = RawlogFormat::kActionsSensoryFrames;
      if (auto move = actions->getBestMovementEstimation()) {
        const mrpt::poses::CPose2D delta = move->poseChange->getMeanVal();
        const mrpt::poses::CPose2D before =
            odometry_ ? mrpt::poses::CPose2D(odometry_->x, odometry_->y, odometry_->phi)
                      : mrpt::poses::CPose2D();
        odometry_ = ToPose(before + delta);
      }
      continue;
    }
    if (auto sf = std::dynamic_pointer_cast<mrpt::obs::CSensoryFrame>(obj)) {
      format_ = RawlogFormat::kActionsSensoryFrames;
      for (const auto& obs : *sf) {
        if (obs) AddObservation(frame, obs);
      }
      return close_frame();
    }
    if (auto obs = std::dynamic_pointer_cast<mrpt::obs::CObservation>(obj)) {
      format_ = RawlogFormat::kObservationsOnly;
      if (!have_observation) {
        AddObservation(frame, obs);
        have_observation = true;
        continue;
      }
      const double t = mrpt::Clock::toDouble(obs->timestamp);
      bool same_sensor_again = false;
      if (auto scan = std::dynamic_pointer_cast<mrpt::obs::CObservation2DRangeScan>(obs)) {
        for (const auto& s : frame.scans) {
          if (s->sensorLabel == scan->sensorLabel) same_sensor_again = true;
        }
      }
      // A second odometry reading after the frame's scans or images is the pose of the next
      // frame's (rawlog_io.h): the last one before a scan is its pose.
      const bool next_pose = frame.odometry && (!frame.scans.empty() || !frame.images.empty()) &&
                             dynamic_cast<const mrpt::obs::CObservationOdometry*>(obs.get());
      if (std::abs(t - frame.timestamp) > options_.frame_window_s || same_sensor_again ||
          next_pose) {
        if (t == frame.timestamp) faults_.FramesStampedAlike();
        pending_ = obs;
        return close_frame();
      }
      AddObservation(frame, obs);
      continue;
    }
    throw Error(path_ + ": rawlog entry " + std::to_string(entry_ - 1) + ": unexpected object " +
                obj->GetRuntimeClass()->className + " (not rawlog content)");
  }
}

void RawlogReader::CheckSelectedLabelsSeen() const {
  const auto check = [&](const std::set<std::string>& wanted, const std::set<std::string>& seen,
                         const char* key, const char* what) {
    for (const std::string& label : wanted) {
      if (seen.count(label)) continue;
      std::string have;
      for (const std::string& l : seen) have += (have.empty() ? "" : ", ") + ("'" + l + "'");
      throw Error(path_ + ": [rawlog] " + key + " names '" + label + "', but the rawlog has no " +
                  what + " labelled so (" + (have.empty() ? "it has none" : "its labels: " + have) +
                  ")");
    }
  };
  check(lasers_wanted_, lasers_seen_, "laser_labels", "2D laser scan");
  check(cameras_wanted_, cameras_seen_, "camera_labels", "camera image");
}

void RawlogReader::CheckSensorsSeen() const {
  if (frames_with_scans_ > 0 || frames_with_images_ > 0) return;
  throw Error(path_ + ": none of its " + std::to_string(next_index_) +
              " frames has a 2D laser scan (CObservation2DRangeScan) or a camera image "
              "(CObservationImage): nothing to describe places with");
}

std::vector<SensorFrame> ReadRawlog(const std::string& path, const RawlogOptions& options) {
  RawlogReader reader(path, options);
  std::vector<SensorFrame> frames;
  SensorFrame frame;
  while (reader.Next(frame)) frames.push_back(frame);
  return frames;
}

}  // namespace fp
