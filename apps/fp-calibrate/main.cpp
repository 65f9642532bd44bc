// fp-calibrate: fits the uncertainty bounds of paper §3 from experience (passes through the same
// places) by maximum likelihood with Ceres, and writes them into a config the other tools read.
// Thin: parse, load, call libfp, report.
#include <mrpt/3rdparty/tclap/CmdLine.h>
#include <mrpt/config/CConfigFileMemory.h>

#include <iostream>

#include "fp/calibration/calibration_report.h"
#include "fp/calibration/experience.h"
#include "fp/common/atomic_file.h"
#include "fp/common/error.h"
#include "fp/model/fingerprint_io.h"
#include "fp/pipeline/config.h"
#include "fp/pipeline/extraction_run.h"

int main(int argc, char** argv) {
  try {
    TCLAP::CmdLine cmd(
        "fp-calibrate: fits low/high (and optionally min/max) of the uncertainty model per "
        "feature type from experience: a rawlog with revisits (fingerprints are extracted at "
        "its place events, [extract]) or a time-ordered fingerprint file (.fp), in which places "
        "are passed more than once.",
        ' ', "0.1");
    TCLAP::ValueArg<std::string> input("i", "input",
                                       "Experience: a rawlog, or time-ordered fingerprints (.fp)",
                                       true, "", "EXPERIENCE.rawlog", cmd);
    TCLAP::ValueArg<std::string> truth(
        "t", "truth", "Rawlog input: its ground truth (passes associated by true pose)", false, "",
        "T.truth", cmd);
    TCLAP::ValueArg<std::string> config("c", "config", "Base INI config", false, "", "BASE.ini",
                                        cmd);
    TCLAP::ValueArg<std::string> output("o", "output", "Calibrated INI config to write", true, "",
                                        "CALIBRATED.ini", cmd);
    TCLAP::ValueArg<std::string> json("", "json", "Write the report as JSON", false, "",
                                      "REPORT.json", cmd);
    TCLAP::ValueArg<std::string> plot("", "plot", "Write the fitted curves as PNG", false, "",
                                      "FIT.png", cmd);
    TCLAP::SwitchArg fit_min_max("", "fit-min-max", "Also fit min and max per type", cmd);
    TCLAP::ValueArg<std::string> associate(
        "", "associate",
        "Same place by 'label' or by 'pose' (within --radius); default: pose for a rawlog (the "
        "truth pose, else odometry), label for a .fp file",
        false, "", "label|pose", cmd);
    TCLAP::ValueArg<double> radius("", "radius", "Same-place radius for --associate pose (m)",
                                   false, 0.5, "M", cmd);
    TCLAP::ValueArg<int> apart("", "min-frames-apart",
                               "--associate pose: frames between two passes", false, 10, "K", cmd);
    cmd.parse(argc, argv);

    const std::string& in = input.getValue();
    const bool is_fp = in.size() >= 3 && in.compare(in.size() - 3, 3, ".fp") == 0;
    if (is_fp && truth.isSet()) throw fp::Error("--truth: only with a rawlog input");
    const fp::Config cfg = fp::LoadConfig(config.getValue());
    fp::ExperienceOptions eo;
    const std::string how =
        associate.getValue().empty() ? (is_fp ? "label" : "pose") : associate.getValue();
    if (how == "pose") {
      eo.association = fp::ExperienceOptions::Association::kByPose;
    } else if (how != "label") {
      throw fp::Error("--associate: '" + how + "' is neither label nor pose");
    }
    eo.same_place_radius = radius.getValue();
    eo.min_frames_apart = apart.getValue();
    std::vector<fp::Fingerprint> sequence;
    if (is_fp) {
      sequence = fp::ReadFingerprintFile(in);
    } else {
      fp::ExtractionStats stats;
      sequence = fp::ExtractFromRawlog(in, truth.getValue(), cfg, stats);
    }
    const auto samples = fp::CollectExperience(sequence, eo, cfg.matching);
    std::cerr << "fp-calibrate: " << sequence.size() << " fingerprints, " << samples.size()
              << " re-observation samples\n";
    if (samples.empty()) {
      throw fp::Error(in + ": no place is passed twice (check --associate), nothing to fit");
    }
    fp::CalibrationOptions co;
    co.fit_min_max = fit_min_max.getValue();
    std::vector<fp::TypeCalibration> per_type;
    const fp::UncertaintyModel calibrated = fp::Calibrate(samples, cfg.uncertainty, co, &per_type);

    // The base config with its [uncertainty] section replaced (the whole default config when
    // there is no base), so the other sections the user set are kept.
    mrpt::config::CConfigFileMemory ini;
    if (!config.getValue().empty()) {
      ini.setContent(fp::ReadWholeFile(config.getValue()));
    } else {
      ini.setContent(fp::FormatConfig(cfg));
    }
    calibrated.saveToConfigFile(ini, fp::UncertaintyModel::kSection);
    std::string content;
    ini.getContent(content);
    fp::WriteFileAtomically(output.getValue(), content);

    std::cout << fp::FormatCalibrationText(per_type);
    if (!json.getValue().empty()) {
      fp::WriteFileAtomically(json.getValue(), fp::FormatCalibrationJson(per_type));
    }
    if (!plot.getValue().empty()) {
      fp::WriteFileAtomically(plot.getValue(), fp::RenderCalibrationPng(per_type, samples));
    }
    return 0;
  } catch (const TCLAP::ArgException& e) {
    std::cerr << "fp-calibrate: " << e.argId() << ": " << e.error() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "fp-calibrate: " << e.what() << "\n";
  }
  return 1;
}
