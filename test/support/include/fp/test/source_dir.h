// The checkout's root, for tests that read the project's own files (the apps' INI samples, the
// README, datasets/). One translation unit holds the path: a compile definition on every test
// would make each test object differ between two clones, and a fresh clone (CI's) would then
// miss the compiler cache for all of them.
#pragma once

#include <string>

namespace fp::test {

/// The project's source folder (absolute, no trailing '/').
std::string SourceDir();

}  // namespace fp::test
