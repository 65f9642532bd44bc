// Your own 360° photos as a drive topo-slam can map (fp-simulate --photos): a photo list with
// poses (sensors/image_list.h: `path,label,x,y,phi`, in the order they were taken) replayed as
// an actions/sensory-frames rawlog — one frame per photo, its CAMERA_PANO image embedded
// (CObservationImage), the odometry the increment between consecutive poses (exact: the
// poses are the user's, no noise is added) — and, optionally, the poses as its truth (room:
// the label's index in order of first appearance, place: the photo's index). Frames are stamped
// a second apart from a fixed epoch, so equal lists give identical outputs.
#pragma once

#include <string>

#include "fp/simulation/simulation.h"

namespace fp {

/// Replays the photos of `list` into the rawlog `output` (and `truth`, unless empty), both
/// written atomically. Throws fp::Error naming the list and line of a photo without a pose or
/// whose image cannot be read, and the output when it cannot be written.
SimulationSummary ReplayPhotos(const std::string& list, const std::string& output,
                               const std::string& truth, const SimulatorConfig& config,
                               const ProgressFn& progress = {});

}  // namespace fp
