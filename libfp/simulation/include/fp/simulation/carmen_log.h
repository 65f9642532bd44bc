// Real laser logs in CARMEN's text format (Radish logs; docs/design.md "Data and evaluation"), read
// so that fp-simulate can replay them as MRPT rawlogs. Two laser messages are understood:
//   FLASER n r1..rn x y theta odom_x odom_y odom_theta timestamp [host logger_timestamp]
//     (old format: a 180° front laser; x y theta is the robot pose — in the *-corrected logs the
//     SLAM-corrected one, our ground truth)
//   ROBOTLASER1 type start_angle fov resolution max_range accuracy remission_mode n r1..rn
//     m e1..em laser_x laser_y laser_theta x y theta tv rv fs ss ta timestamp [host logger_ts]
// and `PARAM robot_frontlaser_offset V` sets the front laser's x on the robot. Other messages
// (ODOM, PARAM, NEFF, SYNC, RLASER, ...) are skipped. Plain and gzip-compressed files alike.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "fp/simulation/floorplan_world.h"

namespace fp {

/// One laser scan of a CARMEN log.
struct CarmenScan {
  std::vector<float> ranges;     ///< metres, in angular order from start_angle (counter-clockwise)
  double start_angle = -M_PI_2;  ///< bearing of the first ray in the laser frame (rad)
  double fov = M_PI;             ///< angle from the first to the last ray (rad)
  double max_range = 0.0;        ///< the message's max range; 0 if it has none (FLASER)
  Pose2D pose;                   ///< the robot pose of the message (map frame)
  Pose2D laser;                  ///< the laser's pose on the robot
  double timestamp = 0.0;        ///< the message's timestamp (s)
  std::size_t line = 0;          ///< 1-based line number in the file
};

/// The laser scans of the log at `path`, in file order. Throws fp::Error "path: reason" if the
/// file cannot be read, "path:line: reason" for a malformed laser line (too few fields, a field
/// that is not a number, a bad reading count, a timestamp outside [-1e10, 1e10] s), and "path: no
/// FLASER or ROBOTLASER1 message".
std::vector<CarmenScan> ReadCarmenLog(const std::string& path);

/// The same from text already in memory (`name` is used in messages).
std::vector<CarmenScan> ParseCarmenLog(const std::string& text, const std::string& name);

}  // namespace fp
