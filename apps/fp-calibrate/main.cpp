// fp-calibrate: the uncertainty bounds fitted from experience with Ceres (paper §3).
// The options and the run: libfp/tools/src/fp_calibrate_app.cpp.
#include "fp/tools/apps.h"

int main(int argc, char** argv) {
  return fp::RunApp(*fp::MakeFpCalibrateApp(), argc, argv);
}
