#include "fp/common/truth_track.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fp/common/error.h"

namespace fp {
namespace {

std::string Seconds(double t) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6f", t);
  return buf;
}

}  // namespace

TruthTrack::TruthTrack(const std::string& path) : path_(path) {
  records_ = ReadTruthFile(path, &format_);
  if (records_.empty()) throw Error(path + ": truth file without any record");
  if (format_ == TruthFormat::kTrajectory) {
    std::stable_sort(
        records_.begin(), records_.end(),
        [](const TruthRecord& a, const TruthRecord& b) { return a.timestamp < b.timestamp; });
    // Two poses at one timestamp: which one the robot had is not known.
    for (std::size_t i = 1; i < records_.size(); ++i) {
      const TruthRecord& a = records_[i - 1];
      const TruthRecord& b = records_[i];
      if (a.timestamp == b.timestamp &&
          (a.pose.x != b.pose.x || a.pose.y != b.pose.y || a.pose.phi != b.pose.phi)) {
        throw Error(path + ": two different poses at timestamp " + Seconds(a.timestamp) +
                    " (a trajectory has one pose per time)");
      }
    }
  }
}

void TruthTrack::CheckFrames(std::size_t frames, const std::string& rawlog) const {
  if (format_ != TruthFormat::kPerFrame || records_.size() == frames) return;
  throw Error(path_ + ": " + std::to_string(records_.size()) + " lines, but " + rawlog + " has " +
              std::to_string(frames) +
              " frames (one line per frame: a truth file of another or a cut rawlog?)");
}

TruthRecord TruthTrack::At(std::size_t index, double timestamp, const std::string& rawlog,
                           bool times_lost) const {
  if (times_lost && format_ == TruthFormat::kTrajectory) {
    throw Error(path_ + ": a trajectory is matched to frames by time, but the frames of " + rawlog +
                " are stamped alike (carmen2rawlog loses a CARMEN log's times): give a truth "
                "with one line per frame (ours, README \"Ground-truth files\")");
  }
  if (format_ == TruthFormat::kPerFrame) {
    if (index >= records_.size()) {
      throw Error(path_ + ": " + std::to_string(records_.size()) + " lines, but " + rawlog +
                  " has a frame " + std::to_string(index + 1));
    }
    const TruthRecord& r = records_[index];
    if (!times_lost && std::abs(r.timestamp - timestamp) > kTruthTimestampToleranceS) {
      throw Error(path_ + ": line for frame " + std::to_string(index + 1) + " is stamped " +
                  Seconds(r.timestamp) + " but that frame of " + rawlog + " is stamped " +
                  Seconds(timestamp) + " (a truth file of another or a cut rawlog?)");
    }
    return r;
  }
  // A trajectory: the first record not before the frame, and the one before it.
  const auto after =
      std::lower_bound(records_.begin(), records_.end(), timestamp - kTruthTimestampToleranceS,
                       [](const TruthRecord& r, double t) { return r.timestamp < t; });
  if (after != records_.end() &&
      std::abs(after->timestamp - timestamp) <= kTruthTimestampToleranceS) {
    return *after;
  }
  const std::string where = path_ + ": no pose for frame " + std::to_string(index + 1) + " of " +
                            rawlog + " (stamped " + Seconds(timestamp) + "): ";
  if (after == records_.begin() || after == records_.end()) {
    throw Error(where + "the trajectory spans " + Seconds(records_.front().timestamp) + " to " +
                Seconds(records_.back().timestamp));
  }
  const TruthRecord& a = *(after - 1);
  const TruthRecord& b = *after;
  if (b.timestamp - a.timestamp > kMaxTruthGapS) {
    throw Error(where + "it falls in a gap of " + Seconds(b.timestamp - a.timestamp) +
                " s between two poses");
  }
  const double w = (timestamp - a.timestamp) / (b.timestamp - a.timestamp);
  TruthRecord r;
  r.timestamp = timestamp;
  r.pose.x = a.pose.x + w * (b.pose.x - a.pose.x);
  r.pose.y = a.pose.y + w * (b.pose.y - a.pose.y);
  r.pose.phi = std::remainder(a.pose.phi + w * std::remainder(b.pose.phi - a.pose.phi, 2.0 * M_PI),
                              2.0 * M_PI);
  return r;
}

}  // namespace fp
