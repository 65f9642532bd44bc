// fp-simulate's runs: places, path and CARMEN replay (see the header).
#include "fp/simulation/simulation.h"

#include <mrpt/core/Clock.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CSensoryFrame.h>

#include <cmath>
#include <optional>
#include <stdexcept>

#include "fp/common/error.h"
#include "fp/common/truth_io.h"
#include "fp/simulation/carmen_log.h"
#include "fp/simulation/rawlog_writer.h"

namespace fp {

namespace {

// Time stamps come from the frame index, never from the clock (determinism).
constexpr double kEpoch = 1700000000.0;
// Nominal speed of the robot on a tour (m/s), for the time stamps.
constexpr double kTourSpeed = 0.5;
// CARMEN scans whose time stamp does not increase are placed this long after the previous (s).
constexpr double kCarmenFixStep = 0.1;

// Independent random streams per purpose and frame, all from the one seed.
std::mt19937 Stream(std::uint32_t seed, std::uint32_t purpose, std::uint32_t index) {
  std::seed_seq seq{seed, purpose, index};
  return std::mt19937(seq);
}
// kRoomsStream draws the offices (room_kind = offices); a stream of its own, so that drawing
// the offices shifts no other stream's numbers.
enum : std::uint32_t { kPlacesStream = 1, kFrameStream = 2, kOdometryStream = 3, kRoomsStream = 4 };

std::vector<std::string> Header(const std::string& what, std::uint32_t seed) {
  return {"fp-simulate " + what, "seed " + std::to_string(seed)};
}

}  // namespace

SimulationSummary SimulateFloorplan(const FloorplanRequest& req, const SimulatorConfig& config,
                                    const ProgressFn& progress) {
  if (req.mode != "places" && req.mode != "path") {
    throw Error("--mode: unknown mode '" + req.mode + "' (use places or path)");
  }
  if (req.output.empty()) throw Error("-o: an output rawlog is required");
  if (req.people < 0 || req.people > kMaxPeople) {
    throw Error("--people " + std::to_string(req.people) + ": must be in [0, " +
                std::to_string(kMaxPeople) + "]");
  }
  if (req.places < 1 || req.places > kMaxPlacesPerRoom) {
    throw Error("--places " + std::to_string(req.places) + ": must be in [1, " +
                std::to_string(kMaxPlacesPerRoom) + "]");
  }
  const FloorplanWorld world(req.floorplan, req.rooms_image, req.changed_plan, config.world,
                             req.seed, req.wall_colours);
  SimulationSummary summary;
  summary.rooms_in_world = world.rooms().size();
  summary.wall_stretches = world.stretch_count();
  summary.reflectors = world.reflector_count();
  std::vector<Pose2D> poses;
  std::vector<int> place_index;
  std::vector<double> stamps;
  double dt = 1.0;
  bool odometry = false;
  if (req.mode == "places") {
    // Room ids given are used as given; a count draws that many rooms of the room kind.
    std::mt19937 rooms_rng = Stream(req.seed, kRoomsStream, 0);
    const std::string plan = req.rooms_image.empty()
                                 ? req.floorplan
                                 : req.floorplan + " (rooms " + req.rooms_image + ")";
    const std::vector<int> rooms = req.room_ids.empty()
                                       ? ChooseRooms(world, req.rooms, config.places.room_kind,
                                                     config.places.office, plan, rooms_rng)
                                       : ParseRoomIds(world, req.room_ids, "--rooms/--room-ids");
    std::mt19937 rng = Stream(req.seed, kPlacesStream, 0);
    for (const Place& p : SamplePlaces(world, rooms, req.places, config.places, rng)) {
      poses.push_back(p.pose);
      place_index.push_back(p.index);
    }
    summary.room_order = rooms;
  } else {
    const std::vector<int> rooms = req.room_ids.empty()
                                       ? std::vector<int>{}
                                       : ParseRoomIds(world, req.room_ids, "--rooms/--room-ids");
    const Tour tour = PlanTour(world, rooms, config.path);
    poses = tour.poses;
    place_index.assign(poses.size(), -1);
    summary.room_order = tour.room_order;
    summary.path_length = tour.length;
    dt = config.path.step / kTourSpeed;
    odometry = true;
  }
  // The truth's file first: an unwritable truth fails before anything is simulated.
  std::optional<PendingFile> truth_file;
  if (!req.truth.empty()) truth_file.emplace(req.truth);
  RawlogWriter writer(req.output);
  std::vector<TruthRecord> truth;
  Pose2D previous;
  std::mt19937 odo_rng = Stream(req.seed, kOdometryStream, 0);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const double t = kEpoch + dt * static_cast<double>(i);
    std::mt19937 rng = Stream(req.seed, kFrameStream, static_cast<std::uint32_t>(i));
    const auto people =
        world.PeopleFor(req.people, req.seed, static_cast<int>(i), poses[i].x, poses[i].y);
    const auto frame = SenseAt(world, poses[i], config, people, t, rng);
    if (odometry && i > 0) {
      const Pose2D inc =
          NoisyIncrement(PoseIncrement(previous, poses[i]), config.odometry, odo_rng);
      writer.Append(*MakeOdometryAction(inc, config.odometry, t), *frame);
    } else {
      writer.Append(mrpt::obs::CActionCollection(), *frame);
    }
    previous = poses[i];
    TruthRecord rec;
    rec.timestamp = mrpt::Clock::toDouble(mrpt::Clock::fromDouble(t));
    rec.pose = poses[i];
    rec.room = world.RoomAt(poses[i].x, poses[i].y);
    rec.place = place_index[i];
    truth.push_back(rec);
    if (progress) progress(i + 1, poses.size());
  }
  // The rawlog and its truth are committed together: a failure writing either commits neither.
  if (truth_file) {
    auto comment = Header(req.mode + " " + req.floorplan, req.seed);
    if (!req.rooms_image.empty()) comment.push_back("rooms " + req.rooms_image);
    if (!req.changed_plan.empty()) comment.push_back("changed " + req.changed_plan);
    if (!req.wall_colours.empty()) comment.push_back("wall colours " + req.wall_colours);
    truth_file->Write(FormatTruth(truth, comment));
    writer.Commit({&*truth_file});
  } else {
    writer.Commit();
  }
  summary.frames = writer.frames();
  return summary;
}

SimulationSummary ReplayCarmen(const std::string& log, const std::string& output,
                               const std::string& truth_path, std::uint32_t seed,
                               const SimulatorConfig& config, const ProgressFn& progress) {
  if (output.empty()) throw Error("-o: an output rawlog is required");
  const std::vector<CarmenScan> scans = ReadCarmenLog(log);
  std::optional<PendingFile> truth_file;
  if (!truth_path.empty()) truth_file.emplace(truth_path);
  RawlogWriter writer(output);
  std::vector<TruthRecord> truth;
  std::mt19937 odo_rng = Stream(seed, kOdometryStream, 0);
  SimulationSummary summary;
  summary.rooms_in_world = 0;
  double previous_time = 0.0;
  for (std::size_t i = 0; i < scans.size(); ++i) {
    const CarmenScan& s = scans[i];
    // Some logs (e.g. orebro) stamp every message 0: keep time strictly increasing, as rawlog
    // readers expect, by placing such a scan kCarmenFixStep after the previous one. A time
    // below 0 (a log stamped from its start, counting down, as the infinite corridor's) has no
    // place on a rawlog's clock either: mrpt::Clock::fromDouble wraps it round, in the rawlog and
    // the truth alike. The first scan is then placed at 0, the others as above.
    double time = s.timestamp;
    if (i == 0 && time < 0.0) {
      time = 0.0;
      ++summary.timestamps_fixed;
    } else if (i > 0 && !(time > previous_time)) {
      time = previous_time + kCarmenFixStep;
      ++summary.timestamps_fixed;
    }
    previous_time = time;
    const auto stamp = mrpt::Clock::fromDouble(time);
    auto scan = std::make_shared<mrpt::obs::CObservation2DRangeScan>();
    scan->sensorLabel = kLaserFrontLabel;
    scan->timestamp = stamp;
    scan->aperture = static_cast<float>(s.fov);
    scan->rightToLeft = true;
    const double max_range = s.max_range > 0.0 ? std::min(s.max_range, config.carmen.max_range)
                                               : config.carmen.max_range;
    scan->maxRange = static_cast<float>(max_range);
    // MRPT's rays are centred on the sensor's x axis: fold the start angle into the yaw.
    scan->sensorPose = mrpt::poses::CPose3D(s.laser.x, s.laser.y, 0.0,
                                            s.laser.phi + s.start_angle + 0.5 * s.fov, 0.0, 0.0);
    scan->resizeScan(s.ranges.size());
    for (std::size_t k = 0; k < s.ranges.size(); ++k) {
      const float r = s.ranges[k];
      const bool valid = r > 0.0f && r < max_range;
      scan->setScanRange(k, valid ? r : static_cast<float>(max_range));
      scan->setScanRangeValidity(k, valid);
    }
    mrpt::obs::CSensoryFrame frame;
    frame.insert(scan);
    if (i > 0) {
      const Pose2D inc =
          NoisyIncrement(PoseIncrement(scans[i - 1].pose, s.pose), config.odometry, odo_rng);
      writer.Append(*MakeOdometryAction(inc, config.odometry, time), frame);
      summary.path_length +=
          std::hypot(s.pose.x - scans[i - 1].pose.x, s.pose.y - scans[i - 1].pose.y);
    } else {
      writer.Append(mrpt::obs::CActionCollection(), frame);
    }
    TruthRecord rec;
    rec.timestamp = mrpt::Clock::toDouble(stamp);
    rec.pose = s.pose;
    truth.push_back(rec);
    if (progress) progress(i + 1, scans.size());
  }
  if (truth_file) {
    truth_file->Write(FormatTruth(truth, Header("carmen " + log, seed)));
    writer.Commit({&*truth_file});
  } else {
    writer.Commit();
  }
  summary.frames = writer.frames();
  return summary;
}

void ParsePanoramaSize(const std::string& text, CameraOptions& camera) {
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
    throw Error("--panorama: '" + text + "' is not WIDTHxHEIGHT (e.g. 1024x512)");
  }
  camera.Validate();
}

void SetRooms(const std::string& text, bool room_ids_given, FloorplanRequest& request) {
  if (text.find(',') != std::string::npos) {
    if (room_ids_given) throw Error("--rooms LIST and --room-ids: give one of them");
    request.room_ids = text;
    return;
  }
  std::size_t used = 0;
  try {
    request.rooms = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) {
    throw Error("--rooms '" + text + "': not a count N nor a comma list of room ids");
  }
}

}  // namespace fp
