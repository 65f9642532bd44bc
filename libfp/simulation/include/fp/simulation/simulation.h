// fp-simulate as a library (the app only parses its command line): worlds from floor plans
// turned into MRPT rawlogs with ground truth — the paper's places protocol (Tapus et al. 2004,
// §6) or a tour with loops for SLAM (§5) — and real CARMEN logs replayed with synthetic
// odometry. Every sensory frame holds LASER_FRONT and LASER_REAR (CObservation2DRangeScan) and
// CAMERA_PANO (CObservationImage, an unwrapped 360° panorama; with [omni] enabled also
// CAMERA_OMNI, a catadioptric image); CARMEN frames hold LASER_FRONT only. All randomness
// comes from the seed (world appearance, places, per-frame noise), and time stamps from the
// frame index (CARMEN: from the log), so equal inputs and seed give byte-identical outputs.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "fp/simulation/sensor_rig.h"

namespace fp {

/// Caps of what a request may ask for (docs/tools.md "Exit statuses and limits"): the frames and
/// their truth stay in memory, and each person is placed by rejection sampling around the robot.
inline constexpr int kMaxPlacesPerRoom = 10000;
inline constexpr int kMaxPeople = 1000;

/// What to simulate from a floor plan.
struct FloorplanRequest {
  std::string floorplan;        ///< the plan image (dark = occupied)
  std::string rooms_image;      ///< optional ground-truth segmentation (rooms = free regions)
  std::string changed_plan;     ///< optional changed building (e.g. NAME_furnitures.png)
  std::string wall_colours;     ///< optional image: coloured wall pixels keep that colour
  std::string mode = "places";  ///< "places" or "path"
  int rooms = 7;                ///< places mode: N rooms of [places] room_kind (if no room_ids)
  std::string room_ids;         ///< comma list of room ids (places: those rooms; path: the tour's)
  int places = 11;              ///< places per room, in [1, kMaxPlacesPerRoom]
  int people = 0;               ///< moving occluders around the robot in every frame, <= kMaxPeople
  std::uint32_t seed = 0;
  std::string output;  ///< the rawlog
  std::string truth;   ///< the truth file (optional)
};

/// What a run produced.
struct SimulationSummary {
  std::size_t frames = 0;
  std::size_t rooms_in_world = 0;
  std::vector<int> room_order;  ///< rooms used (places) or visited in order (path)
  double path_length = 0.0;     ///< metres (path mode, CARMEN)
  std::size_t wall_stretches = 0;
  std::size_t reflectors = 0;
  std::size_t timestamps_fixed = 0;  ///< CARMEN scans re-stamped: not newer, or before 0
};

/// Called after each frame with (frames done, frames in total).
using ProgressFn = std::function<void(std::size_t, std::size_t)>;

/// Simulates `request` with `config`; writes the rawlog (and truth) atomically. Throws fp::Error
/// naming the file or the argument for any bad input.
SimulationSummary SimulateFloorplan(const FloorplanRequest& request, const SimulatorConfig& config,
                                    const ProgressFn& progress = {});

/// Replays the CARMEN log `log` as a rawlog at `output` (LASER_FRONT scans, odometry from the
/// logged poses with [odometry] noise seeded by `seed`) and its poses as truth (room −1). Time
/// stamps are the log's; a scan not newer than the previous one is stamped 0.1 s after it.
SimulationSummary ReplayCarmen(const std::string& log, const std::string& output,
                               const std::string& truth, std::uint32_t seed,
                               const SimulatorConfig& config, const ProgressFn& progress = {});

/// "WxH" (e.g. 1024x512) into camera.width and .height; throws fp::Error naming --panorama.
void ParsePanoramaSize(const std::string& text, CameraOptions& camera);

/// fp-simulate's --rooms: a count N (N rooms of [places] room_kind) or a comma list of room ids,
/// set in `request`; `room_ids_given` is whether --room-ids was given too (a conflict with a list).
/// Throws fp::Error naming --rooms.
void SetRooms(const std::string& text, bool room_ids_given, FloorplanRequest& request);

}  // namespace fp
