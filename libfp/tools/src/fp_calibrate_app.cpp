// fp-calibrate: fits the uncertainty bounds of paper §3 from experience (passes through the same
// places) by maximum likelihood with Ceres, and writes them into a config the other tools read.
#include <iostream>

#include "fp/calibration/calibration_report.h"
#include "fp/calibration/experience.h"
#include "fp/common/atomic_file.h"
#include "fp/model/fingerprint_io.h"
#include "fp/pipeline/config.h"
#include "fp/pipeline/extraction_run.h"
#include "fp/tools/apps.h"

namespace fp {
namespace {

class FpCalibrateApp : public App {
 public:
  FpCalibrateApp()
      : App("fp-calibrate",
            "fp-calibrate: fits low/high (and optionally min/max) of the uncertainty model per "
            "feature type from experience: a rawlog with revisits (fingerprints are extracted "
            "at its place events, [extract]) or a time-ordered fingerprint file (.fp), in which "
            "places are passed more than once."),
        input_("i", "input", "Experience: a rawlog, or time-ordered fingerprints (.fp)", true, "",
               "EXPERIENCE.rawlog", cmd()),
        truth_("t", "truth", "Rawlog input: its ground truth (passes associated by true pose)",
               false, "", "T.truth", cmd()),
        config_("c", "config", "Base INI config", false, "", "BASE.ini", cmd()),
        output_("o", "output", "Calibrated INI config to write", true, "", "CALIBRATED.ini", cmd()),
        json_("", "json", "Write the report as JSON", false, "", "REPORT.json", cmd()),
        plot_("", "plot", "Write the fitted curves as PNG", false, "", "FIT.png", cmd()),
        fit_min_max_("", "fit-min-max", "Also fit min and max per type", cmd()),
        associate_("", "associate",
                   "Same place by 'label' or by 'pose' (within --radius); default: pose for a "
                   "rawlog (the truth pose, else odometry), label for a .fp file",
                   false, "", "label|pose", cmd()),
        radius_("", "radius", "Same-place radius for --associate pose (m)", false, 0.5, "M", cmd()),
        apart_("", "min-frames-apart", "--associate pose: frames between two passes", false, 10,
               "K", cmd()) {}

  void Run() override {
    const std::string& in = input_.getValue();
    const bool is_fp = in.size() >= 3 && in.compare(in.size() - 3, 3, ".fp") == 0;
    if (is_fp && truth_.isSet()) throw Error("--truth: only with a rawlog input");
    // Every output checked before the experience is read and fitted.
    for (const std::string& out : {output_.getValue(), json_.getValue(), plot_.getValue()}) {
      if (!out.empty()) CheckWritable(out);
    }
    const Config cfg = LoadConfig(config_.getValue());
    const ExperienceOptions eo = Association(is_fp);
    std::vector<Fingerprint> sequence;
    if (is_fp) {
      sequence = ReadFingerprintFile(in);
    } else {
      ExtractionStats stats;
      sequence = ExtractFromRawlog(in, truth_.getValue(), cfg, stats);
    }
    const auto samples = CollectExperience(sequence, eo, cfg.matching);
    std::cerr << "fp-calibrate: " << sequence.size() << " fingerprints, " << samples.size()
              << " re-observation samples\n";
    if (samples.empty()) {
      throw Error(in + ": no place is passed twice (check --associate), nothing to fit");
    }
    CalibrationOptions co;
    co.fit_min_max = fit_min_max_.getValue();
    std::vector<TypeCalibration> per_type;
    const UncertaintyModel calibrated = Calibrate(samples, cfg.uncertainty, co, &per_type);
    WriteFileAtomically(output_.getValue(), WithUncertainty(config_.getValue(), calibrated));
    std::cout << FormatCalibrationText(per_type);
    if (!json_.getValue().empty()) {
      WriteFileAtomically(json_.getValue(), FormatCalibrationJson(per_type));
    }
    if (!plot_.getValue().empty()) {
      WriteFileAtomically(plot_.getValue(), RenderCalibrationPng(per_type, samples));
    }
  }

 private:
  // How passes through the same place are found: by label or by pose (--associate).
  ExperienceOptions Association(bool is_fp) {
    ExperienceOptions eo;
    const std::string how =
        associate_.getValue().empty() ? (is_fp ? "label" : "pose") : associate_.getValue();
    if (how == "pose") {
      eo.association = ExperienceOptions::Association::kByPose;
    } else if (how != "label") {
      throw Error("--associate: '" + how + "' is neither label nor pose");
    }
    eo.same_place_radius = radius_.getValue();
    eo.min_frames_apart = apart_.getValue();
    return eo;
  }

  TCLAP::ValueArg<std::string> input_, truth_, config_, output_, json_, plot_;
  TCLAP::SwitchArg fit_min_max_;
  TCLAP::ValueArg<std::string> associate_;
  TCLAP::ValueArg<double> radius_;
  TCLAP::ValueArg<int> apart_;
};

}  // namespace

std::unique_ptr<App> MakeFpCalibrateApp() {
  return std::make_unique<FpCalibrateApp>();
}

}  // namespace fp
