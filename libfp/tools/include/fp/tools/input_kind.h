// An input option's file checked for its kind (file_kind.h) before it is read: a file of another
// kind is one line that names what it is and what the option wants, with a hint at the tool or
// option that takes it, instead of the reader's internals.
#pragma once

#include <initializer_list>
#include <string>

#include "fp/common/file_kind.h"

namespace fp {

/// Throws fp::Error "PATH: FOUND; OPTION wants WANTED (HINT)" when the file at `path` is of a
/// known kind not among `accepted`. A file of unknown kind (too short, none of the kinds, not
/// there, not a regular file) and an empty path pass: the reader reports what it finds.
void RequireInputKind(const std::string& option, const std::string& path,
                      std::initializer_list<FileKind> accepted, const std::string& wanted);

}  // namespace fp
