#include "fp/slam/map_io.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>

#include "fp/common/atomic_file.h"
#include "fp/common/error.h"
#include "fp/common/line_reader.h"
#include "fp/common/strict_number.h"
#include "fp/common/text_format.h"
#include "fp/model/fingerprint_io.h"

namespace fp {
namespace {

std::string Num(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), x);
  return std::string(buf, r.ptr);
}

std::string PoseText(const Pose2D& p) {
  return Num(p.x) + "," + Num(p.y) + "," + Num(p.phi);
}

// key=value fields of one line after its keyword.
class Fields {
 public:
  Fields(const std::string& line, const std::string& file, std::size_t number)
      : file_(file), number_(number) {
    std::istringstream ss(line);
    std::string token;
    ss >> token;  // the keyword
    while (ss >> token) {
      const auto eq = token.find('=');
      if (eq == std::string::npos || eq == 0) Fail("expected key=value, found '" + token + "'");
      if (!values_.emplace(token.substr(0, eq), token.substr(eq + 1)).second) {
        Fail("field '" + token.substr(0, eq) + "' repeated");
      }
    }
  }
  [[noreturn]] void Fail(const std::string& reason) const {
    throw ParseError(file_, number_, reason);
  }
  bool Has(const std::string& key) const { return values_.count(key) > 0; }
  const std::string& Get(const std::string& key) const {
    const auto it = values_.find(key);
    if (it == values_.end()) Fail("missing field '" + key + "'");
    return it->second;
  }
  double Double(const std::string& key) const { return ParseDouble(key, Get(key)); }
  // An int in [low, high], strictly: "4294967296" is out of range, not node 0.
  int Integer(const std::string& key, int low = 0,
              int high = std::numeric_limits<int>::max()) const {
    return IntegerValue(key, Get(key), low, high);
  }
  int IntegerValue(const std::string& key, const std::string& s, int low, int high) const {
    long long v = 0;
    const NumberStatus status = ParseStrictNumber(s, v);
    if (status == NumberStatus::kNotANumber) Fail("'" + key + "': '" + s + "' is not an integer");
    if (status == NumberStatus::kOutOfRange || v < low || v > high) {
      Fail("'" + key + "': '" + s + "' is out of range [" + std::to_string(low) + ", " +
           std::to_string(high) + "]");
    }
    return static_cast<int>(v);
  }
  std::vector<double> Doubles(const std::string& key, const std::string& text, char sep) const {
    std::vector<double> out;
    std::size_t start = 0;
    while (start <= text.size()) {
      const auto end = text.find(sep, start);
      out.push_back(
          ParseDouble(key, text.substr(start, end == std::string::npos ? end : end - start)));
      if (end == std::string::npos) break;
      start = end + 1;
    }
    return out;
  }
  Pose2D PoseValue(const std::string& key, const std::string& text) const {
    const auto v = Doubles(key, text, ',');
    if (v.size() != 3) Fail("'" + key + "' needs x,y,phi");
    return {v[0], v[1], v[2]};
  }

 private:
  double ParseDouble(const std::string& key, const std::string& s) const {
    double v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v)) {
      Fail("'" + key + "': '" + s + "' is not a finite number");
    }
    return v;
  }
  std::string file_;
  std::size_t number_;
  std::map<std::string, std::string> values_;
};

}  // namespace

namespace {

// A node's scan: 'scan points=x,y;x,y;...' in metres, to the millimetre (the scans are on a
// grid of centimetres).
std::string FormatScanLine(const PlaceScan& scan) {
  std::string out = "scan points=";
  for (std::size_t i = 0; i < scan.size(); ++i) {
    out += Printf("%s%.3f,%.3f", i ? ";" : "", scan[i].x, scan[i].y);
  }
  return out + "\n";
}

PlaceScan ParseScanLine(const Fields& f) {
  PlaceScan scan;
  const std::string& text = f.Get("points");
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(';', start);
    if (end == std::string::npos) end = text.size();
    const auto xy = f.Doubles("points", text.substr(start, end - start), ',');
    if (xy.size() != 2) f.Fail("'points' needs x,y pairs separated by ';'");
    scan.push_back({xy[0], xy[1]});
    start = end + 1;
  }
  return scan;
}

}  // namespace

std::string FormatMap(const TopoMap& map) {
  std::string out = "# fingerprint topological map; see README \"Map files\"\n";
  out += "fp-topomap " + std::to_string(kMapFormatVersion) + "\n";
  for (const MapNode& n : map.nodes()) {
    out += "node id=" + std::to_string(n.id) + " type=" + std::string(PlaceTypeName(n.place.type)) +
           " doors=" + FormatDoors(n.place.doors) + " visits=" + std::to_string(n.visits) +
           " pose=" + PoseText(n.pose) + " driven=" + Num(n.driven_m);
    if (!n.truth_poses.empty()) {
      out += " truth=";
      for (std::size_t i = 0; i < n.truth_poses.size(); ++i) {
        if (i) out.push_back(';');
        out += PoseText(n.truth_poses[i]);
      }
      out += " rooms=";
      for (std::size_t i = 0; i < n.truth_rooms.size(); ++i) {
        if (i) out.push_back(',');
        out += std::to_string(n.truth_rooms[i]);
      }
    }
    out += "\nfingerprint " + FormatFingerprint(n.fingerprint.Unpack()) + "\n";
    if (!n.scan.empty()) out += FormatScanLine(n.scan);
  }
  for (const MapEdge& e : map.edges()) {
    out += "edge from=" + std::to_string(e.from) + " to=" + std::to_string(e.to) +
           " odometry=" + PoseText(e.odometry) + " distance=" + Num(e.distance) +
           " traversals=" + std::to_string(e.traversals) + "\n";
  }
  out += "end nodes=" + std::to_string(map.size()) +
         " edges=" + std::to_string(map.edges().size()) + "\n";
  return out;
}

namespace {

// The first line, after its keyword: 'fp-topomap <version>' of the version this build reads.
void CheckHeader(const std::string& keyword, std::istream& rest, const std::string& name,
                 std::size_t number) {
  int version = 0;
  if (keyword != "fp-topomap" || !(rest >> version)) {
    throw ParseError(name, number, "not a topological map file (expected 'fp-topomap 1')");
  }
  if (version != kMapFormatVersion) {
    throw ParseError(name, number,
                     "map format version " + std::to_string(version) +
                         " is not supported (this build reads version " +
                         std::to_string(kMapFormatVersion) + ")");
  }
}

// The ground truth of a node line: truth=x,y,phi;x,y,phi;... with one room per pose in rooms=.
void ParseTruth(const Fields& f, MapNode& n) {
  std::size_t start = 0;
  const std::string& t = f.Get("truth");
  while (start <= t.size()) {
    const auto end = t.find(';', start);
    n.truth_poses.push_back(
        f.PoseValue("truth", t.substr(start, end == std::string::npos ? end : end - start)));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  // Rooms are integers (-1: none); a real such as 1e300 cast to int would be undefined behaviour.
  const std::string& rooms = f.Get("rooms");
  for (std::size_t start = 0; start <= rooms.size();) {
    const auto end = rooms.find(',', start);
    n.truth_rooms.push_back(
        f.IntegerValue("rooms", rooms.substr(start, end == std::string::npos ? end : end - start),
                       -1, std::numeric_limits<int>::max()));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  if (n.truth_rooms.size() != n.truth_poses.size()) f.Fail("'rooms' and 'truth' differ in length");
}

// A node line (its fingerprint follows on the next line), the next node of `map`.
MapNode ParseNode(const Fields& f, const TopoMap& map) {
  if (!map.edges().empty()) f.Fail("node after the edges");
  if (f.Integer("id") != static_cast<int>(map.size())) {
    f.Fail("node ids must be 0, 1, ... in order; expected " + std::to_string(map.size()));
  }
  MapNode n;
  const auto type = ParsePlaceType(f.Get("type"));
  if (!type) f.Fail("unknown place type '" + f.Get("type") + "'");
  n.place.type = *type;
  const auto doors = ParseDoors(f.Get("doors"));
  if (!doors) f.Fail("malformed doors '" + f.Get("doors") + "'");
  n.place.doors = *doors;
  n.visits = f.Integer("visits", 1);
  n.pose = f.PoseValue("pose", f.Get("pose"));
  if (f.Has("driven")) n.driven_m = f.Double("driven");  // optional: maps without it read
  if (f.Has("truth")) ParseTruth(f, n);
  return n;
}

// An edge line, added to `map` (which rejects edges between unknown nodes).
void AddEdgeLine(const Fields& f, TopoMap& map) {
  MapEdge e;
  e.from = f.Integer("from");
  e.to = f.Integer("to");
  e.odometry = f.PoseValue("odometry", f.Get("odometry"));
  e.distance = f.Double("distance");
  e.traversals = f.Integer("traversals", 1);
  if (e.distance < 0) f.Fail("distance must be >= 0");
  // The map keeps one edge per pair of nodes (its traversals counted): a second is a file
  // that says two things of one edge.
  if (map.FindEdge(e.from, e.to)) {
    f.Fail("a second edge between nodes " + std::to_string(e.from) + " and " +
           std::to_string(e.to) + " (one edge per pair of nodes)");
  }
  try {
    map.AddEdge(e);
  } catch (const Error& err) {
    f.Fail(err.what());
  }
}

// The 'end' line: its counts must be those read.
void CheckEnd(const Fields& f, const TopoMap& map) {
  if (f.Integer("nodes") != static_cast<int>(map.size()) ||
      f.Integer("edges") != static_cast<int>(map.edges().size())) {
    f.Fail("the 'end' line's counts do not match the nodes and edges read");
  }
}

}  // namespace

TopoMap ParseMap(const std::string& content, const std::string& name) {
  TopoMap map;
  std::istringstream in(content);
  std::string line;
  ContentLineReader lines(in, name);
  bool header = false;
  bool ended = false;
  bool expect_fingerprint = false;
  while (lines.Next(line)) {
    const std::size_t number = lines.number();
    std::istringstream ss(line);
    std::string keyword;
    ss >> keyword;
    if (ended) throw ParseError(name, number, "content after the 'end' line");
    if (!header) {
      CheckHeader(keyword, ss, name, number);
      header = true;
      continue;
    }
    if (expect_fingerprint) {
      if (keyword != "fingerprint")
        throw ParseError(name, number, "expected the node's 'fingerprint' line");
      const Fingerprint fp = ParseFingerprint(
          std::string_view(line).substr(line.find(keyword) + keyword.size()), name, number);
      if (HasRings(fp)) {
        throw ParseError(name, number,
                         "the node's fingerprint has a ring other than 0 (the camera's "
                         "lower band or band layers): a map's nodes hold one ring");
      }
      map.node(static_cast<int>(map.size()) - 1).fingerprint = PackedFingerprint(fp);
      expect_fingerprint = false;
      continue;
    }
    const Fields f(line, name, number);
    if (keyword == "node") {
      map.AddNode(ParseNode(f, map));
      expect_fingerprint = true;
    } else if (keyword == "scan") {
      if (map.empty() || !map.nodes().back().scan.empty()) {
        f.Fail("a 'scan' line belongs after a node's 'fingerprint' line, once");
      }
      map.node(static_cast<int>(map.size()) - 1).scan = ParseScanLine(f);
    } else if (keyword == "edge") {
      AddEdgeLine(f, map);
    } else if (keyword == "end") {
      CheckEnd(f, map);
      ended = true;
    } else {
      throw ParseError(name, number, "unknown line '" + keyword + "'");
    }
  }
  if (!header) throw Error(name + ": empty file, not a topological map");
  if (!ended)
    throw Error(name + ": truncated map file (no 'end' line after line " +
                std::to_string(lines.number()) + ")");
  return map;
}

TopoMap ReadMapFile(const std::string& path) {
  return ParseMap(ReadWholeFile(path), path);
}

void WriteMapFile(const std::string& path, const TopoMap& map) {
  WriteFileAtomically(path, FormatMap(map));
}

}  // namespace fp
