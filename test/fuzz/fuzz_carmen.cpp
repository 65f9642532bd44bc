// libFuzzer harness of the CARMEN log parser: any input is scans or one fp::Error.
#include "fp/common/error.h"
#include "fp/simulation/carmen_log.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    fp::ParseCarmenLog(fp::fuzz::Text(data, size), "fuzz.log");
  } catch (const fp::Error&) {
  }
  return 0;
}
