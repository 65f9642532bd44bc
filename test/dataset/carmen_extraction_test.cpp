// Extraction on the real CARMEN logs of ../shared/datasets/carmen, replayed as rawlogs by
// fp-simulate's library (real scans; the SLAM-corrected poses as the ground truth): fingerprints
// are non-empty and laser corners are found again between consecutive frames at low speed,
// predicted with the true pose increments (the logs have no raw odometry).
#include <gtest/gtest.h>
#include <mrpt/system/filesystem.h>

#include <cstdio>

#include "fp/common/truth_io.h"
#include "fp/pipeline/config.h"
#include "fp/sensors/place_extractor.h"
#include "fp/sensors/rawlog_io.h"
#include "fp/simulation/simulation.h"
#include "fp/test/refound_rate.h"
#include "fp/test/temp_paths.h"

namespace fp {
namespace {

struct Figures {
  std::size_t frames = 0, non_empty = 0;
  test::RefoundFigure corners, ends;
};

Figures Replay(const std::string& name) {
  const std::string log = std::string(FP_SHARED_DIR) + "/datasets/carmen/" + name + ".log.gz";
  const std::string rawlog = test::TempPath(name + "_replay.rawlog");
  const std::string truth = test::TempPath(name + "_replay.truth");
  ReplayCarmen(log, rawlog, truth, 1, SimulatorConfig());
  const auto frames = ReadRawlog(rawlog);
  const auto records = ReadTruthFile(truth);
  const Config cfg;
  const PlaceExtractor extractor(cfg.Extraction());
  Figures f;
  std::vector<std::vector<Feature>> laser;
  std::vector<std::optional<Pose2D>> poses;
  for (const auto& frame : frames) {
    laser.push_back(extractor.LaserFeatures(frame));
    f.non_empty += extractor.FromFrame(frame, rawlog).empty() ? 0 : 1;
    poses.push_back(frame.index < records.size() ? std::optional<Pose2D>(records[frame.index].pose)
                                                 : std::nullopt);
  }
  f.frames = frames.size();
  // These logs keep a scan every ~0.5–1 m or ~10–30°: "low speed" is < 1 m and < 20° here.
  f.corners = test::RefoundRate(laser, poses, 'c', true, 1.0, 20.0);
  f.ends = test::RefoundRate(laser, poses, 'e', true, 1.0, 20.0);
  std::printf(
      "%s: %zu frames, %zu non-empty; %zu low-speed pairs; %zu corners, %.1f%% re-found "
      "within 3°; %zu segment ends, %.1f%%\n",
      name.c_str(), f.frames, f.non_empty, f.corners.pairs, f.corners.features,
      100.0 * f.corners.rate, f.ends.features, 100.0 * f.ends.rate);
  std::remove(rawlog.c_str());
  std::remove(truth.c_str());
  return f;
}

TEST(CarmenReplay, FingerprintsNonEmptyAndCornersReFound) {
  double corners = 0, corners_found = 0, ends = 0, ends_found = 0;
  for (const char* name :
       {"intel-corrected", "aces-corrected", "freiburg-101-corrected", "orebro-corrected"}) {
    const Figures f = Replay(name);
    EXPECT_GT(f.frames, 100u) << name;
    EXPECT_GE(f.non_empty, f.frames * 95 / 100) << name;
    corners += f.corners.features;
    corners_found += f.corners.rate * f.corners.features;
    ends += f.ends.features;
    ends_found += f.ends.rate * f.ends.features;
  }
  // Measured at the defaults (seed 1): intel 139 corners 72.7 % re-found, aces 38 / 44.7 %,
  // freiburg-101 25 / 80.0 %, orebro 4 / 50.0 % — 68 % of 206 pooled; segment ends 76 % of
  // 936. Most are re-found; a regression below 55 % / 65 % fails.
  ASSERT_GT(corners, 100);
  EXPECT_GE(corners_found / corners, 0.55);
  EXPECT_GE(ends_found / ends, 0.65);
}

}  // namespace
}  // namespace fp
