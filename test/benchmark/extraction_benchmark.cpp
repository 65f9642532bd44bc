// Times the extraction of one sensory frame (issue 4): two 180° laser scans (front and rear,
// 361 rays each) of a synthetic room with clutter, and one 1024×512 panorama (a real photo of
// ../shared/datasets/panoramas when present, else a synthetic one), fused into a fingerprint.
#include <benchmark/benchmark.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/system/filesystem.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "fp/model/fingerprint_builder.h"
#include "fp/pipeline/config.h"
#include "fp/sensors/place_extractor.h"

namespace {

using ScanPtr = std::shared_ptr<const mrpt::obs::CObservation2DRangeScan>;

// A 180° scan of a 8 m × 5 m room with a pillar, from a sensor at (sx, 0) facing syaw.
ScanPtr RoomScan(double sx, double syaw) {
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

cv::Mat Panorama1024() {
  const std::string photo =
      std::string(FP_SHARED_DIR) + "/datasets/panoramas/ferndale_studio_01.jpg";
  if (mrpt::system::fileExists(photo)) return fp::LoadImageFile(photo);
  cv::Mat img(512, 1024, CV_8UC3, cv::Scalar(140, 140, 140));
  for (int c = 0; c < 1024; c += 97) img.colRange(c, c + 20).setTo(cv::Scalar(60, 90, 200));
  return img;
}

void BM_ExtractSensoryFrame(benchmark::State& state) {
  const fp::Config cfg;
  const fp::PlaceExtractor extractor(cfg.Extraction());
  const fp::FingerprintBuilder builder(cfg.fingerprint, cfg.uncertainty);
  fp::SensorFrame frame;
  frame.scans = {RoomScan(0.3, 0.0), RoomScan(-0.3, M_PI)};
  const cv::Mat image = Panorama1024();
  for (auto _ : state) {
    auto features = extractor.LaserFeatures(frame);
    const auto camera = extractor.CameraFeatures(fp::MakePanorama(image, cfg.panorama, "bench"));
    features.insert(features.end(), camera.begin(), camera.end());
    benchmark::DoNotOptimize(builder.Build(features));
  }
}
BENCHMARK(BM_ExtractSensoryFrame)->Unit(benchmark::kMillisecond);

void BM_LaserTwoScans(benchmark::State& state) {
  const fp::Config cfg;
  const fp::PlaceExtractor extractor(cfg.Extraction());
  fp::SensorFrame frame;
  frame.scans = {RoomScan(0.3, 0.0), RoomScan(-0.3, M_PI)};
  for (auto _ : state) benchmark::DoNotOptimize(extractor.LaserFeatures(frame));
}
BENCHMARK(BM_LaserTwoScans)->Unit(benchmark::kMicrosecond);

void BM_CameraPanorama1024(benchmark::State& state) {
  const fp::Config cfg;
  const fp::PlaceExtractor extractor(cfg.Extraction());
  const cv::Mat image = Panorama1024();
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        extractor.CameraFeatures(fp::MakePanorama(image, cfg.panorama, "bench")));
  }
}
BENCHMARK(BM_CameraPanorama1024)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
