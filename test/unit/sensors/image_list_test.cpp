#include "fp/sensors/image_list.h"

#include <gtest/gtest.h>
#include <mrpt/system/filesystem.h>

#include <fstream>
#include <string>

#include "fp/common/error.h"
#include "fp/test/temp_paths.h"

namespace fp {
namespace {

TEST(ImageList, ParsesAndReportsBadLinesWithTheirNumber) {
  const std::string dir = test::TempPath("csv");
  mrpt::system::createDirectory(dir);
  {
    std::ofstream f(dir + "/ok.csv");
    f << "file,place\n# comment\na.jpg,room1\n/abs/b.png,room2,1,2,0.5\n";
  }
  const auto list = ReadImageList(dir + "/ok.csv");
  ASSERT_EQ(list.size(), 2u);
  EXPECT_NE(list[0].path.find(dir), std::string::npos);
  EXPECT_EQ(list[0].label, "room1");
  EXPECT_EQ(list[1].path, "/abs/b.png");
  ASSERT_TRUE(list[1].pose);
  EXPECT_DOUBLE_EQ(list[1].pose->y, 2.0);
  {
    std::ofstream f(dir + "/bad.csv");
    f << "a.jpg,room1\nb.jpg,room2,1,x,3\n";
  }
  try {
    ReadImageList(dir + "/bad.csv");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:2:"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadImageList(dir + "/missing.csv"), Error);
  mrpt::system::deleteFilesInDirectory(dir, true);
}

}  // namespace
}  // namespace fp
