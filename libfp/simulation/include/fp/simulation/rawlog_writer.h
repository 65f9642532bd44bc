// Writing MRPT rawlogs in the actions/sensory-frames format (docs/design.md "Data and evaluation"):
// a gzip stream of serialized CActionCollection / CSensoryFrame pairs, as RawLogViewer, rawlog-edit
// and MRPT's SLAM apps read them. The rawlog is a PendingFile (atomic_file.h): written to a
// temporary file beside the target and renamed over it only by Commit(), so a failed run never
// leaves a half-written rawlog under the final name (docs/design.md "Conventions"); a device or
// FIFO is written through. Every write and the final flush of the gzip stream are checked
// (gzip_stream.h), so a full disk is an error with nothing committed. The gzip header carries no
// time stamp, so equal content gives equal bytes.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "fp/common/atomic_file.h"
#include "fp/sensors/gzip_stream.h"

namespace mrpt::obs {
class CActionCollection;
class CSensoryFrame;
}  // namespace mrpt::obs

namespace fp {

class RawlogWriter {
 public:
  /// Creates the temporary file for `path`; throws fp::Error naming `path` if that fails.
  explicit RawlogWriter(const std::string& path);
  /// Removes the temporary file unless Commit() succeeded.
  ~RawlogWriter();
  RawlogWriter(const RawlogWriter&) = delete;
  RawlogWriter& operator=(const RawlogWriter&) = delete;

  /// Appends one action collection (may be empty: no odometry) and one sensory frame.
  void Append(const mrpt::obs::CActionCollection& actions, const mrpt::obs::CSensoryFrame& frame);
  /// Closes the stream (checked) and renames the temporary file to the target, together with
  /// `together` (outputs of the same run written already, e.g. the truth: all or none); throws
  /// fp::Error on failure, and then nothing is committed.
  void Commit(const std::vector<PendingFile*>& together = {});
  /// Number of sensory frames appended.
  std::size_t frames() const { return frames_; }

 private:
  std::string path_;
  PendingFile file_;
  std::unique_ptr<GzipOutputStream> out_;
  std::size_t frames_ = 0;
};

}  // namespace fp
