// fp-extract: fingerprints from a rawlog or from 360° photos (paper §2).
// The options and the run: libfp/tools/src/fp_extract_app.cpp.
#include "fp/tools/apps.h"

int main(int argc, char** argv) {
  return fp::RunApp(*fp::MakeFpExtractApp(), argc, argv);
}
