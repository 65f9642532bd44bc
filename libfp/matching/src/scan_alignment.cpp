#include "fp/matching/scan_alignment.h"

#include <cmath>

#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPosePDF.h>
#include <mrpt/slam/CICP.h>

namespace fp {

struct PreparedScan::Points {
  mrpt::maps::CSimplePointsMap map;
};

PreparedScan::PreparedScan(const PlaceScan& scan) {
  empty_ = scan.empty();
  // No point map for an empty scan: an MRPT point map weighs ~0.7 KB even empty, and a map's nodes
  // without lasers would each carry one.
  if (empty_) return;
  points_ = std::make_unique<Points>();
  points_->map.reserve(scan.size());
  for (const ScanPoint& p : scan)
    points_->map.insertPoint(static_cast<float>(p.x), static_cast<float>(p.y), 0.0f);
}

PreparedScan::~PreparedScan() = default;

struct ScanAligner::Icp {
  mutable mrpt::slam::CICP icp;
};

ScanAligner::ScanAligner(ScanAlignmentOptions options)
    : options_(options), icp_(std::make_unique<Icp>()) {
  auto& o = icp_->icp.options;
  o.maxIterations = static_cast<unsigned>(options_.max_iterations);
  o.thresholdDist = options_.max_correspondence_m;
  o.skip_cov_calculation = true;
  o.corresponding_points_decimation = 1;
}

ScanAligner::~ScanAligner() = default;

ScanAlignment ScanAligner::Align(const PreparedScan& reference, const PreparedScan& query,
                                 const Pose2D& guess) const {
  ScanAlignment out;
  out.pose = guess;
  if (reference.empty() || query.empty()) return out;
  const auto& ref = reference.points_->map;
  const auto& q = query.points_->map;
  mrpt::slam::CICP::TReturnInfo info;
  const auto pdf =
      icp_->icp.Align(&ref, &q, mrpt::poses::CPose2D(guess.x, guess.y, guess.phi), info);
  const mrpt::poses::CPose2D m = pdf->getMeanVal();
  out.pose = Pose2D{m.x(), m.y(), m.phi()};
  // ICP's own goodness is counted at its last (smallest) threshold over a decimated set; the
  // overlap here is one fixed, documented measure.
  const double c = std::cos(m.phi()), s = std::sin(m.phi());
  const float r2 = static_cast<float>(options_.inlier_distance_m * options_.inlier_distance_m);
  int inliers = 0, counted = 0;
  for (std::size_t i = 0; i < q.size(); i += static_cast<std::size_t>(options_.overlap_stride)) {
    float x, y;
    q.getPoint(i, x, y);
    const double gx = m.x() + c * x - s * y, gy = m.y() + s * x + c * y;
    float cx, cy, d2;
    ref.kdTreeClosestPoint2D(static_cast<float>(gx), static_cast<float>(gy), cx, cy, d2);
    ++counted;
    if (d2 <= r2) ++inliers;
  }
  out.overlap = counted ? static_cast<double>(inliers) / counted : 0.0;
  return out;
}

}  // namespace fp
