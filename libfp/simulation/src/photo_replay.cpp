#include "fp/simulation/photo_replay.h"

#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CObservationImage.h>
#include <mrpt/obs/CSensoryFrame.h>

#include <cmath>
#include <map>
#include <memory>
#include <vector>

#include "fp/common/error.h"
#include "fp/common/truth_io.h"
#include "fp/sensors/image_list.h"
#include "fp/sensors/panorama.h"
#include "fp/simulation/odometry_model.h"
#include "fp/simulation/panorama_renderer.h"
#include "fp/simulation/rawlog_writer.h"

namespace fp {
namespace {

constexpr double kEpoch = 1700000000.0;  // the first photo's timestamp (s)
constexpr double kPhotoInterval = 1.0;   // seconds between photos

}  // namespace

SimulationSummary ReplayPhotos(const std::string& list, const std::string& output,
                               const std::string& truth_path, const SimulatorConfig& config,
                               const ProgressFn& progress) {
  if (output.empty()) throw Error("-o: an output rawlog is required");
  const std::vector<ImageListEntry> photos = ReadImageList(list);
  if (photos.empty()) throw Error(list + ": no photo listed");
  for (const ImageListEntry& p : photos) {
    if (!p.pose) {
      throw Error(list + ":" + std::to_string(p.line) +
                  ": no pose (path,label,x,y,phi): a drive needs every photo's pose");
    }
  }
  RawlogWriter writer(output);
  std::vector<TruthRecord> truth;
  std::map<std::string, int> rooms;  // label → index of first appearance
  SimulationSummary summary;
  for (std::size_t i = 0; i < photos.size(); ++i) {
    const ImageListEntry& p = photos[i];
    cv::Mat image;
    try {
      image = LoadImageFile(p.path);
    } catch (const Error& e) {
      throw Error(list + ":" + std::to_string(p.line) + ": " + e.what());
    }
    const double time = kEpoch + kPhotoInterval * static_cast<double>(i);
    mrpt::obs::CSensoryFrame frame;
    // The camera's height is unknown for a photo: at the robot's origin.
    auto photo = MakeImageObservation(image, kCameraPanoLabel, 0.0);
    photo->timestamp = mrpt::Clock::fromDouble(time);
    frame.insert(photo);
    if (i > 0) {
      const Pose2D& a = *photos[i - 1].pose;
      writer.Append(*MakeOdometryAction(PoseIncrement(a, *p.pose), config.odometry, time), frame);
      summary.path_length += std::hypot(p.pose->x - a.x, p.pose->y - a.y);
    } else {
      writer.Append(mrpt::obs::CActionCollection(), frame);
    }
    TruthRecord rec;
    rec.timestamp = mrpt::Clock::toDouble(mrpt::Clock::fromDouble(time));
    rec.pose = *p.pose;
    rec.room =
        p.label.empty() ? -1 : rooms.emplace(p.label, static_cast<int>(rooms.size())).first->second;
    rec.place = static_cast<int>(i);
    truth.push_back(rec);
    if (progress) progress(i + 1, photos.size());
  }
  writer.Commit();
  summary.frames = writer.frames();
  summary.rooms_in_world = rooms.size();
  if (!truth_path.empty()) {
    std::vector<std::string> comment{"fp-simulate --photos " + list};
    for (const auto& [label, id] : rooms)
      comment.push_back("room " + std::to_string(id) + " = " + label);
    WriteTruthFile(truth_path, truth, comment);
  }
  return summary;
}

}  // namespace fp
