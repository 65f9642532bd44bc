// libFuzzer harness of the truth-file reader: any input is records or one fp::Error.
#include "fp/common/error.h"
#include "fp/common/truth_io.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    fp::ReadTruthFile(fp::fuzz::AsFile(data, size, "truth"));
  } catch (const fp::Error&) {
  }
  return 0;
}
