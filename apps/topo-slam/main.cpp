// topo-slam: topological localization and mapping on a rawlog (paper §5).
// The options and the run: libfp/tools/src/topo_slam_app.cpp.
#include "fp/tools/apps.h"

int main(int argc, char** argv) {
  return fp::RunApp(*fp::MakeTopoSlamApp(), argc, argv);
}
