// fp-simulate: floor-plan worlds and real CARMEN logs in, MRPT rawlogs with ground truth out
// (apps/fp-simulate/README.md).
#include <algorithm>
#include <iostream>

#include "fp/common/atomic_file.h"
#include "fp/simulation/photo_replay.h"
#include "fp/simulation/simulation.h"
#include "fp/tools/apps.h"
#include "fp/tools/input_kind.h"

namespace fp {
namespace {

class FpSimulateApp : public App {
 public:
  FpSimulateApp()
      : App("fp-simulate",
            "fp-simulate: MRPT rawlogs with ground truth, from a floor plan (two 180-degree "
            "lasers LASER_FRONT/LASER_REAR and a 360-degree panoramic camera CAMERA_PANO) or "
            "replayed from a real CARMEN log."),
        floorplan_("f", "floorplan", "Floor plan image (dark = occupied)", false, "", "PLAN.png",
                   cmd()),
        resolution_("", "resolution", "Metres per pixel of the plan", false, 0.05, "M", cmd()),
        rooms_image_("", "rooms-image", "Ground-truth rooms: connected free regions of this image",
                     false, "", "ROOMS.png", cmd()),
        changed_("", "changed-floorplan",
                 "Changed building (e.g. NAME_furnitures.png): its extra obstacles are sensed",
                 false, "", "PLAN.png", cmd()),
        wall_colours_("", "wall-colours",
                      "Colour image of the plan's size: wall pixels coloured there (not grey) "
                      "keep that colour",
                      false, "", "COLOURS.png", cmd()),
        mode_("w", "mode",
              "What the robot does: places (stands at places in rooms) or path (a tour)", false,
              "places", "places|path", cmd()),
        rooms_("", "rooms",
               "places mode: N rooms of --room-kind, or a comma list of room ids (3,5,8)", false,
               "7", "N|LIST", cmd()),
        room_kind_("", "room-kind",
                   "places mode, --rooms N: offices (N office-like rooms drawn from the seed; "
                   "default, [places] room_kind) or any (the N largest rooms)",
                   false, "", "offices|any", cmd()),
        room_ids_("", "room-ids", "Comma list of room ids (instead of --rooms)", false, "", "LIST",
                  cmd()),
        places_("", "places", "places mode: places per room", false, 11, "M", cmd()),
        random_heading_("", "random-heading", "places mode: uniform random heading", cmd()),
        people_("", "people", "Moving occluders (people) around the robot", false, 0, "K", cmd()),
        panorama_("", "panorama", "Panorama size WIDTHxHEIGHT", false, "", "WxH", cmd()),
        omni_("", "omni", "Also a catadioptric omni image CAMERA_OMNI (equiangular mirror)", cmd()),
        carmen_("", "carmen", "Replay this CARMEN log (plain or .gz)", false, "", "LOG", cmd()),
        photos_("", "photos",
                "Replay your own 360° photos as a drive: a list 'path,label,x,y,phi' in the "
                "order taken (README 'Your own data')",
                false, "", "LIST.csv", cmd()),
        seed_("s", "seed", "Random seed (same seed = same bytes)", false, 0, "N", cmd()),
        config_("c", "config", "INI config (see fp-simulate.ini)", false, "", "CONFIG.ini", cmd()),
        output_("o", "output", "Output rawlog", true, "", "OUT.rawlog", cmd()),
        truth_("", "truth-out", "Ground truth to write (its former name --truth works too)", false,
               "", "OUT.truth", cmd()) {
    SetExample(
        "fp-simulate -f datasets/small_office/small_office.png --rooms-image "
        "datasets/small_office/small_office_gt_segmentation.png -w path --seed 1 -o "
        "out/tour.rawlog --truth-out out/tour.truth");
    KeepOldName("truth", "truth-out");
    RetireLetter('t',
                 "the truth to write is --truth-out (-t is a truth to read, in topo-slam, "
                 "fp-extract, fp-calibrate)");
    RetireLetter('m',
                 "the mode is -w, --mode places|path (-m is the matchers of fp-match, "
                 "fp-eval)");
  }

  void Run() override {
    const auto in_range = [](TCLAP::ValueArg<int>& arg, int low, int high) {
      if (arg.getValue() < low || arg.getValue() > high) {
        throw UsageError("--" + arg.getName() + " " + std::to_string(arg.getValue()) +
                         ": must be in [" + std::to_string(low) + ", " + std::to_string(high) +
                         "] (at most " + std::to_string(high) + ")");
      }
    };
    in_range(places_, 1, kMaxPlacesPerRoom);
    if (seed_.getValue() < 0 || seed_.getValue() > 4294967295LL) {
      throw UsageError("--seed " + std::to_string(seed_.getValue()) +
                       ": must be in [0, 4294967295]");
    }
    in_range(people_, 0, kMaxPeople);
    if (resolution_.isSet()) {
      RequireOption(resolution_.getValue() > 0, "--resolution", resolution_.getValue(),
                    "> 0 (m per pixel)");
    }
    RequirePath("--output", output_.getValue());
    if (truth_.isSet()) RequirePath("--truth-out", truth_.getValue());
    RefuseSameFiles({{"--floorplan", floorplan_.getValue(), ""},
                     {"--rooms-image", rooms_image_.getValue(), ""},
                     {"--changed-floorplan", changed_.getValue(), ""},
                     {"--wall-colours", wall_colours_.getValue(), ""},
                     {"--carmen", carmen_.getValue(), ""},
                     {"--photos", photos_.getValue(), ""},
                     {"--config", config_.getValue(), ""}},
                    {{"--output", output_.getValue(), ""}, {"--truth-out", truth_.getValue(), ""}});
    // Each input is what its option reads, told by its first bytes (input_kind.h).
    for (TCLAP::ValueArg<std::string>* image :
         {&floorplan_, &rooms_image_, &changed_, &wall_colours_}) {
      RequireInputKind("--" + image->getName(), image->getValue(),
                       {FileKind::kPng, FileKind::kJpeg}, "an image");
    }
    RequireInputKind("--carmen", carmen_.getValue(), {FileKind::kCarmenLog, FileKind::kGzip},
                     "a CARMEN log");
    RequireInputKind("--photos", photos_.getValue(), {FileKind::kPhotoList}, "a CSV photo list");
    RequireInputKind("--config", config_.getValue(), {FileKind::kIni}, "an INI config");
    // Both outputs checked before the simulation, which may take long.
    CheckWritable(output_.getValue());
    if (!truth_.getValue().empty()) CheckWritable(truth_.getValue());
    const SimulatorConfig cfg = Configure();
    SimulationSummary summary;
    const int sources =
        !carmen_.getValue().empty() + !floorplan_.getValue().empty() + !photos_.getValue().empty();
    if (sources > 1) throw Error("--floorplan, --carmen, --photos: give one of them");
    if (!photos_.getValue().empty()) {
      summary =
          ReplayPhotos(photos_.getValue(), output_.getValue(), truth_.getValue(), cfg, Progress);
    } else if (!carmen_.getValue().empty()) {
      summary = ReplayCarmen(carmen_.getValue(), output_.getValue(), truth_.getValue(), Seed(), cfg,
                             Progress);
      if (summary.timestamps_fixed > 0) {
        std::cerr << "fp-simulate: " << carmen_.getValue() << ": " << summary.timestamps_fixed
                  << " scans were not newer than the previous one (or before 0); re-stamped 0.1 s "
                     "after it (the first at 0)\n";
      }
    } else {
      summary = SimulateFloorplan(Request(), cfg, Progress);
      std::cerr << "fp-simulate: world: " << summary.rooms_in_world << " rooms, "
                << summary.wall_stretches << " wall stretches, " << summary.reflectors
                << " reflectors\n";
    }
    std::cerr << "fp-simulate: wrote " << summary.frames << " sensory frames to "
              << output_.getValue();
    if (summary.path_length > 0) std::cerr << ", path " << summary.path_length << " m";
    if (!summary.room_order.empty()) {
      std::cerr << ", rooms";
      for (int r : summary.room_order) std::cerr << " " << r;
    }
    std::cerr << "\n";
  }

 private:
  // On a terminal's stderr only.
  static void Progress(std::size_t done, std::size_t total) {
    if (!ShowProgress()) return;
    const std::size_t every = std::max<std::size_t>(1, total / 10);
    if (done == total || done % every == 0) {
      std::cerr << "\rfp-simulate: frame " << done << "/" << total << (done == total ? "\n" : "")
                << std::flush;
    }
  }

  std::uint32_t Seed() { return static_cast<std::uint32_t>(seed_.getValue()); }

  // The config file with the command line's overrides.
  SimulatorConfig Configure() {
    SimulatorConfig cfg = LoadSimulatorConfig(config_.getValue());
    if (resolution_.isSet()) cfg.world.resolution = resolution_.getValue();
    if (!(cfg.world.resolution > 0.0)) {
      throw Error("--resolution " + std::to_string(cfg.world.resolution) + ": must be > 0");
    }
    if (random_heading_.getValue()) cfg.places.random_heading = true;
    if (room_kind_.isSet()) {
      if (room_kind_.getValue() == "offices") {
        cfg.places.room_kind = RoomKind::kOffices;
      } else if (room_kind_.getValue() == "any") {
        cfg.places.room_kind = RoomKind::kAny;
      } else {
        throw UsageError("--room-kind '" + room_kind_.getValue() + "': use offices or any");
      }
    }
    if (omni_.getValue()) cfg.omni.enabled = true;
    if (!panorama_.getValue().empty()) ParsePanoramaSize(panorama_.getValue(), cfg.camera);
    return cfg;
  }

  FloorplanRequest Request() {
    if (floorplan_.getValue().empty()) throw Error("--floorplan, --carmen or --photos is required");
    FloorplanRequest req;
    req.floorplan = floorplan_.getValue();
    req.rooms_image = rooms_image_.getValue();
    req.changed_plan = changed_.getValue();
    req.wall_colours = wall_colours_.getValue();
    req.mode = mode_.getValue();
    req.room_ids = room_ids_.getValue();
    SetRooms(rooms_.getValue(), room_ids_.isSet(), req);
    req.places = places_.getValue();
    req.people = people_.getValue();
    req.seed = Seed();
    req.output = output_.getValue();
    req.truth = truth_.getValue();
    return req;
  }

  TCLAP::ValueArg<std::string> floorplan_;
  TCLAP::ValueArg<double> resolution_;
  TCLAP::ValueArg<std::string> rooms_image_, changed_, wall_colours_, mode_, rooms_, room_kind_,
      room_ids_;
  TCLAP::ValueArg<int> places_;
  TCLAP::SwitchArg random_heading_;
  TCLAP::ValueArg<int> people_;
  TCLAP::ValueArg<std::string> panorama_;
  TCLAP::SwitchArg omni_;
  TCLAP::ValueArg<std::string> carmen_, photos_;
  // long long, not unsigned: TCLAP reads "-1" into an unsigned as 4294967295.
  TCLAP::ValueArg<long long> seed_;
  TCLAP::ValueArg<std::string> config_, output_, truth_;
};

}  // namespace

std::unique_ptr<App> MakeFpSimulateApp() {
  return std::make_unique<FpSimulateApp>();
}

}  // namespace fp
