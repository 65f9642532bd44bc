#include "fp/test/temp_paths.h"

#include <mrpt/system/filesystem.h>

namespace fp::test {

std::string TempPath(const std::string& name) {
  const std::string dir = mrpt::system::getTempFileName() + "_fpsim";
  mrpt::system::createDirectory(dir);
  return dir + "/" + name;
}

}  // namespace fp::test
