// The project's own small office world (datasets/small_office/): for the simulation tests and
// the end-to-end regression.
#pragma once

#include <string>

#include "fp/simulation/simulation.h"

namespace fp::test {

/// The folder of the small office's plan and room segmentation, ending in '/'.
std::string SmallOfficeDir();

/// A request to simulate the small office (its plan and its rooms) in `mode` ("places" or
/// "path"), writing base.rawlog and base.truth; every other field at its default.
FloorplanRequest SmallOfficeRequest(const std::string& mode, const std::string& base);

}  // namespace fp::test
