// topo-slam: the main job (paper §5). Rawlog in; topological map, localization trace and
// report out. Builds a map from scratch (--map-out), localizes globally in a given map
// (--map-in), or continues mapping a given map (both).
#include <mrpt/system/filesystem.h>

#include <chrono>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <vector>

#include "fp/common/atomic_file.h"
#include "fp/pipeline/config.h"
#include "fp/pipeline/topo_slam_run.h"
#include "fp/report/map_scene.h"
#include "fp/report/slam_plots.h"
#include "fp/report/slam_report.h"
#include "fp/sensors/image_file.h"
#include "fp/simulation/floorplan_world.h"
#include "fp/slam/map_graph.h"
#include "fp/slam/map_io.h"
#include "fp/tools/apps.h"
#include "fp/tools/input_kind.h"

namespace fp {
namespace {

// What the run writes into --out-dir (Run's outputs).
constexpr const char* kOutputFiles[] = {"trace.csv",   "report.json", "report.txt", "map.png",
                                        "map.3Dscene", "map.graph",   "entropy.png"};

class TopoSlamApp : public App {
 public:
  TopoSlamApp()
      : App("topo-slam",
            "topo-slam: topological localization and mapping with fingerprints and uncertainty "
            "(Tapus, Tomatis & Siegwart 2004) on an MRPT rawlog. Writes trace.csv, report.json, "
            "report.txt, map.png, map.3Dscene (SceneViewer3D), map.graph (MRPT pose graph) and "
            "entropy.png into --out-dir."),
        input_("i", "input", "Rawlog (either MRPT format)", true, "", "IN.rawlog", cmd()),
        truth_("t", "truth",
               "Ground truth: ours (.truth) or MRPT's (carmen2rawlog .gt.txt, simulator .GT.txt); "
               "README",
               false, "", "IN.truth", cmd()),
        config_("c", "config", "INI config", false, "", "CONFIG.ini", cmd()),
        map_in_("", "map-in", "Start from this map (global localization)", false, "", "MAP", cmd()),
        map_out_("", "map-out", "Write the map here (mapping on; with --map-in: continue mapping)",
                 false, "", "MAP", cmd()),
        out_dir_("d", "out-dir", "Folder for the trace, report, pictures", true, "", "DIR", cmd()),
        radius_("", "radius", "Accuracy radius (m): an event is right within it", false, 2.0, "M",
                cmd()),
        floorplan_("f", "floorplan",
                   "Floor plan to draw under the truth in map.png (the plan the rawlog was "
                   "simulated in: dark pixels are walls, origin at its bottom-left corner)",
                   false, "", "PLAN.png", cmd()),
        floorplan_resolution_("", "floorplan-resolution",
                              "Metres per pixel of --floorplan (as fp-simulate's --resolution)",
                              false, 0.05, "M", cmd()),
        quiet_("", "quiet", "No progress on stderr", cmd()) {
    SetExample(
        "topo-slam -i out/tour.rawlog -t out/tour.truth -f datasets/small_office/small_office.png "
        "--map-out out/tour.map -d out/mapping --quiet");
    RetireLetter('o', "the output folder is -d, --out-dir (-o is an output file in every tool)");
    RetireLetter('q', "no progress is --quiet (-q is the query fingerprints of fp-match, fp-eval)");
  }

  void Run() override {
    // The command line first, before any file is read or made.
    const std::string dir = out_dir_.getValue();
    RequirePath("--out-dir", dir);
    RequirePath("--input", input_.getValue());
    if (map_out_.isSet()) RequirePath("--map-out", map_out_.getValue());
    RequireOption(radius_.getValue() > 0, "--radius", radius_.getValue(), "> 0 (m)");
    RequireOption(floorplan_resolution_.getValue() > 0, "--floorplan-resolution",
                  floorplan_resolution_.getValue(), "> 0 (m per pixel)");
    std::vector<FileOption> outputs = {{"--map-out", map_out_.getValue(), "--map-in"}};
    for (const char* name : kOutputFiles) outputs.push_back({"--out-dir", dir + "/" + name, ""});
    RefuseSameFiles({{"--input", input_.getValue(), ""},
                     {"--truth", truth_.getValue(), ""},
                     {"--config", config_.getValue(), ""},
                     {"--map-in", map_in_.getValue(), ""},
                     {"--floorplan", floorplan_.getValue(), ""}},
                    outputs);
    // Each input is what its option reads, told by its first bytes (input_kind.h).
    RequireInputKind("--input", input_.getValue(), {FileKind::kRawlog, FileKind::kGzip},
                     "a rawlog");
    RequireInputKind("--truth", truth_.getValue(), {FileKind::kGroundTruth}, "a ground truth");
    RequireInputKind("--config", config_.getValue(), {FileKind::kIni}, "an INI config");
    RequireInputKind("--map-in", map_in_.getValue(), {FileKind::kMap}, "a map file");
    RequireInputKind("--floorplan", floorplan_.getValue(), {FileKind::kPng, FileKind::kJpeg},
                     "a floor plan image");
    const Config cfg = LoadConfig(config_.getValue());
    CheckTopoSlamConfig(cfg);  // before any output is made
    TopoSlamInputs in;
    in.rawlog = input_.getValue();
    in.truth = truth_.getValue();
    in.accuracy_radius = radius_.getValue();
    if (!map_in_.getValue().empty()) in.initial = ReadMapFile(map_in_.getValue());
    in.mapping = map_in_.getValue().empty() || !map_out_.getValue().empty();
    std::optional<FloorPlanUnderlay> plan;
    if (!floorplan_.getValue().empty()) {
      // Read as fp-simulate reads plans: strictly, under the same pixel cap (image_file.h).
      cv::Mat grey;
      cv::cvtColor(ReadImageFile(floorplan_.getValue(), "floor plan", kMaxPlanPixels), grey,
                   cv::COLOR_BGR2GRAY);
      plan = FloorPlanUnderlay{grey, floorplan_resolution_.getValue()};
    }
    // Every output checked before the run, which may take long.
    CheckWritableFolder(dir);
    if (!mrpt::system::directoryExists(dir) && !mrpt::system::createDirectory(dir)) {
      throw Error(dir + ": cannot create the output folder");
    }
    if (!map_out_.getValue().empty()) CheckWritable(map_out_.getValue());
    const bool progress = !quiet_.getValue() && ShowProgress();
    const TopoSlamRunResult r = RunTopoSlam(cfg, in, ProgressLine(progress));
    if (progress) std::cerr << "\n";
    // One sensor missing is a run, but not what the paper's robot sees: say so where it shows.
    for (const std::string& w : r.warnings) std::cerr << "topo-slam: warning: " << w << "\n";
    const SlamRunSummary& seen = r.summary;
    if (seen.frames_with_images == 0) {
      std::cerr << "topo-slam: warning: " << in.rawlog
                << " has no camera image (CObservationImage): fingerprints from the lasers alone\n";
    } else if (seen.frames_with_scans == 0) {
      std::cerr << "topo-slam: warning: " << in.rawlog
                << " has no 2D laser scan (CObservation2DRangeScan): fingerprints from the camera "
                   "alone, no scan odometry\n";
    }
    // The outputs of the run are committed together: all written and flushed first, so that a
    // full disk commits none of them (the previous run's files stay as they were).
    std::vector<std::unique_ptr<PendingFile>> files;
    const auto pending = [&files](const std::string& path) -> PendingFile& {
      files.push_back(std::make_unique<PendingFile>(path));
      return *files.back();
    };
    if (!map_out_.getValue().empty()) pending(map_out_.getValue()).Write(FormatMap(r.map));
    pending(dir + "/trace.csv").Write(FormatTraceCsv(r.trace));
    pending(dir + "/report.json").Write(FormatSlamReportJson(r.map, r.summary));
    const std::string text = FormatSlamReportText(r.map, r.summary);
    pending(dir + "/report.txt").Write(text);
    pending(dir + "/map.png").Write(RenderMapPng(r.map, r.trace, plan, in.rawlog));
    pending(dir + "/map.3Dscene").Write(MapSceneFile(r.map, r.trace));
    pending(dir + "/map.graph").Write(MapGraphText(r.map));
    pending(dir + "/entropy.png")
        .Write(RenderEntropyPng(r.trace, cfg.localization.gate.entropy_threshold, in.rawlog));
    std::vector<PendingFile*> all;
    for (const auto& f : files) all.push_back(f.get());
    PendingFile::CommitAll(all);
    std::cout << text;
  }

 private:
  // Progress on stderr, at most twice a second, if `show`.
  static std::function<void(double, int)> ProgressLine(bool show) {
    auto last =
        std::make_shared<std::chrono::steady_clock::time_point>(std::chrono::steady_clock::now());
    return [show, last](double fraction, int events) {
      const auto now = std::chrono::steady_clock::now();
      if (!show || now - *last < std::chrono::milliseconds(500)) return;
      *last = now;
      std::cerr << "\rtopo-slam: " << std::fixed << std::setprecision(0) << 100.0 * fraction
                << "% of the rawlog, " << events << " place events" << std::flush;
    };
  }

  TCLAP::ValueArg<std::string> input_, truth_, config_, map_in_, map_out_, out_dir_;
  TCLAP::ValueArg<double> radius_;
  TCLAP::ValueArg<std::string> floorplan_;
  TCLAP::ValueArg<double> floorplan_resolution_;
  TCLAP::SwitchArg quiet_;
};

}  // namespace

std::unique_ptr<App> MakeTopoSlamApp() {
  return std::make_unique<TopoSlamApp>();
}

}  // namespace fp
