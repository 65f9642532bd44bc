// Writing output files so that nothing already saved is lost: the content goes to a temporary
// file beside the target, which is renamed over the target only once it is complete.
#pragma once

#include <functional>
#include <string>

namespace fp {

/// Writes `content` to `path` atomically (temp file in the same folder + rename). Throws
/// fp::Error naming the path when the folder is missing or the write fails; the previous
/// file at `path`, if any, is then left untouched.
void WriteFileAtomically(const std::string& path, const std::string& content);

/// The same for a library that writes files itself (MRPT's scene and graph savers): `write`
/// writes the temp file whose path it is given and returns false (or throws) on failure, in
/// which case fp::Error "PATH: cannot write WHAT" is thrown and the previous file is kept.
void WriteFileAtomicallyWith(const std::string& path, const std::string& what,
                             const std::function<bool(const std::string& temp_path)>& write);

/// Reads a whole file; throws fp::Error naming the path when it cannot be opened.
std::string ReadWholeFile(const std::string& path);

}  // namespace fp
