// fp-calibrate: its command line over the calibration runs, which fit from experience into the
// base config (comments kept) that the other tools read: from a drive (pipeline/calibration_run.h)
// the uncertainty bounds of paper §3 and the bounds, alignment costs and τ discriminatively, with
// Ceres; from labelled photos (--images) or labelled fingerprints with their descriptors (-i .fp
// --descriptors; pipeline/colour_weight_run.h) the colour weight of the recommended recogniser.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "fp/common/atomic_file.h"
#include "fp/common/error.h"
#include "fp/pipeline/calibration_run.h"
#include "fp/pipeline/colour_weight_run.h"
#include "fp/report/calibration_report.h"
#include "fp/tools/apps.h"
#include "fp/tools/input_kind.h"

namespace fp {
namespace {

class FpCalibrateApp : public App {
 public:
  FpCalibrateApp()
      : App("fp-calibrate",
            "fp-calibrate: fits low/high (and optionally min/max) of the uncertainty model per "
            "feature type by the likelihood of re-observation, and the bounds, the alignment's "
            "costs and tau so that revisits are matched to their own place, from experience: a "
            "rawlog with revisits (fingerprints are extracted at its places, [extract]; poses "
            "from --truth, else the scan-matched odometry) or a time-ordered fingerprint file "
            "(.fp), in which places are passed more than once. With --images instead (or -i "
            "LABELLED.fp with --descriptors): labelled 360° photos, on which the colour weight of "
            "the recommended recogniser ([matching] colour_weight: fp-eval's headline row, "
            "fp-match's default) is fitted with each photo held out in turn."),
        input_("i", "input", "Experience: a rawlog, or time-ordered fingerprints (.fp)", false, "",
               "EXPERIENCE.rawlog"),
        images_("", "images",
                "Labelled 360° photos, a CSV as fp-extract --images reads (path,label[,x,y,phi]): "
                "fit the colour weight of the recommended recogniser on them, into -c's config "
                "(default: the photos' profile, apps/fp-extract/photos.ini); -i's options do not "
                "apply",
                false, "", "LIST.csv"),
        truth_("t", "truth", "Rawlog input: its ground truth (passes associated by true pose)",
               false, "", "T.truth", cmd()),
        config_("c", "config", "Base INI config", false, "", "BASE.ini", cmd()),
        output_("o", "output", "Calibrated INI config to write", true, "", "CALIBRATED.ini", cmd()),
        json_("", "json", "Write the report as JSON", false, "", "REPORT.json", cmd()),
        plot_("", "plot", "Write the fitted curves as PNG", false, "", "FIT.png", cmd()),
        descriptors_("", "descriptors",
                     "With -i LABELLED.fp: the fingerprints' descriptors (fp-extract "
                     "--descriptors); then the colour weight is fitted on them, as with --images, "
                     "into -c's config (default: the commented defaults), instead of the drive's "
                     "fits",
                     false, "", "D.desc", cmd()),
        fit_min_max_("", "fit-min-max", "Also fit min and max per type", cmd()),
        associate_("", "associate",
                   "Same place by 'label' or by 'pose' (within --radius); default: pose for a "
                   "rawlog (the truth pose, else odometry), label for a .fp file",
                   false, "", "label|pose", cmd()),
        radius_("", "radius", "Same-place radius for --associate pose (m)", false, 0.5, "M", cmd()),
        apart_("", "min-frames-apart",
               "--associate pose and the new-place fit: frames between two passes", false, 10, "K",
               cmd()),
        fit_("", "fit",
             "What to fit: 'likelihood' (u predicts re-observation), 'recognition' (bounds, "
             "costs and tau so that revisits are matched to their own place, then the "
             "likelihood of a new place), or 'both' (recognition's keys win); the recognition "
             "fit is written only when it recognises more held-out revisits than the base",
             false, "both", "likelihood|recognition|both", cmd()),
        place_radius_(
            "", "place-radius",
            "Recognition fit without labels, and the new-place fit: one place per this radius (m)",
            false, 2.0, "M", cmd()),
        iterations_("", "iterations", "Recognition fit: at most this many solver iterations", false,
                    25, "N", cmd()),
        hold_out_("", "hold-out",
                  "Share of the revisits (the last ones in time) kept out of the fit and scored "
                  "apart, in [0, 0.9]",
                  false, 0.25, "F", cmd()),
        heading_window_("", "heading-window",
                        "Recognition fit: the robot's heading will be known to within +-DEG "
                        "(fp-eval --heading-window): the fit matches within it too, from the "
                        "fingerprints' poses (default: all rotations)",
                        false, -1.0, "DEG", cmd()) {
    SetExample(
        "fp-calibrate -i out/tour.rawlog -t out/tour.truth -o out/calibrated.ini --json "
        "out/calibration.json --plot out/calibration.png");
    cmd().xorAdd(input_, images_);
  }

  void Run() override {
    // The command line first, before any file is read or made.
    RequirePath("--output", output_.getValue());
    if (json_.isSet()) RequirePath("--json", json_.getValue());
    if (plot_.isSet()) RequirePath("--plot", plot_.getValue());
    RequireOption(radius_.getValue() > 0, "--radius", radius_.getValue(), "> 0 (m)");
    RequireOption(place_radius_.getValue() > 0, "--place-radius", place_radius_.getValue(),
                  "> 0 (m)");
    RequireOption(apart_.getValue() >= 0, "--min-frames-apart", apart_.getValue(), ">= 0");
    RequireOption(iterations_.getValue() >= 1, "--iterations", iterations_.getValue(), ">= 1");
    RequireOption(hold_out_.getValue() >= 0.0 && hold_out_.getValue() <= 0.9, "--hold-out",
                  hold_out_.getValue(), "in [0, 0.9]");
    const std::string& fit = fit_.getValue();
    if (fit != "likelihood" && fit != "recognition" && fit != "both") {
      throw UsageError("--fit '" + fit + "': use likelihood, recognition or both");
    }
    const std::string& associate = associate_.getValue();
    if (associate_.isSet() && associate != "label" && associate != "pose") {
      throw UsageError("--associate '" + associate + "': use label or pose");
    }
    if (heading_window_.isSet()) {
      HeadingWindowRadians("--heading-window", heading_window_.getValue());  // in range
    }
    // The calibrated config may replace its base (-c): that is read whole before the fit.
    RefuseSameFiles({{"--input", input_.getValue(), ""},
                     {"--truth", truth_.getValue(), ""},
                     {"--config", config_.getValue(), ""},
                     {"--images", images_.getValue(), ""},
                     {"--descriptors", descriptors_.getValue(), ""}},
                    {{"--output", output_.getValue(), "--config"},
                     {"--json", json_.getValue(), ""},
                     {"--plot", plot_.getValue(), ""}});
    // Each input is what its option reads, told by its first bytes (input_kind.h).
    RequireInputKind("--input", input_.getValue(),
                     {FileKind::kRawlog, FileKind::kGzip, FileKind::kFingerprints},
                     "a rawlog or a fingerprint file");
    RequireInputKind("--images", images_.getValue(), {FileKind::kPhotoList}, "a CSV photo list");
    RequireInputKind("--truth", truth_.getValue(), {FileKind::kGroundTruth}, "a ground truth");
    RequireInputKind("--config", config_.getValue(), {FileKind::kIni}, "an INI config");
    RequireInputKind("--descriptors", descriptors_.getValue(), {FileKind::kDescriptors},
                     "a descriptor file");
    if (images_.isSet() || descriptors_.isSet()) {
      RunColourWeight();
      return;
    }
    // Every output checked before the experience is read and fitted.
    for (const std::string& out : {output_.getValue(), json_.getValue(), plot_.getValue()}) {
      if (!out.empty()) CheckWritable(out);
    }
    CalibrationRunOptions o;
    o.experience = input_.getValue();
    o.truth = truth_.getValue();
    o.base_config = config_.getValue();
    o.fit_min_max = fit_min_max_.getValue();
    o.associate = associate_.getValue();
    o.radius = radius_.getValue();
    o.min_frames_apart = apart_.getValue();
    o.fit = fit_.getValue();
    o.place_radius = place_radius_.getValue();
    o.iterations = iterations_.getValue();
    o.hold_out = hold_out_.getValue();
    CheckCalibrationRunOptions(o);
    if (heading_window_.isSet()) {
      HeadingWindowRadians("--heading-window", heading_window_.getValue());  // in range
      o.heading_window_deg = heading_window_.getValue();
    }
    const CalibrationRunResult r = RunCalibration(
        o, [](const std::string& line) { std::cerr << "fp-calibrate: " << line << "\n"; });
    // The outputs are committed together: all written and flushed first, so that a failure
    // (a full disk, the plot) commits none of them.
    std::vector<std::unique_ptr<PendingFile>> files;
    const auto pending = [&files](const std::string& path) -> PendingFile& {
      files.push_back(std::make_unique<PendingFile>(path));
      return *files.back();
    };
    pending(output_.getValue()).Write(r.config);
    if (!json_.getValue().empty()) pending(json_.getValue()).Write(r.json);
    if (!plot_.getValue().empty()) {
      pending(plot_.getValue()).Write(RenderCalibrationPng(r.per_type, r.samples, r.fits));
    }
    std::vector<PendingFile*> all;
    for (const auto& f : files) all.push_back(f.get());
    PendingFile::CommitAll(all);
    std::cout << r.text;
  }

 private:
  // --images, or -i LABELLED.fp --descriptors: the colour weight fitted on labelled places
  // (colour_weight_run.h).
  void RunColourWeight() {
    if (descriptors_.isSet() && images_.isSet()) {
      throw Error("--descriptors: only with -i LABELLED.fp (--images computes its own)");
    }
    if (descriptors_.isSet() && !IsFingerprintFile(input_.getValue())) {
      throw Error("--descriptors: only with a fingerprint file (-i LABELLED.fp), not '" +
                  input_.getValue() + "'");
    }
    // The drive fits' options; given here they would be silently ignored.
    for (const TCLAP::Arg* a : std::initializer_list<const TCLAP::Arg*>{
             &truth_, &plot_, &fit_min_max_, &associate_, &radius_, &apart_, &fit_, &place_radius_,
             &iterations_, &hold_out_, &heading_window_}) {
      if (a->isSet()) {
        throw Error("--" + a->getName() +
                    ": only for a drive's fits (the colour weight has none: --images, "
                    "--descriptors)");
      }
    }
    for (const std::string& out : {output_.getValue(), json_.getValue()}) {
      if (!out.empty()) CheckWritable(out);
    }
    ColourWeightRunOptions o;
    o.images = images_.getValue();
    if (descriptors_.isSet()) {
      o.fingerprints = input_.getValue();
      o.descriptors = descriptors_.getValue();
    }
    o.base_config = config_.getValue();
    const ColourWeightRunResult r = RunColourWeightCalibration(
        o, [](const std::string& line) { std::cerr << "fp-calibrate: " << line << "\n"; });
    WriteFileAtomically(output_.getValue(), r.config);
    std::cout << r.text;
    if (!json_.getValue().empty()) WriteFileAtomically(json_.getValue(), r.json);
  }

  static bool IsFingerprintFile(const std::string& path) {
    return path.size() >= 3 && path.compare(path.size() - 3, 3, ".fp") == 0;
  }

  TCLAP::ValueArg<std::string> input_, images_, truth_, config_, output_, json_, plot_,
      descriptors_;
  TCLAP::SwitchArg fit_min_max_;
  TCLAP::ValueArg<std::string> associate_;
  TCLAP::ValueArg<double> radius_;
  TCLAP::ValueArg<int> apart_;
  TCLAP::ValueArg<std::string> fit_;
  TCLAP::ValueArg<double> place_radius_;
  TCLAP::ValueArg<int> iterations_;
  TCLAP::ValueArg<double> hold_out_;
  TCLAP::ValueArg<double> heading_window_;
};

}  // namespace

std::unique_ptr<App> MakeFpCalibrateApp() {
  return std::make_unique<FpCalibrateApp>();
}

}  // namespace fp
