#include "fp/simulation/photo_replay.h"

#include <gtest/gtest.h>
#include <mrpt/obs/CObservationImage.h>
#include <mrpt/system/filesystem.h>

#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "fp/common/error.h"
#include "fp/common/truth_io.h"
#include "fp/sensors/rawlog_io.h"
#include "fp/test/temp_paths.h"

namespace fp {
namespace {

// A folder with three 2:1 photos of distinct grey levels and a list of them with poses.
struct PhotoFolder {
  std::string dir = test::TempPath("photos");
  std::string list = dir + "/list.csv";
  PhotoFolder(const std::string& rows) {
    mrpt::system::createDirectory(dir);
    for (int i = 0; i < 3; ++i) {
      cv::imwrite(dir + "/p" + std::to_string(i) + ".png",
                  cv::Mat(64, 128, CV_8UC3, cv::Scalar(40 + 80 * i, 90, 200)));
    }
    std::ofstream(list) << rows;
  }
};

constexpr const char* kThreePhotos =
    "path,label,x,y,phi\n"
    "p0.png,kitchen,0,0,0\n"
    "p1.png,kitchen,2,0,1.5707963267948966\n"
    "p2.png,hall,2,3,3.141592653589793\n";

TEST(PhotoReplay, EachPhotoIsAFrameWithItsImageAndTheOdometryOfThePoses) {
  const PhotoFolder folder(kThreePhotos);
  const std::string rawlog = folder.dir + "/out.rawlog", truth = folder.dir + "/out.truth";
  const SimulationSummary s = ReplayPhotos(folder.list, rawlog, truth, SimulatorConfig());
  EXPECT_EQ(s.frames, 3u);
  EXPECT_NEAR(s.path_length, 5.0, 1e-9);
  EXPECT_EQ(s.rooms_in_world, 2u);

  const std::vector<SensorFrame> frames = ReadRawlog(rawlog);
  ASSERT_EQ(frames.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    ASSERT_EQ(frames[i].images.size(), 1u);
    EXPECT_TRUE(frames[i].scans.empty());
    const auto& image = frames[i].images[0]->image;
    EXPECT_EQ(image.getWidth(), 128u);
    EXPECT_EQ(image.getHeight(), 64u);
    EXPECT_EQ(frames[i].images[0]->sensorLabel, "CAMERA_PANO");
  }
  // The photos' own pixels: blue channel 40, 120, 200 (BGR order as OpenCV wrote them).
  const cv::Mat last = frames[2].images[0]->image.asCvMatRef();
  EXPECT_EQ(last.at<cv::Vec3b>(10, 10)[0], 200);
  // The odometry accumulates the exact increments: the last pose is the listed one.
  ASSERT_TRUE(frames[2].odometry);
  EXPECT_NEAR(frames[2].odometry->x, 2.0, 1e-6);
  EXPECT_NEAR(frames[2].odometry->y, 3.0, 1e-6);
  EXPECT_NEAR(std::abs(frames[2].odometry->phi), M_PI, 1e-6);

  const std::vector<TruthRecord> t = ReadTruthFile(truth);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].room, 0);  // kitchen
  EXPECT_EQ(t[1].room, 0);
  EXPECT_EQ(t[2].room, 1);  // hall
  EXPECT_EQ(t[2].place, 2);
  EXPECT_DOUBLE_EQ(t[2].pose.y, 3.0);
  EXPECT_NEAR(t[1].timestamp, frames[1].timestamp, 1e-3);
}

TEST(PhotoReplay, APhotoWithoutAPoseOrAnUnreadableOneIsAnErrorNamingItsLine) {
  const PhotoFolder no_pose("p0.png,kitchen,0,0,0\np1.png,kitchen\n");
  try {
    ReplayPhotos(no_pose.list, no_pose.dir + "/a.rawlog", "", SimulatorConfig());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(no_pose.list + ":2: no pose"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(mrpt::system::fileExists(no_pose.dir + "/a.rawlog"));
  const PhotoFolder missing("p0.png,kitchen,0,0,0\nnot_there.png,kitchen,1,0,0\n");
  try {
    ReplayPhotos(missing.list, missing.dir + "/b.rawlog", "", SimulatorConfig());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(missing.list + ":2: ", 0), 0u) << e.what();
  }
  EXPECT_FALSE(mrpt::system::fileExists(missing.dir + "/b.rawlog"));  // nothing committed
}

}  // namespace
}  // namespace fp
