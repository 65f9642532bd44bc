#include "fp/test/synthetic_panoramas.h"

#include <opencv2/imgproc.hpp>

#include "fp/sensors/panorama_geometry.h"

namespace fp::test {

cv::Mat BandAndPatchesPanorama() {
  cv::Mat img(512, 1024, CV_8UC3, cv::Scalar(150, 150, 150));
  img.colRange(300, 340).setTo(cv::Scalar(40, 40, 40));
  img(cv::Rect(600, 180, 60, 150)).setTo(cv::Scalar(30, 30, 220));  // red (BGR)
  img(cv::Rect(850, 180, 60, 150)).setTo(cv::Scalar(220, 60, 30));  // blue
  cv::GaussianBlur(img, img, cv::Size(3, 3), 0);
  return img;
}

cv::Mat GreyWallsPanorama(const std::vector<double>& corner_bearings) {
  const PanoramaGeometry geometry;
  cv::Mat pano(512, 1024, CV_8UC3);
  for (int c = 0; c < 1024; ++c) {
    const double b = geometry.ColumnToBearing(c, 1024);
    // Which wall: count the corner bearings below b (walls between consecutive corners).
    int wall = 0;
    for (double cb : corner_bearings) wall += b >= cb ? 1 : 0;
    const int grey = 60 + 40 * (wall % 4);
    pano.col(c).setTo(cv::Scalar(grey, grey, grey));
  }
  return pano;
}

cv::Mat StripedPanorama() {
  cv::Mat img(512, 1024, CV_8UC3, cv::Scalar(140, 140, 140));
  for (int c = 0; c < 1024; c += 97) img.colRange(c, c + 20).setTo(cv::Scalar(60, 90, 200));
  return img;
}

}  // namespace fp::test
