#include "fp/test/hand_made_maps.h"

namespace fp::test {

TopoMap ThreeNodeLine() {
  TopoMap map;
  for (const char* s : {"cccvvA", "bbGGvc", "AAcbnn"}) {
    MapNode n;
    n.fingerprint = PackedFingerprint(FingerprintFromSymbols(s));
    map.AddNode(n);
  }
  map.AddTraversal(0, 1, {2.0, 0.0, 0.0});
  map.AddTraversal(1, 2, {2.0, 0.0, 0.0});
  return map;
}

}  // namespace fp::test
