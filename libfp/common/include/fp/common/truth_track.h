// The ground truth of each sensory frame of a rawlog, from a truth file of either format
// (truth_io.h), checked against the rawlog as it is read:
//  - ours (one line per frame): frame i's truth is line i, and its timestamp must be the
//    frame's (within 1 ms) — a truth file of another rawlog, or of a cut one, is an error, not
//    a silently shifted truth, and so is a file with more lines than the rawlog has frames;
//    unless the rawlog's own times are lost (its frames stamped alike, as carmen2rawlog writes
//    them: rawlog_io.h), when line i is frame i's truth unchecked;
//  - MRPT's trajectories: the pose at the frame's timestamp, the record stamped within 1 ms of
//    it or else interpolated between the two records around it (x, y linearly, phi along the
//    shorter arc) when they lie at most kMaxTruthGapS apart; room and place -1. A frame outside
//    the trajectory, or in a longer gap, is an error, and so are two poses at one timestamp and
//    a rawlog whose times are lost.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "fp/common/truth_io.h"

namespace fp {

/// Two frames this close in time (seconds) are stamped alike (the files print microseconds).
inline constexpr double kTruthTimestampToleranceS = 1e-3;
/// The widest gap (seconds) between two trajectory poses that a frame's pose is interpolated in.
inline constexpr double kMaxTruthGapS = 2.0;

class TruthTrack {
 public:
  /// Reads `path` (truth_io.h); throws fp::Error on a malformed file, or one without records.
  explicit TruthTrack(const std::string& path);

  /// The truth of frame `index` (0-based, rawlog order) stamped `timestamp`. Throws fp::Error
  /// naming the truth file and `rawlog` when the file has none for it. `times_lost`: the
  /// rawlog's frames are stamped alike, so that their stamps say nothing (see above).
  TruthRecord At(std::size_t index, double timestamp, const std::string& rawlog,
                 bool times_lost = false) const;
  /// After the whole rawlog, `frames` frames: throws fp::Error naming both files when a truth of
  /// ours has another number of lines (frames are checked one by one as they come, so a rawlog
  /// cut at its end, or a truth with lines to spare, would otherwise pass).
  void CheckFrames(std::size_t frames, const std::string& rawlog) const;

  TruthFormat format() const { return format_; }
  const std::vector<TruthRecord>& records() const { return records_; }

 private:
  std::string path_;
  TruthFormat format_ = TruthFormat::kPerFrame;
  std::vector<TruthRecord> records_;  ///< for a trajectory, sorted by timestamp
};

}  // namespace fp
