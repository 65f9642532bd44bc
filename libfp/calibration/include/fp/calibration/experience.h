// Experience for calibration.h: which features were there again when the robot passed the
// same place again. The passes of one place are in time order; each feature of a pass is
// aligned (global alignment with uncertainty, best rotation) with the next pass of the same
// place: it was re-observed when the alignment pairs it with a feature of the same symbol.
// Features without fitted bounds ('b', 'f', 'n') are not recorded.
//
// Passes are grouped into places either by label (a room or place id from a truth file) or by
// position: two fingerprints with poses closer than `same_place_radius` are the same place,
// provided at least `min_frames_apart` other fingerprints lie between them in the sequence
// (so that a pass is not "re-observed" by the very next frame of the same drive-by). The poses
// are the truth's when a truth file gave them, else the odometry's: a fingerprint without a
// pose (a rawlog's first frame, before any odometry) is no pass of any place.
//
// What the discriminative fit (discriminative_fit.h) learns from is experience too: the place of
// each fingerprint of a drive (PlacesByPose, or the truth's rooms) and the fingerprints' u as
// another uncertainty model would have extracted them (RecomputedUncertainty).
#pragma once

#include <string>
#include <vector>

#include "fp/calibration/calibration.h"
#include "fp/matching/cost_model.h"
#include "fp/model/fingerprint.h"
#include "fp/model/uncertainty.h"

namespace fp {

struct ExperienceOptions {
  enum class Association { kByLabel, kByPose };
  Association association = Association::kByLabel;
  double same_place_radius = 0.5;
  int min_frames_apart = 10;
};

/// Re-observation samples from a time-ordered sequence of fingerprints. Throws fp::Error when
/// associating by pose and no fingerprint has one.
std::vector<ReobservationSample> CollectExperience(const std::vector<Fingerprint>& sequence,
                                                   const ExperienceOptions& options,
                                                   const CostOptions& costs);

/// The experience split in time: the samples of the last `fraction` of the revisits (by the
/// revisiting pass's position in the sequence) are `held_out`, the others `fit`. Held out in
/// time rather than at random because neighbouring frames see nearly the same thing, so a
/// random split would score the fit on copies of its own data. Fraction 0: nothing held out.
void HoldOut(const std::vector<ReobservationSample>& samples, double fraction,
             std::vector<ReobservationSample>& fit, std::vector<ReobservationSample>& held_out);

/// The place of each fingerprint of a drive from its pose: the first fingerprint starts a
/// place; each later one joins the place whose first fingerprint lies within `radius` (the
/// nearest), or starts a new one. "" for a fingerprint without a pose.
std::vector<std::string> PlacesByPose(const std::vector<Fingerprint>& sequence, double radius);

/// The fingerprints' u recomputed from their extraction values under `model` (what extraction
/// with that model would have given): edges, hues, corners and segment ends through
/// ForFeature; a virtual feature 'f' moves by half its corner's change (its edge's value is
/// not kept); beacons and empty space keep theirs.
Fingerprint RecomputedUncertainty(const Fingerprint& f, const UncertaintyModel& before,
                                  const UncertaintyModel& after);

}  // namespace fp
