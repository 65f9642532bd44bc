// The offices of the real floor plans (label "dataset"; issue 15): on each shared plan's
// ground-truth segmentation (docs/design.md "Offices"), how many rooms qualify as offices, that
// no corridor or hall does, and that the paper's seven can be drawn. Prints every room's
// measurements and the per-plan counts. Skipped when the plans are absent.
#include <gtest/gtest.h>
#include <mrpt/system/filesystem.h>

#include <cstdio>
#include <map>
#include <random>
#include <string>

#include "fp/simulation/floorplan_world.h"
#include "fp/simulation/room_kind.h"

namespace fp {
namespace {

const std::string kPlans = std::string(FP_SHARED_DIR) + "/datasets/floorplans/";

// Offices per plan, measured with the default rule when this test was written (rooms of at
// least min_room_area = 1 m² in brackets). A change of the rule or of the plans shows here.
const std::map<std::string, std::pair<int, int>> kMeasured = {
    {"office_a", {17, 27}},  {"office_b", {23, 30}},   {"office_c", {30, 34}},
    {"lab_intel", {20, 26}}, {"lab_a_scan", {18, 46}}, {"Freiburg52_scan", {7, 10}},
};

TEST(OfficeRooms, SharedPlansHaveSevenOfficesAndNoCorridorIsOne) {
  if (!mrpt::system::fileExists(kPlans + "office_a.png")) GTEST_SKIP() << kPlans << " absent";
  const OfficeRule rule;
  for (const auto& [name, measured] : kMeasured) {
    const FloorplanWorld world(kPlans + name + ".png", kPlans + name + "_gt_segmentation.png", "",
                               WorldOptions{}, 1);
    int offices = 0;
    for (const RoomShape& s : MeasureRooms(world)) {
      const bool office = IsOffice(s, rule);
      offices += office ? 1 : 0;
      std::printf("%-16s room %2d  %6.1f m2  width %5.2f m  elongation %5.2f  doors %2d  %s\n",
                  name.c_str(), s.room, s.area, s.width, s.elongation, s.doors,
                  office ? "office" : "-");
      // Corridors (long, or with many doors) and halls are never offices.
      if (s.elongation > 5.0 || s.doors > 4 || s.area > 50.0) {
        EXPECT_FALSE(office) << name << " room " << s.room;
      }
    }
    std::printf("%-16s %d of %zu rooms qualify as offices\n", name.c_str(), offices,
                world.rooms().size());
    EXPECT_EQ(offices, measured.first) << name;
    EXPECT_EQ(static_cast<int>(world.rooms().size()), measured.second) << name;
    // Room 0, the largest, is each plan's corridor system or hall.
    EXPECT_FALSE(IsOffice(MeasureRooms(world)[0], rule)) << name;
    std::mt19937 rng(1);
    EXPECT_EQ(ChooseRooms(world, 7, RoomKind::kOffices, rule, name, rng).size(), 7u) << name;
  }
}

}  // namespace
}  // namespace fp
