// Map files: the topological map as versioned, human-readable text.
//
//   # comments
//   fp-topomap 1
//   node id=0 type=room doors=open@front,closed@left visits=3 pose=1.5,2,0.3
//   truth=1.4,2.1,0;1.6,2,0 rooms=4,4 fingerprint symbols=cvn u=0.9,0.8,0.4 bearing=0.1,1.2,3
//   value=2,35,1.6 edge from=0 to=1 odometry=2.5,0.1,0.05 distance=2.48 traversals=2 end nodes=2
//   edges=1
//
// The first non-comment line names the format and its version. Each `node` line (ids 0, 1, …
// in order) is followed by its `fingerprint` line, in the fingerprint codec's fields
// (fingerprint_io.h). `truth` and `rooms` (evaluation only) are optional. The `end` line
// repeats the counts so that a truncated file is detected. Files are written atomically.
#pragma once

#include <string>

#include "fp/slam/topo_map.h"

namespace fp {

inline constexpr int kMapFormatVersion = 1;

/// The map as file content.
std::string FormatMap(const TopoMap& map);

/// Parses file content; `name` is used in errors ("name:line: reason").
TopoMap ParseMap(const std::string& content, const std::string& name);

/// Reads a map file; throws fp::Error naming the file and the problem (missing, other format
/// or version, malformed line, truncated).
TopoMap ReadMapFile(const std::string& path);

/// Writes a map file atomically: an existing file is replaced only by a complete new one.
void WriteMapFile(const std::string& path, const TopoMap& map);

}  // namespace fp
