// The six command-line tools as Apps (app.h). Each apps/<tool>/main.cpp is
// `return fp::RunApp(*fp::Make…App(), argc, argv);`; the options and the run are in
// libfp/tools/src/<tool>_app.cpp.
#pragma once
#include <memory>

#include "fp/tools/app.h"

namespace fp {

/// fp-match: the reference fingerprints ranked for each query.
std::unique_ptr<App> MakeFpMatchApp();
/// fp-eval: place recognition as in the paper's Table 1, with the peer baselines.
std::unique_ptr<App> MakeFpEvalApp();
/// fp-extract: fingerprints from a rawlog or from 360° photos.
std::unique_ptr<App> MakeFpExtractApp();
/// fp-calibrate: the uncertainty bounds fitted from experience.
std::unique_ptr<App> MakeFpCalibrateApp();
/// fp-simulate: rawlogs with ground truth from floor plans or CARMEN logs.
std::unique_ptr<App> MakeFpSimulateApp();
/// topo-slam: the main job, topological localization and mapping on a rawlog.
std::unique_ptr<App> MakeTopoSlamApp();

}  // namespace fp
