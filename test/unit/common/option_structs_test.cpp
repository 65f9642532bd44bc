// Every options struct's table (option_table.h): exact save → load, strict loading and range
// errors through the config loaders, and the shipped sample INIs listing every key of every
// section they have with its default.
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFile.h>
#include <mrpt/config/CConfigFileMemory.h>

#include <charconv>
#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "fp/common/atomic_file.h"
#include "fp/common/error.h"
#include "fp/common/ini_value.h"
#include "fp/common/option_table.h"
#include "fp/events/place_event_trigger.h"
#include "fp/matching/cost_model.h"
#include "fp/model/fingerprint_builder.h"
#include "fp/model/uncertainty.h"
#include "fp/pipeline/config.h"
#include "fp/sensors/camera_options.h"
#include "fp/sensors/extract_options.h"
#include "fp/sensors/laser_features.h"
#include "fp/sensors/place_topology.h"
#include "fp/sensors/rawlog_io.h"
#include "fp/sensors/scan_odometry.h"
#include "fp/simulation/floorplan_world.h"
#include "fp/simulation/laser_simulator.h"
#include "fp/simulation/odometry_model.h"
#include "fp/simulation/omni_camera.h"
#include "fp/simulation/panorama_renderer.h"
#include "fp/simulation/place_sampler.h"
#include "fp/simulation/sensor_rig.h"
#include "fp/simulation/tour_planner.h"
#include "fp/slam/fingerprint_update.h"
#include "fp/slam/map_relaxation.h"
#include "fp/slam/pomdp.h"
#include "fp/slam/topo_slam.h"
#include "fp/test/source_dir.h"
#include "fp/test/temp_paths.h"

namespace fp {
namespace {

template <class... O>
struct OptionStructs {
  using Gtest = ::testing::Types<O...>;
};
using AllOptionStructs =
    OptionStructs<UncertaintyModel, FingerprintBuilderOptions, CostOptions, LocalizationOptions,
                  MapUpdateOptions, PlaceEventOptions, RawlogOptions, LaserOptions, PanoramaOptions,
                  VisionOptions, ExtractOptions, PlaceTopologyOptions, WorldOptions,
                  SimulatedLaserOptions, CameraOptions, OmniOptions, PlaceOptions, TourOptions,
                  OdometryNoiseOptions, CarmenOptions, ScanOdometryOptions, MapRelaxationOptions>;

template <class O>
std::string Saved(const O& o) {
  mrpt::config::CConfigFileMemory ini;
  o.saveToConfigFile(ini, O::kSection);
  std::string text;
  ini.getContent(text);
  return text;
}

template <class O>
O LoadedFrom(const std::string& text) {
  mrpt::config::CConfigFileMemory ini;
  ini.setContent(text);
  O o;
  o.loadFromConfigFile(ini, O::kSection);
  return o;
}

// The saved defaults with every real moved to its neighbouring double towards 0: values that
// MRPT's write(double) ("%f", "%e") would have rounded back to the defaults.
template <class O>
std::string NeighboursOfTheDefaults() {
  mrpt::config::CConfigFileMemory ini;
  ini.setContent(Saved(O()));
  for (const std::string& key : O::Table().Keys()) {
    if (O::Table().Key(key).kind != OptionKind::kReal) continue;
    const std::string text = ini.read_string(O::kSection, key, "");
    double v = 0.0;
    std::from_chars(text.data(), text.data() + text.size(), v);
    ini.write(O::kSection, key, ExactDoubleText(std::nextafter(v, 0.0)));
  }
  std::string text;
  ini.getContent(text);
  return text;
}

template <class O>
class OptionStruct : public ::testing::Test {};
// Names the instantiations by index, as gtest's default does; given explicitly because clang's
// -Wpedantic warns when the macro's variadic argument is left out.
struct ByIndex {
  template <class T>
  static std::string GetName(int i) {
    return std::to_string(i);
  }
};
TYPED_TEST_SUITE(OptionStruct, AllOptionStructs::Gtest, ByIndex);

TYPED_TEST(OptionStruct, SavesEveryKeyOfItsTableAndLoadsBackExactly) {
  using O = TypeParam;
  const std::string defaults = Saved(O());
  mrpt::config::CConfigFileMemory ini;
  ini.setContent(defaults);
  std::vector<std::string> keys;
  ini.getAllKeys(O::kSection, keys);
  EXPECT_EQ(keys.size(), O::Table().Keys().size());
  for (const std::string& key : O::Table().Keys()) EXPECT_TRUE(ini.keyExists(O::kSection, key));
  EXPECT_EQ(Saved(LoadedFrom<O>(defaults)), defaults);

  const std::string nudged = NeighboursOfTheDefaults<O>();
  const O loaded = LoadedFrom<O>(nudged);
  EXPECT_EQ(Saved(loaded), nudged);
  for (const std::string& key : O::Table().Keys()) {
    if (O::Table().Key(key).kind != OptionKind::kReal || O::Table().Text(O(), key) == "0") continue;
    EXPECT_NE(O::Table().Text(loaded, key), O::Table().Text(O(), key)) << key;
  }
}

// The error `load` (LoadConfig or LoadSimulatorConfig) gives for a file holding `content`,
// without the file's name.
template <class Load>
std::string LoadError(Load load, const std::string& content) {
  const std::string path = test::TempPath("option_structs_test.ini");
  WriteFileAtomically(path, content);
  try {
    load(path);
  } catch (const Error& e) {
    const std::string what = e.what();
    return what.rfind(path + ": ", 0) == 0 ? what.substr(path.size() + 2) : what;
  }
  return "";
}

std::string ConfigError(const std::string& content) {
  return LoadError(LoadConfig, content);
}

std::string SimulatorConfigError(const std::string& content) {
  return LoadError(LoadSimulatorConfig, content);
}

TEST(OptionStructs, ValuesMrptReadSilentlyAreErrorsNamingTheKey) {
  // MRPT's read_double, read_bool read these as 0, 2 and false.
  EXPECT_EQ(ConfigError("[uncertainty]\nedge_min = abc\n"),
            "[uncertainty] edge_min=abc: not a number");
  EXPECT_EQ(ConfigError("[matching]\nprobability_temperature = 2kelvin\n"),
            "[matching] probability_temperature=2kelvin: not a number");
  EXPECT_EQ(ConfigError("[events]\non_type_change = maybe\n"),
            "[events] on_type_change=maybe: not a boolean (use true, false, yes, no, 1 or 0)");
  EXPECT_EQ(ConfigError("[mapping]\nmin_u = 1e999\n"),
            "[mapping] min_u=1e999: out of the range of a double");
  EXPECT_EQ(ConfigError("[extract]\nplace_mode = everyframe\n"),
            "[extract] place_mode=everyframe: use frame, distance or events");
  EXPECT_EQ(ConfigError("[laser]\nmin_segment_points = 6.5\n"),
            "[laser] min_segment_points=6.5: not an integer");
  EXPECT_EQ(SimulatorConfigError("[simulated_laser]\nrays = 361.5\n"),
            "[simulated_laser] rays=361.5: not an integer");
  EXPECT_EQ(SimulatorConfigError("[omni]\nenabled = on\n"),
            "[omni] enabled=on: not a boolean (use true, false, yes, no, 1 or 0)");
  EXPECT_EQ(ConfigError("[events]\non_type_change = No\ntravel_distance = +2\n"
                        "[panorama]\ndirection = +1\nprojection = omni\n"),
            "");
}

TEST(OptionStructs, RangeErrorsNameTheKeyAndTheRange) {
  EXPECT_EQ(ConfigError("[fingerprint]\nfusion_tolerance_deg = 180\n"),
            "[fingerprint] fusion_tolerance_deg=180: must be in [0, 180)");
  EXPECT_EQ(ConfigError("[localization]\nodometry_sigma = 0\n"),
            "[localization] odometry_sigma=0: must be > 0");
  EXPECT_EQ(ConfigError("[matching]\nocclusion_cost = -0.5\n"),
            "[matching] occlusion_cost=-0.5: must be >= 0");
  EXPECT_EQ(ConfigError("[uncertainty]\ncorner_low_bound = 3\n"),
            "[uncertainty] corner_low_bound=3: must be < corner_high_bound=3");
  EXPECT_EQ(ConfigError("[uncertainty]\nhue_min = 0.995\n"),
            "[uncertainty] hue_min=0.995: must be <= hue_max=0.99");
  EXPECT_EQ(ConfigError("[events]\nmin_travel = 2\n"),
            "[events] min_travel=2: must be <= travel_distance=1.5");
  EXPECT_EQ(ConfigError("[localization]\nmax_unsure_events = -1\n"),
            "[localization] max_unsure_events=-1: must be >= 0");
  EXPECT_EQ(ConfigError("[camera]\nedge_max = -1\n"),
            "[camera] edge_max=-1: must be >= 0 (0 = no limit)");
  EXPECT_EQ(ConfigError("[camera]\nwork_width = 32\n"),
            "[camera] work_width=32: must be 0 or >= 64");
  EXPECT_EQ(ConfigError("[panorama]\ndirection = 2\n"), "[panorama] direction=2: must be +1 or -1");
  EXPECT_EQ(ConfigError("[topology]\ndoor_max_width = 0.5\n"),
            "[topology] door_min_width=0.6: must be < door_max_width=0.5");
  EXPECT_EQ(SimulatorConfigError("[simulated_camera]\nwidth = 3\n"),
            "[simulated_camera] width=3: must be in [8, 8192]");
  EXPECT_EQ(SimulatorConfigError("[path]\nrevisits = 0\n"),
            "[path] revisits=0: must be >= 1 (a tour without loops)");
  EXPECT_EQ(SimulatorConfigError("[omni]\ninner_radius = 0.95\n"),
            "[omni] inner_radius=0.95: must be < outer_radius=0.95");
}

// Checks that the section O::kSection of `ini` lists every key of O's table with its default.
template <class O>
void ExpectEveryKeyWithItsDefault(const mrpt::config::CConfigFileBase& ini,
                                  const std::string& sample) {
  O loaded;
  O::Table().Load(ini, O::kSection, loaded);
  for (const std::string& key : O::Table().Keys()) {
    EXPECT_TRUE(ini.keyExists(O::kSection, key)) << sample << ": [" << O::kSection << "] " << key;
    EXPECT_EQ(O::Table().Text(loaded, key), O::Table().Text(O(), key))
        << sample << ": [" << O::kSection << "] " << key;
  }
}

using SectionCheck =
    std::function<void(const mrpt::config::CConfigFileBase& ini, const std::string& sample)>;

template <class... O>
std::map<std::string, SectionCheck> SectionChecks(OptionStructs<O...>) {
  return {{O::kSection, &ExpectEveryKeyWithItsDefault<O>}...};
}

TEST(OptionStructs, EachSampleIniListsEveryKeyOfItsSectionsWithTheDefault) {
  const auto checks = SectionChecks(AllOptionStructs());
  for (const char* sample : {"apps/fp-match/fp-match.ini", "apps/fp-extract/fp-extract.ini",
                             "apps/topo-slam/topo-slam.ini", "apps/fp-simulate/fp-simulate.ini",
                             "apps/fp-eval/fp-eval.ini", "apps/fp-calibrate/fp-calibrate.ini"}) {
    mrpt::config::CConfigFile ini(test::SourceDir() + "/" + sample);
    std::vector<std::string> sections;
    ini.getAllSections(sections);
    EXPECT_FALSE(sections.empty()) << sample;
    for (const std::string& section : sections) {
      const auto check = checks.find(section);
      if (check == checks.end()) {
        ADD_FAILURE() << sample << ": [" << section << "] has no option table";
        continue;
      }
      check->second(ini, sample);
    }
  }
}

// [localization] max_unsure_events: the robot is sure at node 0, unsure for `unsure` events, then
// sure at node 1; the drive between them becomes an edge (a loop closure: both nodes are known)
// only if node 0 was at most max_unsure_events events before.
bool JoinsAfterUnsureEvents(int unsure, int max_unsure_events) {
  TopoMap map;
  for (const char* symbols : {"ccccvvvv", "AAAAbbbb"}) {
    MapNode n;
    n.fingerprint = PackedFingerprint(FingerprintFromSymbols(symbols));
    map.AddNode(n);
  }
  TopoSlamOptions o;
  o.localization.motion.new_place_weight = 0.0;
  o.localization.motion.unmodelled_move_weight =
      10.0;  // a spread prior: an ambiguous sight is unsure
  o.localization.gate.max_unsure_events = max_unsure_events;
  TopoSlam slam(o, map);
  PlaceEvent e;
  e.fingerprint = map.node(0).fingerprint.Unpack();
  EXPECT_LT(slam.Process(e).entropy, o.localization.gate.entropy_threshold);
  e.fingerprint = FingerprintFromSymbols("");  // as far from both nodes
  for (int i = 0; i < unsure; ++i) {
    EXPECT_GE(slam.Process(e).entropy, o.localization.gate.entropy_threshold);
  }
  e.fingerprint = map.node(1).fingerprint.Unpack();
  const EventOutcome last = slam.Process(e);
  EXPECT_EQ(last.best_node, 1);
  EXPECT_LT(last.entropy, o.localization.gate.entropy_threshold);
  return last.loop_closure;
}

TEST(LocalizationOptions, MaxUnsureEventsBoundsHowLongAgoTheLastSureNodeMayBe) {
  EXPECT_EQ(LocalizationOptions().gate.max_unsure_events, 3);
  EXPECT_TRUE(JoinsAfterUnsureEvents(2, 3));   // node 0 was 3 events before
  EXPECT_FALSE(JoinsAfterUnsureEvents(3, 3));  // 4 events before
  EXPECT_TRUE(JoinsAfterUnsureEvents(3, 4));
  EXPECT_TRUE(JoinsAfterUnsureEvents(0, 1));
  EXPECT_FALSE(JoinsAfterUnsureEvents(1, 0));
}

}  // namespace
}  // namespace fp
