// Offices told from corridors, halls, cupboards and closed rooms on a synthetic plan; the seeded
// choice of the protocol's offices (issue 15).
#include "fp/simulation/room_kind.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "fp/common/error.h"
#include "fp/simulation/place_sampler.h"

namespace fp {
namespace {

// A synthetic plan at 0.05 m per cell, drawn as a rooms image would close it: four 4 m × 4 m
// offices, a 1 m × 2 m cupboard and a closed 4 m × 4 m room above a 21.5 m × 1.5 m corridor, an
// 8 m × 8 m hall below it; 1 m doorways from the offices, the cupboard and the hall to the
// corridor (free cells labelled −1: the closing lines), none to the closed room.
struct Plan {
  static constexpr int kWidth = 432, kHeight = 276;
  std::vector<std::uint8_t> occupied = std::vector<std::uint8_t>(kWidth * kHeight, 1);
  std::vector<int> labels = std::vector<int>(kWidth * kHeight, -1);
  int next = 0;

  // Cells [c0, c1] × [r0, r1] free, labelled `label` (−1: a doorway).
  void Free(int c0, int r0, int c1, int r1, int label) {
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        occupied[r * kWidth + c] = 0;
        labels[r * kWidth + c] = label;
      }
    }
  }
  void Room(int c0, int r0, int c1, int r1) { Free(c0, r0, c1, r1, next++); }
  void Door(int c0, int r0, int c1, int r1) { Free(c0, r0, c1, r1, -1); }

  Plan() {
    for (int k = 0; k < 4; ++k) {
      Room(1 + 82 * k, 1, 80 + 82 * k, 80);    // office k
      Door(20 + 82 * k, 81, 39 + 82 * k, 82);  // its door to the corridor
    }
    Room(329, 41, 348, 80);  // the cupboard
    Door(330, 81, 347, 82);
    Room(351, 1, 430, 80);   // the closed room: no door
    Room(1, 83, 430, 112);   // the corridor
    Room(1, 115, 160, 274);  // the hall
    Door(50, 113, 69, 114);
  }
  FloorplanWorld World() const {
    return FloorplanWorld(kWidth, kHeight, occupied, labels, WorldOptions{}, 1);
  }
};

// The room at the cell (col, row) of the plan.
int RoomAtCell(const FloorplanWorld& world, int col, int row) {
  return world.RoomOfCell(row * world.width() + col);
}

TEST(RoomKind, MeasuresAreaWidthElongationAndDoorways) {
  const FloorplanWorld world = Plan().World();
  const std::vector<RoomShape> shapes = MeasureRooms(world);
  ASSERT_EQ(shapes.size(), 8u);
  const RoomShape& office = shapes[RoomAtCell(world, 40, 40)];
  EXPECT_NEAR(office.area, 16.0, 1e-9);
  EXPECT_NEAR(office.width, 4.0, 0.1);
  EXPECT_NEAR(office.elongation, 1.0, 0.1);
  EXPECT_EQ(office.doors, 1);
  const RoomShape& corridor = shapes[RoomAtCell(world, 200, 100)];
  EXPECT_NEAR(corridor.area, 21.5 * 1.5, 1e-9);
  EXPECT_NEAR(corridor.width, 1.5, 0.1);
  EXPECT_GT(corridor.elongation, 12.0);
  EXPECT_EQ(corridor.doors, 6);                            // four offices, the cupboard, the hall
  EXPECT_EQ(shapes[RoomAtCell(world, 80, 200)].doors, 1);  // the hall
  EXPECT_EQ(shapes[RoomAtCell(world, 390, 40)].doors, 0);  // the closed room
  EXPECT_NEAR(shapes[RoomAtCell(world, 340, 60)].area, 2.0, 1e-9);  // the cupboard
}

TEST(RoomKind, OfficesAreOfficeSizedCompactAndHaveADoor) {
  const FloorplanWorld world = Plan().World();
  std::set<int> offices;
  for (int k = 0; k < 4; ++k) offices.insert(RoomAtCell(world, 40 + 82 * k, 40));
  const std::vector<int> got = OfficeRooms(world, OfficeRule{});
  EXPECT_EQ(std::set<int>(got.begin(), got.end()), offices);
  EXPECT_TRUE(std::is_sorted(got.begin(), got.end()));
  // Each criterion alone: a larger area admits the hall, a longer one the corridor once it may
  // have six doors, and zero doors is never an office.
  OfficeRule big;
  big.max_area = 70.0;
  EXPECT_EQ(OfficeRooms(world, big).size(), 5u);
  OfficeRule corridors;
  corridors.max_elongation = 20.0;
  corridors.max_doors = 6;
  EXPECT_EQ(OfficeRooms(world, corridors).size(), 5u);
  corridors.max_elongation = 3.0;
  EXPECT_EQ(OfficeRooms(world, corridors).size(), 4u);
  OfficeRule small;
  small.min_area = 1.0;
  EXPECT_EQ(OfficeRooms(world, small).size(), 5u);  // the cupboard; never the closed room
}

TEST(RoomKind, ChoosesOfficesReproduciblyFromTheSeed) {
  const FloorplanWorld world = Plan().World();
  const std::vector<int> offices = OfficeRooms(world, OfficeRule{});
  std::set<std::vector<int>> seen;
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    std::mt19937 a(seed), b(seed);
    const std::vector<int> got = ChooseRooms(world, 3, RoomKind::kOffices, OfficeRule{}, "p", a);
    EXPECT_EQ(got, ChooseRooms(world, 3, RoomKind::kOffices, OfficeRule{}, "p", b));
    ASSERT_EQ(got.size(), 3u);
    EXPECT_TRUE(std::is_sorted(got.begin(), got.end()));
    EXPECT_EQ(std::set<int>(got.begin(), got.end()).size(), 3u);
    for (int r : got) EXPECT_NE(std::find(offices.begin(), offices.end(), r), offices.end());
    seen.insert(got);
  }
  EXPECT_GT(seen.size(), 1u);  // the seed chooses: not always the same three
  std::mt19937 rng(1);
  EXPECT_EQ(ChooseRooms(world, 3, RoomKind::kAny, OfficeRule{}, "p", rng),
            (std::vector<int>{0, 1, 2}));  // any: the largest, as LargestRooms
}

TEST(RoomKind, TooFewOfficesIsOneErrorNamingThePlanAndTheCount) {
  const FloorplanWorld world = Plan().World();
  std::mt19937 rng(1);
  try {
    ChooseRooms(world, 7, RoomKind::kOffices, OfficeRule{}, "plan.png", rng);
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("plan.png: 4 of its 8 rooms qualify as offices"), std::string::npos)
        << what;
    EXPECT_NE(what.find("--room-kind any"), std::string::npos) << what;
  }
  EXPECT_THROW(ChooseRooms(world, 0, RoomKind::kOffices, OfficeRule{}, "p", rng), Error);
}

TEST(RoomKind, OptionsAreReadAndChecked) {
  PlaceOptions o;
  EXPECT_EQ(o.room_kind, RoomKind::kOffices);
  o.office.min_area = 50.0;
  EXPECT_THROW(o.Validate(), Error);  // min above max
  o.office.min_area = 6.0;
  o.office.max_doors = 0;
  EXPECT_THROW(o.Validate(), Error);
}

}  // namespace
}  // namespace fp
