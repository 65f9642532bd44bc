// Ceres' own log lines kept off the tools' stderr. logging_type = SILENT stops the solvers'
// progress, but Ceres' internals still warn through glog ("Trying to extract roots from a
// constant polynomial", under glog's "Logging before InitGoogleLogging()" banner) when a fit
// has few samples. A tool's stderr holds its own lines only: glog is told to drop everything
// below FATAL. What a fit did is read from its Summary, never from those lines.
#pragma once

#include <glog/logging.h>

namespace fp {

inline void QuietSolverLog() {
  FLAGS_minloglevel = google::GLOG_FATAL;
}

}  // namespace fp
