// topo-slam: the main job (paper §5). Rawlog in; topological map, localization trace and
// report out. Builds a map from scratch (--map-out), localizes globally in a given map
// (--map-in), or continues mapping a given map (both). Thin: parse, load, call libfp, write.
#include <mrpt/3rdparty/tclap/CmdLine.h>
#include <mrpt/system/filesystem.h>

#include <chrono>
#include <iomanip>
#include <iostream>

#include "fp/common/atomic_file.h"
#include "fp/common/error.h"
#include "fp/pipeline/config.h"
#include "fp/pipeline/topo_slam_run.h"
#include "fp/slam/map_io.h"
#include "fp/slam/slam_report.h"

int main(int argc, char** argv) {
  try {
    TCLAP::CmdLine cmd(
        "topo-slam: topological localization and mapping with fingerprints and uncertainty "
        "(Tapus, Tomatis & Siegwart 2004) on an MRPT rawlog. Writes trace.csv, report.json, "
        "report.txt, map.png and entropy.png into --out-dir.",
        ' ', "0.1");
    TCLAP::ValueArg<std::string> input("i", "input", "Rawlog (either MRPT format)", true, "",
                                       "IN.rawlog", cmd);
    TCLAP::ValueArg<std::string> truth("t", "truth", "Ground truth (README, .truth)", false, "",
                                       "IN.truth", cmd);
    TCLAP::ValueArg<std::string> config("c", "config", "INI config", false, "", "CONFIG.ini", cmd);
    TCLAP::ValueArg<std::string> map_in("", "map-in", "Start from this map (global localization)",
                                        false, "", "MAP", cmd);
    TCLAP::ValueArg<std::string> map_out(
        "", "map-out", "Write the map here (mapping on; with --map-in: continue mapping)", false,
        "", "MAP", cmd);
    TCLAP::ValueArg<std::string> out_dir("o", "out-dir", "Folder for the trace, report, pictures",
                                         true, "", "DIR", cmd);
    TCLAP::ValueArg<double> radius("", "radius", "Accuracy radius (m): an event is right within it",
                                   false, 2.0, "M", cmd);
    TCLAP::SwitchArg quiet("q", "quiet", "No progress on stderr", cmd);
    cmd.parse(argc, argv);

    const fp::Config cfg = fp::LoadConfig(config.getValue());
    fp::TopoSlamInputs in;
    in.rawlog = input.getValue();
    in.truth = truth.getValue();
    in.accuracy_radius = radius.getValue();
    if (!map_in.getValue().empty()) in.initial = fp::ReadMapFile(map_in.getValue());
    in.mapping = map_in.getValue().empty() || !map_out.getValue().empty();
    if (!(in.accuracy_radius > 0)) throw fp::Error("--radius: must be > 0");

    const std::string dir = out_dir.getValue();
    if (!mrpt::system::directoryExists(dir) && !mrpt::system::createDirectory(dir)) {
      throw fp::Error(dir + ": cannot create the output folder");
    }
    auto last = std::chrono::steady_clock::now();
    const auto progress = [&](double fraction, int events) {
      const auto now = std::chrono::steady_clock::now();
      if (quiet.getValue() || now - last < std::chrono::milliseconds(500)) return;
      last = now;
      std::cerr << "\rtopo-slam: " << std::fixed << std::setprecision(0) << 100.0 * fraction
                << "% of the rawlog, " << events << " place events" << std::flush;
    };
    const fp::TopoSlamRunResult r = fp::RunTopoSlam(cfg, in, progress);
    if (!quiet.getValue()) std::cerr << "\n";

    if (!map_out.getValue().empty()) fp::WriteMapFile(map_out.getValue(), r.map);
    fp::WriteFileAtomically(dir + "/trace.csv", fp::FormatTraceCsv(r.trace));
    fp::WriteFileAtomically(dir + "/report.json", fp::FormatSlamReportJson(r.map, r.summary));
    const std::string text = fp::FormatSlamReportText(r.map, r.summary);
    fp::WriteFileAtomically(dir + "/report.txt", text);
    fp::WriteFileAtomically(dir + "/map.png", fp::RenderMapPng(r.map, r.trace));
    fp::WriteFileAtomically(dir + "/entropy.png",
                            fp::RenderEntropyPng(r.trace, cfg.localization.entropy_threshold));
    std::cout << text;
    return 0;
  } catch (const TCLAP::ArgException& e) {
    std::cerr << "topo-slam: " << e.argId() << ": " << e.error() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "\ntopo-slam: " << e.what() << "\n";
  }
  return 1;
}
