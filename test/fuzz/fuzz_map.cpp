// libFuzzer harness of the .map parser: any input is a map or one fp::Error.
#include "fp/common/error.h"
#include "fp/slam/map_io.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const fp::TopoMap map = fp::ParseMap(fp::fuzz::Text(data, size), "fuzz.map");
    if (fp::ParseMap(fp::FormatMap(map), "again.map").size() != map.size()) __builtin_trap();
  } catch (const fp::Error&) {
  }
  return 0;
}
