// fp-simulate's configuration (fp/simulation/sensor_rig.h): the sample, bad values and typos.
#include "fp/simulation/sensor_rig.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "fp/common/atomic_file.h"
#include "fp/common/error.h"
#include "fp/test/source_dir.h"
#include "fp/test/temp_paths.h"

namespace fp {
namespace {

using test::TempPath;

TEST(SimulatorConfig, SampleIniListsEveryKeyWithItsDefault) {
  const std::string ini = test::SourceDir() + "/apps/fp-simulate/fp-simulate.ini";
  const SimulatorConfig loaded = LoadSimulatorConfig(ini);
  EXPECT_EQ(FormatSimulatorConfig(loaded), FormatSimulatorConfig(SimulatorConfig{}));
  // Every key the code knows appears in the sample, in its section.
  const std::string sample = ReadWholeFile(ini);
  std::istringstream keys(FormatSimulatorConfig(SimulatorConfig{}));
  std::string line;
  while (std::getline(keys, line)) {
    const auto eq = line.find('=');
    if (line.empty() || line[0] == '[' || eq == std::string::npos) continue;
    std::string key = line.substr(0, eq);
    key.erase(key.find_last_not_of(" \t") + 1);
    EXPECT_NE(sample.find("\n" + key + " = "), std::string::npos) << key;
  }
}

TEST(SimulatorConfig, InvalidValueNamesFileAndKey) {
  const std::string path = TempPath("bad.ini");
  WriteFileAtomically(path, "[simulated_camera]\nwidth = 3\n");
  try {
    LoadSimulatorConfig(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": [simulated_camera] width="), std::string::npos)
        << e.what();
  }
}

TEST(SimulatorConfig, UnknownSectionOrKeyNamesFileAndIt) {
  // A typo must not leave a setting silently at its default.
  const std::string path = TempPath("typo.ini");
  WriteFileAtomically(path, "[simulated_camera]\nwidht = 512\n");
  try {
    LoadSimulatorConfig(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": [simulated_camera] has no key 'widht' (a typo?)");
  }
  WriteFileAtomically(path, "[camera]\nwidth = 512\n");  // fp-extract's section, not ours
  try {
    LoadSimulatorConfig(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": unknown section [camera]");
  }
}

}  // namespace
}  // namespace fp
