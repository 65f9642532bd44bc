// Where a panorama's columns look: the one convention that the simulator's renderer and the
// camera feature extractor share, so that a bearing means the same thing on both sides.
//
// An unwrapped 360° panorama (equirectangular or cylindrical) has column = azimuth. By
// default, as in ordinary equirectangular photos, the image centre looks straight ahead and
// columns increase to the right (clockwise seen from above):
//   bearing(c) = azimuth_offset − direction · 2π · (c + 0.5 − W/2) / W,   direction = +1
// where bearing is the robot-frame bearing of the fingerprint (counter-clockwise from the
// robot's front, [0, 2π)). `direction = -1` is for panoramas whose columns turn
// counter-clockwise; `azimuth_offset` is the bearing of the centre column (radians).
#pragma once

namespace fp {

struct PanoramaGeometry {
  /// Bearing of the image's centre column (radians; 0 = the robot's front).
  double azimuth_offset = 0.0;
  /// +1: columns turn clockwise (to the right) as in ordinary photos; -1: counter-clockwise.
  int direction = +1;

  /// Bearing in [0, 2π) of the centre of column `column` (may be fractional) of a `width`-wide
  /// panorama.
  double ColumnToBearing(double column, int width) const;
  /// The (fractional) column in [0, width) that looks at `bearing`; inverse of ColumnToBearing.
  double BearingToColumn(double bearing, int width) const;
};

}  // namespace fp
