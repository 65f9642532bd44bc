// A whole extraction run, as fp-extract does it (so that a test can drive it): every place of a
// rawlog, or every photo of a CSV list, to fingerprints (paper §2), with the place's label and
// pose from the ground truth, the odometry or the CSV, and timing figures.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "fp/evaluation/place_descriptor.h"
#include "fp/model/fingerprint.h"
#include "fp/pipeline/config.h"

namespace fp {

struct ExtractionStats {
  std::size_t inputs = 0;          ///< frames (rawlog) or images (CSV) read
  std::size_t empty = 0;           ///< fingerprints without any feature (written unless skip_empty)
  std::size_t features = 0;        ///< features in all fingerprints written
  double extract_seconds = 0;      ///< time spent in feature extraction and fusion only
  std::string format;              ///< "actions/sensory-frames", "observations-only" or "images"
  std::size_t ranges_dropped = 0;  ///< laser ranges made invalid (RawlogReader::ranges_dropped)
};

/// Where a rawlog's fingerprint poses come from without a truth file: the wheel odometry as
/// the log has it (fp-extract), or refined by scan matching ([scan_odometry], scan_odometry.h,
/// as topo-slam drives) — wheel odometry drifts metres over a tour, too far to tell which
/// passes are of the same place.
enum class OdometrySource { kWheel, kScanMatched };

/// Called now and then with the fraction done in [0, 1] and the fingerprints so far.
using ProgressCallback = std::function<void(double fraction, std::size_t fingerprints)>;

/// Fingerprints of the places of a rawlog (one per frame or per place event, [extract]). With
/// a truth file (one record per sensory frame, in rawlog order; fp/truth_io.h) the label is
/// "room_<id>" (empty for room -1) and the pose the truth pose; without, the pose is the
/// odometry (when the log has any; `odometry` says which). The id is the frame index. Throws
/// fp::Error naming the file for a missing/corrupt rawlog, a bad truth file or one with fewer
/// records than frames. With `descriptors`, also the peer baselines' descriptors of every place
/// written (same id and label; place_descriptor.h).
std::vector<Fingerprint> ExtractFromRawlog(const std::string& rawlog_path,
                                           const std::string& truth_path, const Config& config,
                                           ExtractionStats& stats,
                                           const ProgressCallback& progress = {},
                                           std::vector<PlaceDescriptor>* descriptors = nullptr,
                                           OdometrySource odometry = OdometrySource::kWheel);

/// Vision-only fingerprints of the photos of a CSV list (fp/image_list.h), id = entry index,
/// label and pose from the CSV. Throws fp::Error "CSV:LINE: ..." for a missing or unreadable
/// image or one that is not a panorama of the configured projection (e.g. not 2:1).
std::vector<Fingerprint> ExtractFromImageList(const std::string& csv_path, const Config& config,
                                              ExtractionStats& stats,
                                              const ProgressCallback& progress = {},
                                              std::vector<PlaceDescriptor>* descriptors = nullptr);

}  // namespace fp
