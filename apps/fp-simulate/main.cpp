// fp-simulate: floor-plan worlds and real CARMEN logs in, MRPT rawlogs with ground truth out
// (issue 3; see README.md here). Thin: parse, load the config, call libfp, report.
#include <mrpt/3rdparty/tclap/CmdLine.h>

#include <algorithm>
#include <iostream>

#include "fp/common/error.h"
#include "fp/simulation/simulation.h"

namespace {

// "WxH" → width, height (the panorama size).
void ParseSize(const std::string& text, fp::CameraOptions& camera) {
  const auto x = text.find('x');
  try {
    if (x == std::string::npos) throw std::invalid_argument("no x");
    std::size_t a = 0, b = 0;
    const int w = std::stoi(text.substr(0, x), &a);
    const int h = std::stoi(text.substr(x + 1), &b);
    if (a != x || b != text.size() - x - 1) throw std::invalid_argument("trailing");
    camera.width = w;
    camera.height = h;
  } catch (const std::exception&) {
    throw fp::Error("--panorama: '" + text + "' is not WIDTHxHEIGHT (e.g. 1024x512)");
  }
  camera.Validate();
}

}  // namespace

int main(int argc, char** argv) {
  try {
    TCLAP::CmdLine cmd(
        "fp-simulate: MRPT rawlogs with ground truth, from a floor plan (two 180-degree lasers "
        "LASER_FRONT/LASER_REAR and a 360-degree panoramic camera CAMERA_PANO) or replayed from "
        "a real CARMEN log.",
        ' ', "0.1");
    TCLAP::ValueArg<std::string> floorplan("f", "floorplan", "Floor plan image (dark = occupied)",
                                           false, "", "PLAN.png", cmd);
    TCLAP::ValueArg<double> resolution("", "resolution", "Metres per pixel of the plan", false,
                                       0.05, "M", cmd);
    TCLAP::ValueArg<std::string> rooms_image(
        "", "rooms-image", "Ground-truth rooms: connected free regions of this image", false, "",
        "ROOMS.png", cmd);
    TCLAP::ValueArg<std::string> changed(
        "", "changed-floorplan",
        "Changed building (e.g. NAME_furnitures.png): its extra obstacles are sensed", false, "",
        "PLAN.png", cmd);
    TCLAP::ValueArg<std::string> wall_colours(
        "", "wall-colours",
        "Colour image of the plan's size: wall pixels coloured there (not grey) keep that colour",
        false, "", "COLOURS.png", cmd);
    TCLAP::ValueArg<std::string> mode("m", "mode", "places or path", false, "places", "MODE", cmd);
    TCLAP::ValueArg<std::string> rooms(
        "", "rooms", "places mode: the N largest rooms, or a comma list of room ids (3,5,8)", false,
        "7", "N|LIST", cmd);
    TCLAP::ValueArg<std::string> room_ids(
        "", "room-ids", "Comma list of room ids (instead of --rooms)", false, "", "LIST", cmd);
    TCLAP::ValueArg<int> places("", "places", "places mode: places per room", false, 11, "M", cmd);
    TCLAP::SwitchArg random_heading("", "random-heading", "places mode: uniform random heading",
                                    cmd);
    TCLAP::ValueArg<int> people("", "people", "Moving occluders (people) around the robot", false,
                                0, "K", cmd);
    TCLAP::ValueArg<std::string> panorama("", "panorama", "Panorama size WIDTHxHEIGHT", false, "",
                                          "WxH", cmd);
    TCLAP::SwitchArg omni("", "omni",
                          "Also a catadioptric omni image CAMERA_OMNI (equiangular mirror)", cmd);
    TCLAP::ValueArg<std::string> carmen("", "carmen", "Replay this CARMEN log (plain or .gz)",
                                        false, "", "LOG", cmd);
    TCLAP::ValueArg<unsigned> seed("s", "seed", "Random seed (same seed = same bytes)", false, 0,
                                   "N", cmd);
    TCLAP::ValueArg<std::string> config("c", "config", "INI config (see fp-simulate.ini)", false,
                                        "", "CONFIG.ini", cmd);
    TCLAP::ValueArg<std::string> output("o", "output", "Output rawlog", true, "", "OUT.rawlog",
                                        cmd);
    TCLAP::ValueArg<std::string> truth("t", "truth", "Output ground truth", false, "", "OUT.truth",
                                       cmd);
    cmd.parse(argc, argv);

    fp::SimulatorConfig cfg = fp::LoadSimulatorConfig(config.getValue());
    if (resolution.isSet()) cfg.world.resolution = resolution.getValue();
    if (!(cfg.world.resolution > 0.0)) {
      throw fp::Error("--resolution " + std::to_string(cfg.world.resolution) + ": must be > 0");
    }
    if (random_heading.getValue()) cfg.places.random_heading = true;
    if (omni.getValue()) cfg.omni.enabled = true;
    if (!panorama.getValue().empty()) ParseSize(panorama.getValue(), cfg.camera);

    const auto progress = [](std::size_t done, std::size_t total) {
      const std::size_t every = std::max<std::size_t>(1, total / 10);
      if (done == total || done % every == 0) {
        std::cerr << "\rfp-simulate: frame " << done << "/" << total << (done == total ? "\n" : "")
                  << std::flush;
      }
    };
    fp::SimulationSummary summary;
    if (!carmen.getValue().empty()) {
      if (!floorplan.getValue().empty()) {
        throw fp::Error("--carmen and --floorplan: give one of them, not both");
      }
      summary = fp::ReplayCarmen(carmen.getValue(), output.getValue(), truth.getValue(),
                                 seed.getValue(), cfg, progress);
      if (summary.timestamps_fixed > 0) {
        std::cerr << "fp-simulate: " << carmen.getValue() << ": " << summary.timestamps_fixed
                  << " scans were not newer than the previous one; re-stamped 0.1 s after it\n";
      }
    } else {
      if (floorplan.getValue().empty()) throw fp::Error("--floorplan or --carmen is required");
      fp::FloorplanRequest req;
      req.floorplan = floorplan.getValue();
      req.rooms_image = rooms_image.getValue();
      req.changed_plan = changed.getValue();
      req.wall_colours = wall_colours.getValue();
      req.mode = mode.getValue();
      req.room_ids = room_ids.getValue();
      if (rooms.getValue().find(',') != std::string::npos) {
        if (room_ids.isSet()) throw fp::Error("--rooms LIST and --room-ids: give one of them");
        req.room_ids = rooms.getValue();
      } else {
        std::size_t used = 0;
        try {
          req.rooms = std::stoi(rooms.getValue(), &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == 0 || used != rooms.getValue().size()) {
          throw fp::Error("--rooms '" + rooms.getValue() +
                          "': not a count N nor a comma list of room ids");
        }
      }
      req.places = places.getValue();
      req.people = people.getValue();
      req.seed = seed.getValue();
      req.output = output.getValue();
      req.truth = truth.getValue();
      summary = fp::SimulateFloorplan(req, cfg, progress);
      std::cerr << "fp-simulate: world: " << summary.rooms_in_world << " rooms, "
                << summary.wall_stretches << " wall stretches, " << summary.reflectors
                << " reflectors\n";
    }
    std::cerr << "fp-simulate: wrote " << summary.frames << " sensory frames to "
              << output.getValue();
    if (summary.path_length > 0) std::cerr << ", path " << summary.path_length << " m";
    if (!summary.room_order.empty()) {
      std::cerr << ", rooms";
      for (int r : summary.room_order) std::cerr << " " << r;
    }
    std::cerr << "\n";
    return 0;
  } catch (const TCLAP::ArgException& e) {
    std::cerr << "fp-simulate: " << e.argId() << ": " << e.error() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "fp-simulate: " << e.what() << "\n";
  }
  return 1;
}
