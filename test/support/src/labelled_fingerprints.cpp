#include "fp/test/labelled_fingerprints.h"

namespace fp::test {

Fingerprint Labelled(const std::string& symbols, const std::string& label, double phi) {
  Fingerprint f = FingerprintFromSymbols(symbols);
  f.label = label;
  f.pose = Pose2D{0, 0, phi};
  return f;
}

}  // namespace fp::test
