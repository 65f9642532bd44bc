// Labelled fingerprints from symbol strings, for the place-recognition tests.
#pragma once

#include <string>

#include "fp/model/fingerprint.h"

namespace fp::test {

/// The fingerprint of `symbols` (FingerprintFromSymbols) with `label` and a pose at the origin
/// turned by `phi` (radians).
Fingerprint Labelled(const std::string& symbols, const std::string& label, double phi = 0.0);

}  // namespace fp::test
