// fp-simulate: rawlogs with ground truth from floor plans or CARMEN logs.
// The options and the run: libfp/tools/src/fp_simulate_app.cpp.
#include "fp/tools/apps.h"

int main(int argc, char** argv) {
  return fp::RunApp(*fp::MakeFpSimulateApp(), argc, argv);
}
