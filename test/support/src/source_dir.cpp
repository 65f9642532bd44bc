#include "fp/test/source_dir.h"

namespace fp::test {

std::string SourceDir() {
  return FP_SOURCE_DIR;
}

}  // namespace fp::test
