// What MRPT's carmen2rawlog (MRPT 2.x) gets wrong when it converts a CARMEN log, found in the
// rawlog it writes as that is read, undone where the rawlog still holds what is needed, and each
// said once in one line (the tools print these as warnings):
//  - the laser's field of view: a FLASER or RLASER message carries none, and CARMEN's lasers on
//    those messages span 180°; carmen2rawlog sets the aperture to 0.5° times the rays (90° for
//    the common 180-ray scan), which bends every scan into a quarter circle and the scan
//    matching with it. A scan labelled FLASER or RLASER (the message names carmen2rawlog keeps)
//    whose aperture is that guess, and not 180°, is read as 180°;
//  - the range: without a PARAM robot_front_laser_max (rear: robot_rear_laser_max) line the
//    log gives none, and carmen2rawlog sets 81 m, so that a log's "no echo" readings (50 m in
//    aces, 51 m in acapulco) read as walls 50 m off. Such a scan's readings from
//    kCarmenMaxRangeM on are made invalid, as fp-simulate --carmen makes them;
//  - time: carmen2rawlog stamps every observation with the moment of the conversion (it scales
//    the log's seconds by 1e-6 into microseconds, so they all round to 0). The times are lost:
//    frames are told apart by the order of the observations instead (rawlog_io.h: the reader
//    says so when it closes a frame by order while the next observation bears the same stamp),
//    and a truth file is matched to them line by line (ours: fp-simulate --carmen's truth of
//    the same log), not by time (a trajectory cannot be; truth_track.h).
// The odometry carmen2rawlog writes is each laser message's odom_x, odom_y, odom_theta; in the
// Radish "-corrected" logs these equal the SLAM-corrected pose, which no rawlog can tell.
#pragma once

#include <mrpt/obs/obs_frwds.h>

#include <memory>
#include <set>
#include <string>
#include <vector>

namespace fp {

/// The range from which a CARMEN laser reading that has no max range of its own is no echo
/// (m): fp-simulate's [carmen] max_range default, and the cut of carmen2rawlog's scans.
inline constexpr double kCarmenMaxRangeM = 40.0;

class ConvertedLogFaults {
 public:
  /// `path` names the rawlog in the warnings.
  explicit ConvertedLogFaults(std::string path);

  /// The scan to use for `scan`, read in rawlog order: itself, or a copy with the fault undone.
  std::shared_ptr<mrpt::obs::CObservation2DRangeScan> Repair(
      std::shared_ptr<mrpt::obs::CObservation2DRangeScan> scan);

  /// Notes that a frame was closed by the order of the observations while the next one bears
  /// the same stamp: the rawlog's times do not tell its frames apart.
  void FramesStampedAlike();
  bool times_lost() const { return times_lost_; }
  /// One line per fault found so far, "RAWLOG: what is wrong: what is done about it".
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  std::string path_;
  std::set<std::string> aperture_fixed_;  ///< labels whose aperture was set to 180°
  std::set<std::string> range_fixed_;     ///< labels whose max range was set to 40 m
  bool times_lost_ = false;
  std::vector<std::string> warnings_;
};

}  // namespace fp
