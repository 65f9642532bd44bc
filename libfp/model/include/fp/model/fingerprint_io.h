// The text codec of fingerprints: one fingerprint per line, readable, diffable and exact.
//
//   # comment lines and blank lines are ignored
//   id=q07 label=office_3 pose=1.25,3.5,0 symbols=cbn u=0.9,0.99,0.33 bearing=0.1,0.52,1.9
//   value=2.5,180,0.52
//
// Fields are `key=value` separated by blanks, in any order. `symbols` is the symbol string;
// `u`, `bearing` (radians in [0, 2π), non-decreasing) and `value` are comma-separated lists
// with one number per symbol. `id`, `label`, `pose` (x,y,phi) and `value` are optional
// (value defaults to 0); an empty fingerprint is `symbols=` with empty lists. In `id` and
// `label`, blanks, '%' and '=' are written as %XX. Numbers are written in the shortest form
// that reads back to the same double, so ParseFingerprint(FormatFingerprint(f)) == f.
#pragma once

#include <cstddef>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

#include "fp/model/fingerprint.h"

namespace fp {

/// The most features a fingerprint read from a file may have: matching is cubic in the length (all
/// rotations of a global alignment), and this is the length at which a pair still takes seconds
/// with every matcher (docs/results.md "Matching costs"). The extraction gives a few dozen, at most
/// ~400 with the finest empty-space step.
inline constexpr std::size_t kMaxFingerprintFeatures = 1024;

/// One line (no trailing newline) for `fingerprint`.
std::string FormatFingerprint(const Fingerprint& fingerprint);

/// Parses one record line. Throws fp::Error "file:line: reason" on a malformed line.
Fingerprint ParseFingerprint(std::string_view line, const std::string& file = "<string>",
                             std::size_t line_number = 1);

/// Reads every fingerprint of a stream; `name` is used in error messages. With `line_numbers`,
/// also each fingerprint's line (1-based, counting comment and blank lines), for reports that
/// point at the record.
std::vector<Fingerprint> ReadFingerprints(std::istream& in, const std::string& name,
                                          std::vector<std::size_t>* line_numbers = nullptr);

/// Reads a fingerprint file; throws fp::Error naming the file when it is missing or malformed.
std::vector<Fingerprint> ReadFingerprintFile(const std::string& path,
                                             std::vector<std::size_t>* line_numbers = nullptr);

/// All fingerprints as file content, with a header comment naming the format.
std::string FormatFingerprintFile(const std::vector<Fingerprint>& fingerprints);

/// Writes a fingerprint file atomically.
void WriteFingerprintFile(const std::string& path, const std::vector<Fingerprint>& fingerprints);

}  // namespace fp
