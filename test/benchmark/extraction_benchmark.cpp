// Times the extraction of one sensory frame (issue 4): two 180° laser scans (front and rear,
// 361 rays each) of a synthetic room with clutter, and one 1024×512 panorama (a real photo of
// ../shared/datasets/panoramas when present, else a synthetic one), fused into a fingerprint.
#include <benchmark/benchmark.h>
#include <mrpt/system/filesystem.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "fp/model/fingerprint_builder.h"
#include "fp/pipeline/config.h"
#include "fp/sensors/place_extractor.h"
#include "fp/test/synthetic_panoramas.h"
#include "fp/test/synthetic_scans.h"

namespace {

cv::Mat Panorama1024() {
  const std::string photo =
      std::string(FP_SHARED_DIR) + "/datasets/panoramas/ferndale_studio_01.jpg";
  return mrpt::system::fileExists(photo) ? fp::LoadImageFile(photo) : fp::test::StripedPanorama();
}

void BM_ExtractSensoryFrame(benchmark::State& state) {
  const fp::Config cfg;
  const fp::PlaceExtractor extractor(cfg.Extraction());
  const fp::FingerprintBuilder builder(cfg.fingerprint, cfg.uncertainty);
  fp::SensorFrame frame;
  frame.scans = {fp::test::PillarRoomScan(0.3, 0.0), fp::test::PillarRoomScan(-0.3, M_PI)};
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
  frame.scans = {fp::test::PillarRoomScan(0.3, 0.0), fp::test::PillarRoomScan(-0.3, M_PI)};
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

// The camera features without appearances (Arg(0): the default, the extractor as before), with
// them (Arg(1): [camera] appearance = true, each edge's profile down the band), with the lower
// band too (Arg(2): two bands) and with band layers too (Arg(3): apps/fp-extract/photos.ini's
// camera, PhotosProfile(): five layers of two bands), in the same run. The budget is 20 ms per
// 1024×512 photo on one core.
void BM_CameraAppearance1024(benchmark::State& state) {
  fp::Config cfg;
  cfg.camera.appearance = state.range(0) != 0;
  cfg.camera.lower_band = state.range(0) >= 2;
  if (state.range(0) == 3) cfg.camera = fp::PhotosProfile().camera;
  const fp::PlaceExtractor extractor(cfg.Extraction());
  const cv::Mat image = Panorama1024();
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        extractor.CameraFeatures(fp::MakePanorama(image, cfg.panorama, "bench")));
  }
  state.SetLabel(cfg.camera.band_layers > 1 ? "the photos' profile: band layers of two bands"
                 : cfg.camera.lower_band    ? "with appearances and the lower band"
                 : cfg.camera.appearance    ? "with appearances"
                                            : "default");
}
BENCHMARK(BM_CameraAppearance1024)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);

// The photos' profile (PhotosProfile(): five layers of two bands) on the photo enlarged to
// Arg(0) columns: real 360° cameras give 4096 to 8192, and the extractor works at
// `[camera] work_width` (512) whatever the size, so the time above 1024 is the shrink's.
void BM_CameraPhotosProfileByWidth(benchmark::State& state) {
  fp::Config cfg;
  cfg.camera = fp::PhotosProfile().camera;
  const fp::PlaceExtractor extractor(cfg.Extraction());
  const int width = static_cast<int>(state.range(0));
  cv::Mat image;
  cv::resize(Panorama1024(), image, cv::Size(width, width / 2), 0, 0, cv::INTER_CUBIC);
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        extractor.CameraFeatures(fp::MakePanorama(image, cfg.panorama, "bench")));
  }
}
BENCHMARK(BM_CameraPhotosProfileByWidth)
    ->Arg(1024)
    ->Arg(2048)
    ->Arg(4096)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
