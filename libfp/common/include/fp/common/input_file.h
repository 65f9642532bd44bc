// What an input path must be before it is opened: a regular file. A directory opens as an empty
// stream on Linux ("read error after line 0") and a FIFO blocks the reader until someone writes
// to it, so both are refused up front with a message that says what the path is.
#pragma once

#include <string>

namespace fp {

/// Throws fp::Error "PATH: WHAT not found", "PATH: is a directory, not WHAT" or "PATH: is a
/// FIFO (a device, a socket), not a regular file: WHAT must be a file" unless `path` names a
/// regular file (a symlink to one counts). `what` names the expected content ("rawlog file").
void RequireRegularFile(const std::string& path, const std::string& what);

}  // namespace fp
