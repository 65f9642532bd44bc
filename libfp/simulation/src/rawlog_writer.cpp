// Atomic rawlog writing (see the header).
#include "fp/simulation/rawlog_writer.h"

#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/serialization/CArchive.h>

#include "fp/common/error.h"
#include "fp/common/error_text.h"

namespace fp {

RawlogWriter::RawlogWriter(const std::string& path) : path_(path), file_(path) {
  out_ = std::make_unique<GzipOutputStream>(file_.write_path(), path, 6);
}

// The stream is closed before the PendingFile removes its temporary file.
RawlogWriter::~RawlogWriter() = default;

void RawlogWriter::Append(const mrpt::obs::CActionCollection& actions,
                          const mrpt::obs::CSensoryFrame& frame) {
  try {
    auto arch = mrpt::serialization::archiveFrom(*out_);
    arch << actions << frame;
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(path_ + ": writing the rawlog failed: " + OneLineMessage(e.what(), 200));
  }
  ++frames_;
}

void RawlogWriter::Commit(const std::vector<PendingFile*>& together) {
  out_->Close();
  std::vector<PendingFile*> all{&file_};
  all.insert(all.end(), together.begin(), together.end());
  PendingFile::CommitAll(all);
}

}  // namespace fp
