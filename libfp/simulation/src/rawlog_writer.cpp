// Atomic rawlog writing (see the header).
#include "fp/simulation/rawlog_writer.h"

#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/serialization/CArchive.h>

#include <cstdio>

#include "fp/common/error.h"

namespace fp {

RawlogWriter::RawlogWriter(const std::string& path) : path_(path), temp_(path + ".tmp") {
  out_ = std::make_unique<mrpt::io::CFileGZOutputStream>();
  std::string why;
  if (!out_->open(temp_, 6, why)) {
    throw Error(path + ": cannot write the rawlog (" + (why.empty() ? "open failed" : why) + ")");
  }
}

RawlogWriter::~RawlogWriter() {
  if (!committed_) {
    out_.reset();
    std::remove(temp_.c_str());
  }
}

void RawlogWriter::Append(const mrpt::obs::CActionCollection& actions,
                          const mrpt::obs::CSensoryFrame& frame) {
  try {
    auto arch = mrpt::serialization::archiveFrom(*out_);
    arch << actions << frame;
  } catch (const std::exception& e) {
    throw Error(path_ + ": writing the rawlog failed: " + e.what());
  }
  ++frames_;
}

void RawlogWriter::Commit() {
  out_->close();
  if (std::rename(temp_.c_str(), path_.c_str()) != 0) {
    throw Error(path_ + ": cannot rename " + temp_ + " to the rawlog");
  }
  committed_ = true;
}

}  // namespace fp
