// fp-extract: fingerprints from real sensor data (paper §2). Either a rawlog (both MRPT
// formats; laser corners, segment ends and beacons, camera edges and hue patches, fused) with
// one fingerprint per sensory frame or per place event, or a CSV list of 360° photos (one
// vision-only fingerprint each). Thin: parse, load config, call libfp (fp/extraction_run.h),
// report.
#include <mrpt/3rdparty/tclap/CmdLine.h>

#include <chrono>
#include <iomanip>
#include <iostream>

#include "fp/common/atomic_file.h"
#include "fp/common/error.h"
#include "fp/model/fingerprint_io.h"
#include "fp/pipeline/config.h"
#include "fp/pipeline/extraction_run.h"

namespace {

using Clock = std::chrono::steady_clock;

// Progress on stderr, at most twice a second.
class Progress {
 public:
  void operator()(double fraction, std::size_t fingerprints) {
    const auto now = Clock::now();
    if (now - last_ < std::chrono::milliseconds(500)) return;
    last_ = now;
    std::cerr << "\rfp-extract: " << std::fixed << std::setprecision(0) << 100.0 * fraction << "% ("
              << fingerprints << " fingerprints)" << std::flush;
    shown_ = true;
  }
  ~Progress() {
    if (shown_) std::cerr << "\n";
  }

 private:
  Clock::time_point last_ = Clock::now();
  bool shown_ = false;
};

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
    TCLAP::ValueArg<std::string> descriptors(
        "", "descriptors",
        "Also write the peer baselines' descriptors (colour and range histograms) for fp-eval",
        false, "", "OUT.desc", cmd);
    cmd.parse(argc, argv);

    const auto t0 = Clock::now();
    const fp::Config cfg = fp::LoadConfig(config.getValue());
    fp::ExtractionStats stats;
    std::vector<fp::Fingerprint> fps;
    std::vector<fp::PlaceDescriptor> descs;
    auto* want = descriptors.getValue().empty() ? nullptr : &descs;
    {
      Progress progress;
      const auto report = [&progress](double f, std::size_t n) { progress(f, n); };
      if (input.isSet()) {
        fps = fp::ExtractFromRawlog(input.getValue(), truth.getValue(), cfg, stats, report, want);
      } else {
        if (truth.isSet()) throw fp::Error("--truth: only with -i (a CSV carries its labels)");
        fps = fp::ExtractFromImageList(images.getValue(), cfg, stats, report, want);
      }
    }
    fp::WriteFingerprintFile(output.getValue(), fps);
    if (want) {
      fp::WriteFileAtomically(descriptors.getValue(), fp::FormatDescriptorFile(descs));
    }
    const double total = std::chrono::duration<double>(Clock::now() - t0).count();
    std::cerr << "fp-extract: " << (input.isSet() ? input.getValue() : images.getValue()) << " ("
              << stats.format << "): " << stats.inputs << (input.isSet() ? " frames" : " images")
              << " read, " << fps.size() << " fingerprints (" << stats.empty << " empty), "
              << stats.features << " features -> " << output.getValue() << "\n"
              << std::fixed << std::setprecision(3) << "fp-extract: time " << total << " s total, "
              << stats.extract_seconds << " s extraction ("
              << (fps.empty() ? 0.0 : 1000.0 * stats.extract_seconds / fps.size())
              << " ms per fingerprint)\n";
    return 0;
  } catch (const TCLAP::ArgException& e) {
    std::cerr << "fp-extract: " << e.argId() << ": " << e.error() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "fp-extract: " << e.what() << "\n";
  }
  return 1;
}
