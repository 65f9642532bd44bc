#include "fp/sensors/scan_odometry.h"

#include <cmath>
#include <cstdint>
#include <unordered_set>

#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPosePDF.h>
#include <mrpt/slam/CICP.h>

namespace fp {

const OptionTable<ScanOdometryOptions>& ScanOdometryOptions::Table() {
  using O = ScanOdometryOptions;
  static const OptionTable<O> table{{
      BoolKey("enabled", &O::enabled),
      RealKey("max_correspondence_m", &O::max_correspondence_m, Above(0)),
      IntegerKey("max_iterations", &O::max_iterations, AtLeast(1)),
      RealKey("min_goodness", &O::min_goodness, Interval('[', 0, 1, ']')),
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
  mrpt::maps::CSimplePointsMap previous;
  bool has_previous = false;
};

ScanOdometry::ScanOdometry(const ScanOdometryOptions& options, const LaserOptions& laser)
    : options_(options), laser_(laser), icp_(std::make_unique<Icp>()) {
  options_.Validate();
  auto& o = icp_->icp.options;
  o.maxIterations = static_cast<unsigned>(options_.max_iterations);
  o.thresholdDist = options_.max_correspondence_m;
  o.skip_cov_calculation = true;
  // Every point takes part: consecutive scans are small, and decimation doubled the drift of
  // the replayed intel log.
  o.corresponding_points_decimation = 1;
}

ScanOdometry::~ScanOdometry() = default;

Pose2D ScanOdometry::Update(const SensorFrame& frame) {
  scan_ = frame.scans.empty() ? std::vector<LaserPoint>() : MergeScans(frame.scans, laser_);
  if (!frame.odometry) {
    // No motion is known: the frames may be unrelated places (a places-mode rawlog), so the
    // scans are not aligned either, and nothing places the earlier scans around this one.
    icp_->has_previous = false;
    past_.clear();
    return pose_;
  }
  Pose2D step;
  if (last_wheel_) {
    step = RelativePose(*last_wheel_, *frame.odometry);
  } else {
    pose_ = *frame.odometry;  // the estimate starts at the first wheel reading
  }
  last_wheel_ = frame.odometry;
  if (options_.enabled && !scan_.empty()) {
    mrpt::maps::CSimplePointsMap current;
    for (const LaserPoint& p : scan_) current.insertPoint(p.x, p.y, 0.0);
    if (icp_->has_previous) {
      mrpt::slam::CICP::TReturnInfo info;
      const auto pdf = icp_->icp.Align(&icp_->previous, &current,
                                       mrpt::poses::CPose2D(step.x, step.y, step.phi), info);
      if (info.goodness >= options_.min_goodness) {
        const mrpt::poses::CPose2D m = pdf->getMeanVal();
        step = Pose2D{m.x(), m.y(), m.phi()};
      } else {
        ++untrusted_;
      }
    }
    icp_->previous = std::move(current);
    icp_->has_previous = true;
  }
  // Disabled, the pose is the wheel reading itself (composing its steps would round).
  pose_ = options_.enabled ? ComposePose(pose_, step) : *frame.odometry;
  driven_ += std::hypot(step.x, step.y);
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
