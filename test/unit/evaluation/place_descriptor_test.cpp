#include "fp/evaluation/place_descriptor.h"

#include <gtest/gtest.h>

#include <fstream>

#include "fp/common/error.h"
#include "fp/test/temp_paths.h"

namespace fp {
namespace {

std::string Write(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

TEST(PlaceDescriptorFile, RoundTripsEveryListAndReadsFilesWithoutFourier) {
  PlaceDescriptor d;
  d.id = "3";
  d.label = "kitchen";
  d.colour = {0.25f, 0.75f};
  d.range = {1.0f};
  d.fourier.assign(2 * kFourierCoefficients, 0.5f);
  PlaceDescriptor laser_only;
  laser_only.id = "4";
  laser_only.range = {0.5f, 0.5f};
  const std::string text = FormatDescriptorFile({d, laser_only});
  // A place without camera writes no fourier key: the line reads as before it existed.
  EXPECT_NE(text.find("id=4 label=- colour= range=0.5,0.5\n"), std::string::npos);
  const auto back = ReadDescriptorFile(Write(test::TempPath("a.desc"), text));
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].label, "kitchen");
  EXPECT_EQ(back[0].colour, d.colour);
  EXPECT_EQ(back[0].fourier, d.fourier);
  EXPECT_TRUE(back[1].fourier.empty());
  const auto old =
      ReadDescriptorFile(Write(test::TempPath("old.desc"), "id=0 label=a colour=0.5,0.5 range=\n"));
  ASSERT_EQ(old.size(), 1u);
  EXPECT_TRUE(old[0].fourier.empty());
}

TEST(PlaceDescriptorFile, AFourierListOfTheWrongSizeNamesTheLine) {
  const std::string path = Write(test::TempPath("bad.desc"), "id=0 label=a fourier=1,2,3\n");
  try {
    ReadDescriptorFile(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":1:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("fourier"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fp
