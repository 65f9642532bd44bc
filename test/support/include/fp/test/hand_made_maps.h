// Small topological maps made by hand: for the SLAM tests.
#pragma once

#include "fp/slam/topo_map.h"

namespace fp::test {

/// Three nodes (fingerprints "cccvvA", "bbGGvc", "AAcbnn") in a line, joined by two traversals
/// of 2 m straight ahead: 0 – 1 – 2.
TopoMap ThreeNodeLine();

}  // namespace fp::test
