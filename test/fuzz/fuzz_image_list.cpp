// libFuzzer harness of the photo-list (CSV) reader: any input is entries or one fp::Error.
#include "fp/common/error.h"
#include "fp/sensors/image_list.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    fp::ReadImageList(fp::fuzz::AsFile(data, size, "csv"));
  } catch (const fp::Error&) {
  }
  return 0;
}
