// fp-extract: fingerprints from real sensor data (paper §2). Either a rawlog (both MRPT
// formats; laser corners, segment ends and beacons, camera edges and hue patches, fused) with
// one fingerprint per sensory frame or per place event, or a CSV list of 360° photos (one
// vision-only fingerprint each; fp/pipeline/extraction_run.h).
#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <optional>
#include <vector>

#include "fp/common/atomic_file.h"
#include "fp/evaluation/sift_descriptors.h"
#include "fp/model/fingerprint_io.h"
#include "fp/pipeline/config.h"
#include "fp/pipeline/extraction_run.h"
#include "fp/tools/apps.h"
#include "fp/tools/input_kind.h"

namespace fp {
namespace {

using Clock = std::chrono::steady_clock;

// Progress on a terminal's stderr, at most twice a second.
class Progress {
 public:
  void operator()(double fraction, std::size_t fingerprints) {
    const auto now = Clock::now();
    if (!show_ || now - last_ < std::chrono::milliseconds(500)) return;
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
  bool show_ = ShowProgress();
  bool shown_ = false;
};

class FpExtractApp : public App {
 public:
  FpExtractApp()
      : App("fp-extract",
            "fp-extract: fingerprints (paper §2) from a rawlog (laser + camera, one per sensory "
            "frame or per place event) or from a CSV list of 360° photos (vision only)."),
        input_("i", "input", "Input rawlog (either MRPT format)", false, "", "IN.rawlog"),
        images_("", "images", "CSV of 360° equirectangular photos: path,label[,x,y,phi]", false, "",
                "LIST.csv"),
        truth_("t", "truth",
               "Ground truth (one record per sensory frame): label room_<id> and pose of each "
               "fingerprint",
               false, "", "IN.truth", cmd()),
        config_("c", "config",
                "INI config ([extract] [rawlog] [laser] [panorama] [camera] [fingerprint] "
                "[uncertainty]); with --images over apps/fp-extract/photos.ini, compiled in",
                false, "", "CONFIG.ini", cmd()),
        output_("o", "output", "Output fingerprint file", true, "", "OUT.fp", cmd()),
        descriptors_("", "descriptors",
                     "Also write the peer baselines' descriptors (colour and range histograms, "
                     "Fourier signature; the SIFT descriptors of the bag of words beside it, "
                     "OUT.desc.sift.yml.gz) for fp-eval",
                     false, "", "OUT.desc", cmd()) {
    SetExample(
        "fp-extract -i out/places.rawlog -t out/places.truth -o out/places.fp --descriptors "
        "out/places.desc");
    cmd().xorAdd(input_, images_);
  }

  void Run() override {
    const auto t0 = Clock::now();
    RequirePath("--output", output_.getValue());
    if (descriptors_.isSet()) RequirePath("--descriptors", descriptors_.getValue());
    const std::string sift =
        descriptors_.getValue().empty() ? "" : SiftFileFor(descriptors_.getValue());
    RefuseSameFiles({{"--input", input_.getValue(), ""},
                     {"--images", images_.getValue(), ""},
                     {"--truth", truth_.getValue(), ""},
                     {"--config", config_.getValue(), ""}},
                    {{"--output", output_.getValue(), ""},
                     {"--descriptors", descriptors_.getValue(), ""},
                     {"--descriptors (its SIFT file)", sift, ""}});
    // Each input is what its option reads, told by its first bytes (input_kind.h).
    RequireInputKind("--input", input_.getValue(), {FileKind::kRawlog, FileKind::kGzip},
                     "a rawlog");
    RequireInputKind("--images", images_.getValue(), {FileKind::kPhotoList}, "a CSV photo list");
    RequireInputKind("--truth", truth_.getValue(), {FileKind::kGroundTruth}, "a ground truth");
    RequireInputKind("--config", config_.getValue(), {FileKind::kIni}, "an INI config");
    // Every output checked before the extraction, which may take long.
    CheckWritable(output_.getValue());
    if (!descriptors_.getValue().empty()) CheckWritable(descriptors_.getValue());
    // Photos start from the profile for real photos, not from the robot camera's defaults
    // (config.h PhotosProfile; -c's keys override it).
    const Config cfg =
        LoadConfigOver(config_.getValue(), images_.isSet() ? PhotosProfile() : Config());
    ExtractionStats stats;
    std::vector<Fingerprint> fps;
    std::vector<PlaceDescriptor> descs;
    auto* want = descriptors_.getValue().empty() ? nullptr : &descs;
    {
      Progress progress;
      const auto report = [&progress](double f, std::size_t n) { progress(f, n); };
      if (input_.isSet()) {
        fps = ExtractFromRawlog(input_.getValue(), truth_.getValue(), cfg, stats, report, want);
      } else {
        if (truth_.isSet()) throw Error("--truth: only with -i (a CSV carries its labels)");
        fps = ExtractFromImageList(images_.getValue(), cfg, stats, report, want);
      }
    }
    // The outputs are committed together: all written and flushed first, so that a failure
    // (a full disk) commits none of them.
    PendingFile fp_file(output_.getValue());
    fp_file.Write(FormatFingerprintFile(fps));
    std::vector<PendingFile*> all = {&fp_file};
    std::optional<PendingFile> desc_file, sift_file;
    if (want) {
      desc_file.emplace(descriptors_.getValue());
      desc_file->Write(FormatDescriptorFile(descs));
      all.push_back(&*desc_file);
      // The bag-of-words baseline's SIFT descriptors, too many for the text file: beside it.
      if (std::any_of(descs.begin(), descs.end(), [](const auto& d) { return !d.sift.empty(); })) {
        sift_file.emplace(sift);
        sift_file->Write(FormatSiftFile(descs));
        all.push_back(&*sift_file);
      }
    }
    PendingFile::CommitAll(all);
    Summarize(stats, fps.size(), std::chrono::duration<double>(Clock::now() - t0).count());
  }

 private:
  void Summarize(const ExtractionStats& stats, std::size_t fingerprints, double total) {
    std::cerr << "fp-extract: " << (input_.isSet() ? input_.getValue() : images_.getValue()) << " ("
              << stats.format << "): " << stats.inputs << (input_.isSet() ? " frames" : " images")
              << " read, " << fingerprints << " fingerprints (" << stats.empty << " empty), "
              << stats.features << " features -> " << output_.getValue() << "\n"
              << std::fixed << std::setprecision(3) << "fp-extract: time " << total << " s total, "
              << stats.extract_seconds << " s extraction ("
              << (fingerprints == 0 ? 0.0 : 1000.0 * stats.extract_seconds / fingerprints)
              << " ms per fingerprint)\n";
    if (stats.ranges_dropped > 0) {
      std::cerr << "fp-extract: warning: " << stats.ranges_dropped
                << " laser ranges dropped as read (not finite, negative or too far)\n";
    }
  }

  TCLAP::ValueArg<std::string> input_, images_, truth_, config_, output_, descriptors_;
};

}  // namespace

std::unique_ptr<App> MakeFpExtractApp() {
  return std::make_unique<FpExtractApp>();
}

}  // namespace fp
