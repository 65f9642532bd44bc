#include "fp/sensors/scan_odometry.h"

#include <cmath>
#include <cstdint>
#include <unordered_set>

#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPosePDF.h>
#include <mrpt/slam/CICP.h>

namespace fp {
namespace {

// How far (m) the scans must have moved the robot from where it started, the wheels still, to
// tell wheels that know no motion from a robot standing still (whose alignments only jitter).
constexpr double kStillWheelsDistanceM = 1.0;
// Without wheels, the seeds of a scan's alignment: its guess and standing still, each turned by
// up to kStillWheelsTurns steps of kStillWheelsTurnRad either way (ICP turns a scan by little
// more than one step on its own).
constexpr int kStillWheelsTurns = 4;
constexpr double kStillWheelsTurnRad = 15.0 * M_PI / 180.0;
// A fit matching this share of the points needs no other seed.
constexpr double kStillWheelsGoodFit = 0.9;

}  // namespace

const OptionTable<ScanOdometryOptions>& ScanOdometryOptions::Table() {
  using O = ScanOdometryOptions;
  static const OptionTable<O> table{{
      BoolKey("enabled", &O::enabled),
      RealKey("max_correspondence_m", &O::max_correspondence_m, Above(0)),
      IntegerKey("max_iterations", &O::max_iterations, AtLeast(1)),
      RealKey("min_goodness", &O::min_goodness, Interval('[', 0, 1, ']')),
      RealKey("keyframe_distance_m", &O::keyframe_distance_m, AtLeast(0)),
      RealKey("keyframe_angle_deg", &O::keyframe_angle_deg, Interval('[', 0, 180, ']')),
      RealKey("surroundings_m", &O::surroundings_m, AtLeast(0)),
      RealKey("surroundings_cell_m", &O::surroundings_cell_m, Above(0)),
  }};
  return table;
}

void ScanOdometryOptions::Validate() const {
  Table().Validate(*this);
}

struct ScanOdometry::Icp {
  mrpt::slam::CICP icp;
  mrpt::maps::CSimplePointsMap keyframe;  ///< the scan later ones are aligned with
  Pose2D keyframe_pose;                   ///< the refined pose it was taken at
  bool has_keyframe = false;
  bool keyframe_is_last_frame = false;  ///< taken at the frame before this one
};

ScanOdometry::ScanOdometry(const ScanOdometryOptions& options, const LaserOptions& laser)
    : options_(options), laser_(laser), icp_(std::make_unique<Icp>()) {
  options_.Validate();
  auto& o = icp_->icp.options;
  o.maxIterations = static_cast<unsigned>(options_.max_iterations);
  o.thresholdDist = options_.max_correspondence_m;
  o.skip_cov_calculation = true;
  // Every point takes part: consecutive scans are small, and decimating them makes the refined
  // odometry drift more (docs/results.md "Scan odometry").
  o.corresponding_points_decimation = 1;
}

ScanOdometry::~ScanOdometry() = default;

Pose2D ScanOdometry::Update(const SensorFrame& frame) {
  scan_ = frame.scans.empty() ? std::vector<LaserPoint>() : MergeScans(frame.scans, laser_);
  if (!frame.odometry) {
    // No motion is known: the frames may be unrelated places (a places-mode rawlog), so the
    // scans are not aligned either, and nothing places the earlier scans around this one.
    icp_->has_keyframe = false;
    past_.clear();
    return pose_;
  }
  Pose2D step;
  if (last_wheel_) {
    step = RelativePose(*last_wheel_, *frame.odometry);
    if (!(*last_wheel_ == *frame.odometry)) wheels_moved_ = true;
    // Wheels that have never moved know no motion: the last alignment's is the better guess.
    if (!wheels_moved_ && options_.enabled) step = last_motion_;
  } else {
    pose_ = *frame.odometry;  // the estimate starts at the first wheel reading
    start_ = pose_;
  }
  last_wheel_ = frame.odometry;
  // Disabled, the pose is the wheel reading itself (composing its steps would round).
  Pose2D next = options_.enabled ? ComposePose(pose_, step) : *frame.odometry;
  Pose2D moved = step;  // from the last frame's pose to `next`
  const bool was_keyframe = icp_->keyframe_is_last_frame;
  icp_->keyframe_is_last_frame = false;
  if (options_.enabled && !scan_.empty()) {
    mrpt::maps::CSimplePointsMap current;
    for (const LaserPoint& p : scan_) current.insertPoint(p.x, p.y, 0.0);
    bool trusted = false;
    if (icp_->has_keyframe) {
      // The wheels' guess of this frame in the keyframe's frame (the step itself when the
      // keyframe is the frame before: frame to frame exactly as without keyframes).
      const Pose2D guess = was_keyframe ? step : RelativePose(icp_->keyframe_pose, next);
      mrpt::slam::CICP::TReturnInfo info;
      auto pdf = icp_->icp.Align(&icp_->keyframe, &current,
                                 mrpt::poses::CPose2D(guess.x, guess.y, guess.phi), info);
      if (!wheels_moved_ && info.goodness < kStillWheelsGoodFit) {
        // No wheels to seed it: ICP finds only a motion near its guess, so unless that fits
        // well the turns around the last motion and around standing still are tried too, and
        // the best fit kept.
        for (const Pose2D& around : {guess, Pose2D{}}) {
          for (int k = -kStillWheelsTurns; k <= kStillWheelsTurns; ++k) {
            if (k == 0 && around == guess) continue;
            const Pose2D seed{around.x, around.y, around.phi + k * kStillWheelsTurnRad};
            mrpt::slam::CICP::TReturnInfo other;
            auto fit = icp_->icp.Align(&icp_->keyframe, &current,
                                       mrpt::poses::CPose2D(seed.x, seed.y, seed.phi), other);
            if (other.goodness > info.goodness) {
              info = other;
              pdf = fit;
            }
          }
        }
      }
      trusted = info.goodness >= options_.min_goodness;
      if (trusted) {
        const mrpt::poses::CPose2D m = pdf->getMeanVal();
        const Pose2D aligned{m.x(), m.y(), m.phi()};
        next =
            was_keyframe ? ComposePose(pose_, aligned) : ComposePose(icp_->keyframe_pose, aligned);
        moved = was_keyframe ? aligned : RelativePose(pose_, next);
      } else {
        ++untrusted_;  // the wheels' guess stays, and this scan is the next keyframe
      }
    }
    const Pose2D from_keyframe = RelativePose(icp_->keyframe_pose, next);
    if (!trusted || std::hypot(from_keyframe.x, from_keyframe.y) >= options_.keyframe_distance_m ||
        std::abs(from_keyframe.phi) >= options_.keyframe_angle_deg * M_PI / 180.0) {
      icp_->keyframe = std::move(current);
      icp_->keyframe_pose = next;
      icp_->has_keyframe = true;
      icp_->keyframe_is_last_frame = true;
    }
  }
  pose_ = next;
  driven_ += std::hypot(moved.x, moved.y);
  if (!wheels_moved_) {
    last_motion_ = moved;
    const Pose2D from_start = RelativePose(start_, pose_);
    if (std::hypot(from_start.x, from_start.y) >= kStillWheelsDistanceM) wheels_still_ = true;
  } else {
    wheels_still_ = false;
  }
  if (!scan_.empty()) past_.push_back({pose_, driven_, scan_});
  while (!past_.empty() && driven_ - past_.front().driven > options_.surroundings_m) {
    past_.pop_front();
  }
  return pose_;
}

PlaceScan ScanOdometry::Surroundings() const {
  // One point per grid cell: the scans overlap, and ICP's cost grows with the points.
  const double cell = options_.surroundings_cell_m;
  std::unordered_set<std::uint64_t> taken;
  PlaceScan out;
  for (const PastScan& past : past_) {
    const Pose2D to_here = RelativePose(pose_, past.pose);
    const double c = std::cos(to_here.phi), s = std::sin(to_here.phi);
    for (const LaserPoint& p : past.points) {
      const ScanPoint q{to_here.x + c * p.x - s * p.y, to_here.y + s * p.x + c * p.y};
      // The two cell indices packed into one key, as unsigned (shifting a negative is undefined).
      const auto ix = static_cast<std::uint32_t>(static_cast<std::int32_t>(std::floor(q.x / cell)));
      const auto iy = static_cast<std::uint32_t>(static_cast<std::int32_t>(std::floor(q.y / cell)));
      const std::uint64_t key = (static_cast<std::uint64_t>(ix) << 32) | iy;
      if (!taken.insert(key).second) continue;
      out.push_back(q);
    }
  }
  return out;
}

}  // namespace fp
