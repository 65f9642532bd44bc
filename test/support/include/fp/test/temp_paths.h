// Temporary files for the tests, each in a folder of its own.
#pragma once

#include <string>

namespace fp::test {

/// `name` in a new temporary folder (created; MRPT's temporary name with "_fpsim" appended).
std::string TempPath(const std::string& name);

}  // namespace fp::test
