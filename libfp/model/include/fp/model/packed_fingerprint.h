// A fingerprint kept in one compact block of bytes: how a map holds its nodes' fingerprints. A map
// reads a node's features only when it updates or writes that node (matching reads the matcher's
// own layout, map_matcher.h), yet as objects they take 40 bytes a feature plus the Fingerprint's
// 120 in place: at 100,000 nodes most of a node's memory (docs/results.md "Memory per node").
// Packed, a feature takes 25 bytes (its symbol and its three doubles, bit for bit) and an
// appearance its floats; Unpack gives back the same Fingerprint (operator== holds), id, label and
// pose included. Trade-off: reading a node's fingerprint costs an unpacking, so it is for data read
// rarely, not for the fingerprints of every event.
#pragma once

#include <cstddef>
#include <vector>

#include "fp/model/fingerprint.h"

namespace fp {

class PackedFingerprint {
 public:
  /// An empty fingerprint (no id, label, pose or features); a moved-from one reads as empty too.
  PackedFingerprint();
  explicit PackedFingerprint(const Fingerprint& fingerprint);

  /// The fingerprint, as it was packed.
  Fingerprint Unpack() const;
  /// Its number of features, without unpacking.
  std::size_t size() const;
  /// Bytes held on the heap (the block's capacity).
  std::size_t heap_bytes() const { return bytes_.capacity(); }

  friend bool operator==(const PackedFingerprint& a, const PackedFingerprint& b) {
    return a.bytes_ == b.bytes_;
  }
  friend bool operator!=(const PackedFingerprint& a, const PackedFingerprint& b) {
    return !(a == b);
  }

 private:
  // The layout (native byte order; it never leaves the process: files hold the .fp text):
  //   u32 features n, u32 id length, id, u32 label length, label, u8 has pose [3 doubles],
  //   n symbols, n u, n bearings, n values (doubles), u8 any appearance
  //   [per feature: u8 count, count floats].
  std::vector<unsigned char> bytes_;
};

}  // namespace fp
