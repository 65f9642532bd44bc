// What the topo-slam dataset tests set up alike: the shared datasets' folder, a scratch folder
// per test, and a simulated tour through one of the shared plans.
#pragma once

#include <mrpt/system/filesystem.h>

#include <string>

#include "fp/simulation/simulation.h"
#include "fp/test/temp_paths.h"

namespace fp {

inline const std::string kShared = std::string(FP_SHARED_DIR) + "/datasets";

/// A scratch folder for one test's files.
inline std::string ScratchDir(const std::string& name) {
  const std::string dir = test::TempPath(name);
  mrpt::system::createDirectory(dir);
  return dir;
}

/// fp-simulate's path mode (seed 1) through the shared plan `plan` with its ground-truth rooms,
/// written to `dir`/tour.rawlog and `dir`/tour.truth.
inline FloorplanRequest SharedPlanTour(const std::string& plan, const std::string& dir) {
  FloorplanRequest r;
  r.floorplan = kShared + "/floorplans/" + plan + ".png";
  r.rooms_image = kShared + "/floorplans/" + plan + "_gt_segmentation.png";
  r.mode = "path";
  r.seed = 1;
  r.output = dir + "/tour.rawlog";
  r.truth = dir + "/tour.truth";
  return r;
}

}  // namespace fp
