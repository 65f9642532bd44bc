// Synthetic 1024×512 equirectangular panoramas (BGR): for the camera tests and benchmarks.
#pragma once

#include <opencv2/core.hpp>

#include <vector>

namespace fp::test {

/// Grey, with a dark vertical band (columns 300–339: two edges), a red patch (columns 600–659)
/// and a blue one (columns 850–909), blurred 3×3.
cv::Mat BandAndPatchesPanorama();

/// Each wall its own grey level (60, 100, 140, 180, cycling): the wall changes at each of the
/// corners' bearings (default panorama geometry), so there is a vertical edge at each corner.
cv::Mat GreyWallsPanorama(const std::vector<double>& corner_bearings);

/// Grey, with an orange-red stripe (BGR 60, 90, 200) 20 columns wide every 97 columns.
cv::Mat StripedPanorama();

}  // namespace fp::test
