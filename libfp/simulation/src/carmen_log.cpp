// CARMEN log reading (see the header).
#include "fp/simulation/carmen_log.h"

#include <mrpt/system/filesystem.h>
#include <zlib.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "fp/common/error.h"
#include "fp/common/input_file.h"
#include "fp/sensors/rawlog_io.h"

namespace fp {

namespace {

constexpr double kMaxCarmenTimestamp = 1e10;

std::string ReadMaybeGz(const std::string& path) {
  RequireRegularFile(path, "CARMEN log");
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) throw Error(path + ": cannot open the CARMEN log");
  std::string text;
  char buf[1 << 16];
  int n = 0;
  while ((n = gzread(f, buf, sizeof buf)) > 0) text.append(buf, static_cast<std::size_t>(n));
  int err = Z_OK;
  gzerror(f, &err);  // a truncated stream ends with Z_BUF_ERROR ("unexpected end of file")
  const bool failed = n < 0 || (err != Z_OK && err != Z_STREAM_END);
  gzclose(f);
  if (failed) throw Error(path + ": corrupt or truncated (gzip) CARMEN log");
  return text;
}

class LineFields {
 public:
  LineFields(const std::string& name, std::size_t line, std::vector<std::string> tokens)
      : name_(name), line_(line), tokens_(std::move(tokens)) {}
  std::size_t size() const { return tokens_.size(); }
  double Number(std::size_t i, const char* what) const {
    if (i >= tokens_.size()) {
      throw ParseError(name_, line_,
                       tokens_[0] + ": too few fields (" + std::to_string(tokens_.size()) +
                           "), missing " + what);
    }
    const std::string& t = tokens_[i];
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(t.c_str(), &end);
    // The whole token: strtod stops at a NUL inside it ("1.5\0x" is not 1.5).
    if (end == t.c_str() || end != t.c_str() + t.size() || errno == ERANGE || !std::isfinite(v)) {
      throw ParseError(name_, line_,
                       tokens_[0] + ": field " + std::to_string(i + 1) + " (" + what + ") '" + t +
                           "' is not a number");
    }
    return v;
  }
  // A timestamp (s, since 1970 or since the log's start): 1e10 s is three centuries, beyond any
  // log, and 1e300 would overflow a rawlog's clock (mrpt::Clock, 100 ns ticks in 64 bits). A
  // time below 0 is the replay's to place (ReplayCarmen).
  double Timestamp(std::size_t i) const {
    const double t = Number(i, "timestamp");
    if (!(std::abs(t) <= kMaxCarmenTimestamp)) {
      throw ParseError(name_, line_,
                       tokens_[0] + ": timestamp '" + tokens_[i] + "' is not in [-1e10, 1e10] s");
    }
    return t;
  }
  int Count(std::size_t i, const char* what) const {
    const double v = Number(i, what);
    if (v < 0 || v > 100000 || v != std::floor(v)) {
      throw ParseError(name_, line_,
                       tokens_[0] + ": " + what + " '" + tokens_[i] + "' is not a valid count");
    }
    return static_cast<int>(v);
  }

 private:
  const std::string& name_;
  std::size_t line_;
  std::vector<std::string> tokens_;
};

}  // namespace

std::vector<CarmenScan> ParseCarmenLog(const std::string& text, const std::string& name) {
  std::vector<CarmenScan> scans;
  double front_offset = 0.0;
  std::istringstream in(text);
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream ls(line);
    std::vector<std::string> tokens;
    std::string tok;
    while (ls >> tok) tokens.push_back(tok);
    if (tokens.empty() || tokens[0][0] == '#') continue;
    const LineFields f(name, number, tokens);
    if (tokens[0] == "PARAM") {
      if (tokens.size() >= 3 && tokens[1] == "robot_frontlaser_offset") {
        front_offset = f.Number(2, "robot_frontlaser_offset");
        if (!(std::abs(front_offset) <= kMaxSensorOffset)) {
          throw ParseError(name, number,
                           "PARAM robot_frontlaser_offset '" + tokens[2] +
                               "': the laser is not on the robot (more than 100 m off)");
        }
      }
      continue;
    }
    if (tokens[0] == "FLASER") {
      CarmenScan s;
      s.line = number;
      const int n = f.Count(1, "number of readings");
      if (n < 2) throw ParseError(name, number, "FLASER: fewer than 2 readings");
      s.ranges.resize(n);
      for (int i = 0; i < n; ++i) s.ranges[i] = static_cast<float>(f.Number(2 + i, "range"));
      std::size_t k = 2 + static_cast<std::size_t>(n);
      s.pose = {f.Number(k, "x"), f.Number(k + 1, "y"), f.Number(k + 2, "theta")};
      s.timestamp = f.Timestamp(k + 6);
      s.laser = {front_offset, 0.0, 0.0};
      scans.push_back(std::move(s));
    } else if (tokens[0] == "ROBOTLASER1") {
      CarmenScan s;
      s.line = number;
      s.start_angle = f.Number(2, "start_angle");
      s.fov = f.Number(3, "fov");
      s.max_range = f.Number(5, "max_range");
      const int n = f.Count(8, "number of readings");
      if (n < 2) throw ParseError(name, number, "ROBOTLASER1: fewer than 2 readings");
      s.ranges.resize(n);
      for (int i = 0; i < n; ++i) s.ranges[i] = static_cast<float>(f.Number(9 + i, "range"));
      std::size_t k = 9 + static_cast<std::size_t>(n);
      const int m = f.Count(k, "number of remissions");
      k += 1 + static_cast<std::size_t>(m);
      const Pose2D laser_map{f.Number(k, "laser_x"), f.Number(k + 1, "laser_y"),
                             f.Number(k + 2, "laser_theta")};
      s.pose = {f.Number(k + 3, "x"), f.Number(k + 4, "y"), f.Number(k + 5, "theta")};
      s.timestamp = f.Timestamp(k + 11);
      // The laser on the robot: its map pose relative to the robot's.
      const double dx = laser_map.x - s.pose.x, dy = laser_map.y - s.pose.y;
      const double c = std::cos(s.pose.phi), sn = std::sin(s.pose.phi);
      s.laser = {
          c * dx + sn * dy, -sn * dx + c * dy,
          std::atan2(std::sin(laser_map.phi - s.pose.phi), std::cos(laser_map.phi - s.pose.phi))};
      if (!(std::hypot(s.laser.x, s.laser.y) <= kMaxSensorOffset)) {
        throw ParseError(name, number,
                         "ROBOTLASER1: the laser pose is more than 100 m from the robot's");
      }
      scans.push_back(std::move(s));
    }
  }
  if (scans.empty()) throw Error(name + ": no FLASER or ROBOTLASER1 message");
  return scans;
}

std::vector<CarmenScan> ReadCarmenLog(const std::string& path) {
  return ParseCarmenLog(ReadMaybeGz(path), path);
}

}  // namespace fp
