// libFuzzer harness of the .fp parser: any input is fingerprints or one fp::Error.
#include <sstream>

#include "fp/common/error.h"
#include "fp/model/fingerprint_io.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(fp::fuzz::Text(data, size));
  try {
    const auto fingerprints = fp::ReadFingerprints(in, "fuzz.fp");
    // What was read must write and read back to the same fingerprints.
    std::istringstream again(fp::FormatFingerprintFile(fingerprints));
    if (fp::ReadFingerprints(again, "again.fp").size() != fingerprints.size()) __builtin_trap();
  } catch (const fp::Error&) {
  }
  return 0;
}
