// fp-extract: fingerprints from real sensor data (paper §2). Either a rawlog (both MRPT
// formats; laser corners, segment ends and beacons, camera edges and hue patches, fused) with
// one fingerprint per sensory frame or per place event, or a CSV list of 360° photos (one
// vision-only fingerprint each). Thin: parse, load config, call libfp, report.
#include <mrpt/3rdparty/tclap/CmdLine.h>

#include <chrono>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "fp/config.h"
#include "fp/error.h"
#include "fp/fingerprint_io.h"
#include "fp/image_list.h"
#include "fp/place_extractor.h"
#include "fp/rawlog_io.h"
#include "fp/truth_io.h"

namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

// Progress on stderr, at most every half second.
class Progress {
 public:
  void Report(double fraction, std::size_t done, const char* what) {
    const auto now = Clock::now();
    if (now - last_ < std::chrono::milliseconds(500)) return;
    last_ = now;
    std::cerr << "\rfp-extract: " << std::fixed << std::setprecision(0) << 100.0 * fraction << "% ("
              << done << " " << what << ")" << std::flush;
    shown_ = true;
  }
  void Done() {
    if (shown_) std::cerr << "\n";
  }

 private:
  Clock::time_point last_ = Clock::now();
  bool shown_ = false;
};

std::vector<fp::Fingerprint> FromRawlog(const std::string& path, const std::string& truth_path,
                                        const fp::Config& cfg, double& extract_s,
                                        std::size_t& frames) {
  std::vector<fp::TruthRecord> truth;
  if (!truth_path.empty()) truth = fp::ReadTruthFile(truth_path);
  const fp::PlaceExtractor extractor(cfg);
  fp::PlaceEventDetector places(cfg.extract);
  fp::RawlogReader reader(path, cfg.rawlog);
  std::vector<fp::Fingerprint> out;
  fp::SensorFrame frame;
  Progress progress;
  while (reader.Next(frame)) {
    ++frames;
    if (frame.scans.empty() && frame.images.empty()) continue;
    if (!places.IsPlace(frame.odometry)) continue;
    const auto t0 = Clock::now();
    fp::Fingerprint f = extractor.FromFrame(frame, path);
    extract_s += Seconds(Clock::now() - t0);
    if (!truth.empty()) {
      // Truth has one line per sensory frame, in rawlog order (truth_io.h).
      if (frame.index >= truth.size()) {
        throw fp::Error(truth_path + ": has " + std::to_string(truth.size()) +
                        " records but the rawlog has more frames (frame " +
                        std::to_string(frame.index) + ")");
      }
      const fp::TruthRecord& t = truth[frame.index];
      f.label = t.room >= 0 ? "room_" + std::to_string(t.room) : "";
      f.pose = fp::Pose2D{t.x, t.y, t.phi};
    } else if (frame.odometry) {
      f.pose = frame.odometry;
    }
    if (cfg.extract.skip_empty && f.empty()) continue;
    out.push_back(std::move(f));
    progress.Report(reader.Progress(), out.size(), "fingerprints");
  }
  progress.Done();
  std::cerr << "fp-extract: " << path << ": "
            << (reader.format() == fp::RawlogFormat::kObservationsOnly ? "observations-only"
                                                                       : "actions/sensory-frames")
            << " rawlog\n";
  return out;
}

std::vector<fp::Fingerprint> FromImages(const std::string& csv, const fp::Config& cfg,
                                        double& extract_s, std::size_t& frames) {
  const auto entries = fp::ReadImageList(csv);
  const fp::PlaceExtractor extractor(cfg);
  std::vector<fp::Fingerprint> out;
  Progress progress;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const auto& e = entries[i];
    const std::string where = csv + ":" + std::to_string(e.line) + ": " + e.path;
    cv::Mat image;
    try {
      image = fp::LoadImageFile(e.path);
    } catch (const fp::Error& err) {
      throw fp::Error(csv + ":" + std::to_string(e.line) + ": " + err.what());
    }
    const auto t0 = Clock::now();
    fp::Fingerprint f = extractor.FromPanorama(fp::MakePanorama(image, cfg.panorama, where));
    extract_s += Seconds(Clock::now() - t0);
    f.id = std::to_string(i);
    f.label = e.label;
    f.pose = e.pose;
    out.push_back(std::move(f));
    ++frames;
    progress.Report(static_cast<double>(i + 1) / entries.size(), i + 1, "images");
  }
  progress.Done();
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    TCLAP::CmdLine cmd(
        "fp-extract: fingerprints (paper §2) from a rawlog (laser + camera, one per sensory "
        "frame or per place event) or from a CSV list of 360° photos (vision only).",
        ' ', "0.1");
    TCLAP::ValueArg<std::string> input("i", "input", "Input rawlog (either MRPT format)", false, "",
                                       "IN.rawlog");
    TCLAP::ValueArg<std::string> images("", "images",
                                        "CSV of 360° equirectangular photos: path,label[,x,y,phi]",
                                        false, "", "LIST.csv");
    cmd.xorAdd(input, images);
    TCLAP::ValueArg<std::string> truth("", "truth",
                                       "Ground truth (one record per sensory frame): label "
                                       "room_<id> and pose of each fingerprint",
                                       false, "", "IN.truth", cmd);
    TCLAP::ValueArg<std::string> config("c", "config",
                                        "INI config ([extract] [rawlog] [laser] [panorama] "
                                        "[camera] [fingerprint] [uncertainty])",
                                        false, "", "CONFIG.ini", cmd);
    TCLAP::ValueArg<std::string> output("o", "output", "Output fingerprint file", true, "",
                                        "OUT.fp", cmd);
    cmd.parse(argc, argv);

    const auto t0 = Clock::now();
    const fp::Config cfg = fp::LoadConfig(config.getValue());
    double extract_s = 0.0;
    std::size_t frames = 0;
    std::vector<fp::Fingerprint> fps;
    if (input.isSet()) {
      fps = FromRawlog(input.getValue(), truth.getValue(), cfg, extract_s, frames);
    } else {
      if (truth.isSet()) throw fp::Error("--truth: only with -i (a CSV carries its own labels)");
      fps = FromImages(images.getValue(), cfg, extract_s, frames);
    }
    fp::WriteFingerprintFile(output.getValue(), fps);

    std::size_t features = 0, empty = 0;
    for (const auto& f : fps) {
      features += f.size();
      empty += f.empty() ? 1 : 0;
    }
    const double total_s = Seconds(Clock::now() - t0);
    std::cerr << "fp-extract: " << frames << (input.isSet() ? " frames" : " images") << " read, "
              << fps.size() << " fingerprints (" << empty << " empty), " << features
              << " features → " << output.getValue() << "\n"
              << std::fixed << std::setprecision(3) << "fp-extract: time " << total_s
              << " s total, " << extract_s << " s extraction ("
              << (fps.empty() ? 0.0 : 1000.0 * extract_s / fps.size()) << " ms per fingerprint)\n";
    return 0;
  } catch (const TCLAP::ArgException& e) {
    std::cerr << "fp-extract: " << e.argId() << ": " << e.error() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "fp-extract: " << e.what() << "\n";
  }
  return 1;
}
