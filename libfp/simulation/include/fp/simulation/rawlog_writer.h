// Writing MRPT rawlogs in the actions/sensory-frames format (docs/design.md "Data and evaluation"):
// a gzip stream of serialized CActionCollection / CSensoryFrame pairs, as RawLogViewer, rawlog-edit
// and MRPT's SLAM apps read them. The rawlog is written to a temporary file beside the target and
// renamed over it only by Commit(), so a failed run never leaves a half-written rawlog under the
// final name (docs/design.md "Conventions"). The gzip header carries no time stamp, so equal
// content gives equal bytes.
#pragma once

#include <memory>
#include <string>

namespace mrpt::io {
class CFileGZOutputStream;
}
namespace mrpt::obs {
class CActionCollection;
class CSensoryFrame;
}  // namespace mrpt::obs

namespace fp {

class RawlogWriter {
 public:
  /// Opens `<path>.tmp` for writing; throws fp::Error naming `path` if that fails.
  explicit RawlogWriter(const std::string& path);
  /// Removes the temporary file unless Commit() succeeded.
  ~RawlogWriter();
  RawlogWriter(const RawlogWriter&) = delete;
  RawlogWriter& operator=(const RawlogWriter&) = delete;

  /// Appends one action collection (may be empty: no odometry) and one sensory frame.
  void Append(const mrpt::obs::CActionCollection& actions, const mrpt::obs::CSensoryFrame& frame);
  /// Closes the stream and renames the temporary file to the target; throws fp::Error on failure.
  void Commit();
  /// Number of sensory frames appended.
  std::size_t frames() const { return frames_; }

 private:
  std::string path_;
  std::string temp_;
  std::unique_ptr<mrpt::io::CFileGZOutputStream> out_;
  std::size_t frames_ = 0;
  bool committed_ = false;
};

}  // namespace fp
