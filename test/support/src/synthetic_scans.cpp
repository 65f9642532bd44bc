#include "fp/test/synthetic_scans.h"

#include <mrpt/poses/CPose3D.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fp::test {

double CastInRoom(const Room& room, double x, double y, double a) {
  const double dx = std::cos(a), dy = std::sin(a);
  double t = std::numeric_limits<double>::infinity();
  if (dx > 1e-12) t = std::min(t, (room.w - x) / dx);
  if (dx < -1e-12) t = std::min(t, -x / dx);
  if (dy > 1e-12) t = std::min(t, (room.h - y) / dy);
  if (dy < -1e-12) t = std::min(t, -y / dy);
  return t;
}

std::shared_ptr<const mrpt::obs::CObservation2DRangeScan> RoomScan(const Room& room, double sx,
                                                                   double sy, double syaw,
                                                                   std::size_t rays,
                                                                   double aperture,
                                                                   bool right_to_left) {
  auto scan = std::make_shared<mrpt::obs::CObservation2DRangeScan>();
  scan->aperture = static_cast<float>(aperture);
  scan->rightToLeft = right_to_left;
  scan->maxRange = 30.0f;
  scan->sensorPose = mrpt::poses::CPose3D(sx, sy, 0.2, syaw, 0, 0);
  scan->resizeScan(rays);
  const double gx = room.rx + sx * std::cos(room.rphi) - sy * std::sin(room.rphi);
  const double gy = room.ry + sx * std::sin(room.rphi) + sy * std::cos(room.rphi);
  const double step = aperture / static_cast<double>(rays - 1);
  for (std::size_t i = 0; i < rays; ++i) {
    double a = -0.5 * aperture + step * static_cast<double>(i);
    if (!right_to_left) a = -a;
    const double r = CastInRoom(room, gx, gy, room.rphi + syaw + a);
    scan->setScanRange(i, static_cast<float>(r));
    scan->setScanRangeValidity(i, true);
  }
  return scan;
}

mrpt::obs::CObservation2DRangeScan::Ptr FullTurnRoomScan(double w, double h, double rx, double ry) {
  auto scan = mrpt::obs::CObservation2DRangeScan::Create();
  const std::size_t rays = 720;
  const double step = 2 * M_PI / rays;
  scan->aperture = static_cast<float>(2 * M_PI - step);
  scan->resizeScan(rays);
  for (std::size_t i = 0; i < rays; ++i) {
    const double a = -0.5 * scan->aperture + step * static_cast<double>(i);
    const double dx = std::cos(a), dy = std::sin(a);
    double t = std::numeric_limits<double>::infinity();
    if (dx > 1e-12) t = std::min(t, (w - rx) / dx);
    if (dx < -1e-12) t = std::min(t, -rx / dx);
    if (dy > 1e-12) t = std::min(t, (h - ry) / dy);
    if (dy < -1e-12) t = std::min(t, -ry / dy);
    scan->setScanRange(i, static_cast<float>(t));
    scan->setScanRangeValidity(i, true);
  }
  return scan;
}

std::shared_ptr<const mrpt::obs::CObservation2DRangeScan> PillarRoomScan(double sx, double syaw) {
  auto scan = std::make_shared<mrpt::obs::CObservation2DRangeScan>();
  scan->aperture = static_cast<float>(M_PI);
  scan->sensorPose = mrpt::poses::CPose3D(sx, 0, 0.3, syaw, 0, 0);
  scan->resizeScan(361);
  const double rx = 3.0 + sx, ry = 2.0;
  for (std::size_t i = 0; i < 361; ++i) {
    const double a = syaw - M_PI / 2 + M_PI * static_cast<double>(i) / 360.0;
    const double dx = std::cos(a), dy = std::sin(a);
    double t = 1e9;
    if (dx > 1e-9) t = std::min(t, (8.0 - rx) / dx);
    if (dx < -1e-9) t = std::min(t, -rx / dx);
    if (dy > 1e-9) t = std::min(t, (5.0 - ry) / dy);
    if (dy < -1e-9) t = std::min(t, -ry / dy);
    // A round pillar of radius 0.3 at (5, 3).
    const double px = 5.0 - rx, py = 3.0 - ry, b = px * dx + py * dy;
    const double disc = b * b - (px * px + py * py - 0.09);
    if (disc > 0 && b - std::sqrt(disc) > 0) t = std::min(t, b - std::sqrt(disc));
    // Deterministic range noise of ±1 cm.
    t += 0.01 * std::sin(12.9898 * static_cast<double>(i));
    scan->setScanRange(i, static_cast<float>(t));
    scan->setScanRangeValidity(i, true);
  }
  return scan;
}

std::vector<Wall> PolygonWalls(const std::vector<std::pair<double, double>>& corners) {
  std::vector<Wall> walls;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const auto& [x0, y0] = corners[i];
    const auto& [x1, y1] = corners[(i + 1) % corners.size()];
    walls.push_back({x0, y0, x1, y1});
  }
  return walls;
}

double CastAmongWalls(const std::vector<Wall>& walls, double x, double y, double a) {
  const double dx = std::cos(a), dy = std::sin(a);
  double best = std::numeric_limits<double>::infinity();
  for (const Wall& w : walls) {
    // (x, y) + t·(dx, dy) = (x0, y0) + s·(ex, ey), t > 0, s in [0, 1].
    const double ex = w.x1 - w.x0, ey = w.y1 - w.y0;
    const double den = dx * ey - dy * ex;
    if (std::abs(den) < 1e-12) continue;  // parallel
    const double qx = w.x0 - x, qy = w.y0 - y;
    const double t = (qx * ey - qy * ex) / den;
    const double s = (qx * dy - qy * dx) / den;
    if (t > 1e-9 && s >= 0.0 && s <= 1.0) best = std::min(best, t);
  }
  return best;
}

std::shared_ptr<const mrpt::obs::CObservation2DRangeScan> WallsScan(const std::vector<Wall>& walls,
                                                                    const Pose2D& pose,
                                                                    std::size_t rays,
                                                                    double aperture) {
  auto scan = std::make_shared<mrpt::obs::CObservation2DRangeScan>();
  scan->aperture = static_cast<float>(aperture);
  scan->rightToLeft = true;
  scan->maxRange = 30.0f;
  scan->resizeScan(rays);
  const double stored = scan->aperture;
  const double step = stored / static_cast<double>(rays - 1);
  for (std::size_t i = 0; i < rays; ++i) {
    const double a = -0.5 * stored + step * static_cast<double>(i);
    const double r = CastAmongWalls(walls, pose.x, pose.y, pose.phi + a);
    const bool hit = r < scan->maxRange;
    scan->setScanRange(i, hit ? static_cast<float>(r) : scan->maxRange);
    scan->setScanRangeValidity(i, hit);
  }
  return scan;
}

}  // namespace fp::test
