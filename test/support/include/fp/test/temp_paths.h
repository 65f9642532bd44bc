// Temporary files for the tests, each in a folder of its own, all under one folder per test
// process that is removed when the process exits: a ctest run leaves nothing in /tmp.
#pragma once

#include <string>

namespace fp::test {

/// `name` in a new temporary folder (created) under this process's temporary root ($TMPDIR or
/// /tmp, "fp_tests_XXXXXX"). The root and everything in it is removed at exit; with the
/// environment variable FP_KEEP_TEST_FILES set it is kept, and its path printed.
std::string TempPath(const std::string& name);

}  // namespace fp::test
