// fp-match: the reference fingerprints ranked for each query (paper §4).
// The options and the run: libfp/tools/src/fp_match_app.cpp.
#include "fp/tools/apps.h"

int main(int argc, char** argv) {
  return fp::RunApp(*fp::MakeFpMatchApp(), argc, argv);
}
