// fp-eval: place recognition as in the paper's Table 1, with the peer baselines.
// The options and the run: libfp/tools/src/fp_eval_app.cpp.
#include "fp/tools/apps.h"

int main(int argc, char** argv) {
  return fp::RunApp(*fp::MakeFpEvalApp(), argc, argv);
}
