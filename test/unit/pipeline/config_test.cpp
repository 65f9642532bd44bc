// The tools' configuration (fp/pipeline/config.h): the sample .ini files hold the defaults and
// list their keys; unknown keys and sections are errors naming the file.
#include "fp/pipeline/config.h"

#include <gtest/gtest.h>
#include <mrpt/config/CConfigFile.h>
#include <mrpt/config/CConfigFileMemory.h>

#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "fp/common/atomic_file.h"
#include "fp/common/error.h"
#include "fp/test/source_dir.h"
#include "fp/test/temp_paths.h"

namespace fp {
namespace {

// The sample configs document every key with its default: each loads to the defaults, and
// topo-slam's lists every key of every section.
TEST(Config, SampleConfigsHoldTheDefaultsAndTopoSlamsListsEveryKey) {
  const std::string defaults = FormatConfig(Config());
  for (const char* sample : {"/apps/fp-match/fp-match.ini", "/apps/fp-extract/fp-extract.ini",
                             "/apps/topo-slam/topo-slam.ini", "/apps/fp-eval/fp-eval.ini",
                             "/apps/fp-calibrate/fp-calibrate.ini"}) {
    const Config c = LoadConfig(test::SourceDir() + sample);
    EXPECT_EQ(FormatConfig(c), defaults) << sample;
  }
  mrpt::config::CConfigFile full(test::SourceDir() + "/apps/topo-slam/topo-slam.ini");
  mrpt::config::CConfigFileMemory known;
  known.setContent(defaults);
  std::vector<std::string> sections;
  known.getAllSections(sections);
  for (const std::string& section : sections) {
    if (section.empty()) continue;
    std::vector<std::string> keys;
    known.getAllKeys(section, keys);
    for (const std::string& key : keys) {
      EXPECT_TRUE(full.keyExists(section, key)) << "[" << section << "] " << key;
    }
  }
}

// apps/fp-extract/photos.ini, the profile for real photos, changes exactly the three keys its
// comments give reasons for (docs/design.md "Features and fingerprints", "Band layers"); the
// rest stay defaults (the lower band's elevations and the layers' step it names are the
// defaults'). Its skip cost is [matching] ringed_occlusion_cost's default, which needs no key.
TEST(Config, ThePhotosProfileChangesOnlyTheEdgesProfileTheLowerBandAndTheLayers) {
  Config photos = LoadConfig(test::SourceDir() + "/apps/fp-extract/photos.ini");
  EXPECT_TRUE(photos.camera.appearance);
  EXPECT_TRUE(photos.camera.lower_band);
  EXPECT_EQ(photos.camera.band_layers, 5);
  const Config defaults;
  photos.camera.appearance = defaults.camera.appearance;
  photos.camera.lower_band = defaults.camera.lower_band;
  photos.camera.band_layers = defaults.camera.band_layers;
  EXPECT_EQ(FormatConfig(photos), FormatConfig(defaults));
}

// fp-extract --images starts from the compiled-in profile: the file as it is in the sources.
TEST(Config, TheCompiledInPhotosProfileIsPhotosIni) {
  EXPECT_EQ(PhotosProfileText(), ReadWholeFile(test::SourceDir() + "/apps/fp-extract/photos.ini"));
  EXPECT_EQ(FormatConfig(PhotosProfile()),
            FormatConfig(LoadConfig(test::SourceDir() + "/apps/fp-extract/photos.ini")));
}

// Over a base, a file's keys replace the base's and every other key keeps the base's value
// (so `fp-extract --images -c MY.ini` changes only what MY.ini names).
TEST(Config, AFileOverABaseChangesOnlyTheKeysItNames) {
  const std::string path = test::TempPath("over_base.ini");
  {
    std::ofstream out(path);
    out << "[camera]\nlower_band = false\n[matching]\nocclusion_cost = 0.5\n";
  }
  Config base;
  base.camera.appearance = true;
  base.camera.lower_band = true;
  base.matching.hue_step_cost = 0.2;
  const Config c = LoadConfigOver(path, base);
  EXPECT_TRUE(c.camera.appearance);
  EXPECT_FALSE(c.camera.lower_band);
  EXPECT_DOUBLE_EQ(c.matching.occlusion_cost, 0.5);
  EXPECT_DOUBLE_EQ(c.matching.hue_step_cost, 0.2);
  EXPECT_EQ(FormatConfig(LoadConfigOver("", base)), FormatConfig(base));
}

TEST(Config, UnknownKeysAndSectionsAreErrorsNamingTheFile) {
  const std::string path = test::TempPath("typo.ini");
  for (const char* content : {"[matching]\nocclusion_cots = 0.5\n", "[matchign]\nx = 1\n"}) {
    {
      std::ofstream out(path);
      out << content;
    }
    try {
      LoadConfig(path);
      FAIL() << content;
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
    }
  }
  EXPECT_THROW(LoadConfig("/nonexistent/cfg.ini"), Error);
}

TEST(ExtractConfig, SampleIniListsTheDefaults) {
  const Config defaults;
  const Config sample = LoadConfig(test::SourceDir() + "/apps/fp-extract/fp-extract.ini");
  EXPECT_EQ(FormatConfig(sample), FormatConfig(defaults));
  // Every key of the sections fp-extract reads is written out in the sample.
  std::ifstream in(test::SourceDir() + "/apps/fp-extract/fp-extract.ini");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::stringstream formatted(FormatConfig(defaults));
  std::string line, section;
  int keys = 0;
  while (std::getline(formatted, line)) {
    if (!line.empty() && line[0] == '[') section = line;
    const auto eq = line.find('=');
    // Sections fp-extract does not read are documented in topo-slam.ini and fp-match.ini.
    if (eq == std::string::npos || section == "[matching]" || section == "[topology]" ||
        section == "[events]" || section == "[scan_odometry]" || section == "[localization]" ||
        section == "[mapping]" || section == "[relaxation]") {
      continue;
    }
    std::string key = line.substr(0, eq);
    key.erase(key.find_last_not_of(" \t") + 1);
    EXPECT_NE(text.find("\n" + key + " ="), std::string::npos) << key << " missing";
    ++keys;
  }
  EXPECT_GT(keys, 50);
}

}  // namespace
}  // namespace fp
