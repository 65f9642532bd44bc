// libFuzzer harness of the INI reader (ReadConfigFile: the INI check, MRPT's parser, the key
// check) with a strict load of one key of each kind: any input is a config or one fp::Error.
#include "fp/common/error.h"
#include "fp/common/ini_schema.h"
#include "fp/common/option_table.h"
#include "fuzz_input.h"

namespace {

struct FuzzOptions : public fp::TableOptions<FuzzOptions> {
  static constexpr const char* kSection = "fuzz";
  double real = 1.0;
  int integer = 2;
  bool flag = false;
  static const fp::OptionTable<FuzzOptions>& Table() {
    static const fp::OptionTable<FuzzOptions> table{{
        fp::RealKey("real", &FuzzOptions::real, fp::Interval('[', 0, 10, ']')),
        fp::IntegerKey("integer", &FuzzOptions::integer, fp::AtLeast(0)),
        fp::BoolKey("flag", &FuzzOptions::flag),
    }};
    return table;
  }
  void Validate() const { Table().Validate(*this); }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = fp::fuzz::AsFile(data, size, "ini");
  try {
    fp::ReadConfigFile(path, "[fuzz]\nreal = 1\ninteger = 2\nflag = false\n[other]\nx = 1\n",
                       [](const mrpt::config::CConfigFileBase& ini) {
                         FuzzOptions o;
                         o.loadFromConfigFile(ini, FuzzOptions::kSection);
                       });
  } catch (const fp::Error&) {
  }
  return 0;
}
