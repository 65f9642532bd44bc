// Offices, corridors and halls told apart by their shape (see the header).
#include "fp/simulation/room_kind.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <set>
#include <sstream>

#include "fp/common/error.h"
#include "fp/simulation/place_sampler.h"

namespace fp {

std::vector<RoomShape> MeasureRooms(const FloorplanWorld& world) {
  const int w = world.width(), h = world.height();
  const std::size_t rooms = world.rooms().size();
  std::vector<RoomShape> shapes(rooms);
  for (std::size_t k = 0; k < rooms; ++k) {
    shapes[k].room = static_cast<int>(k);
    shapes[k].area = world.rooms()[k].area;
  }
  // Width: the largest disc inside the room, from the distance of each room cell to the nearest
  // cell of no room (a wall, a doorway line). Rooms are separated by such cells, so one
  // transform serves them all. A cell at distance d (cell centres) is the middle of a run of
  // 2d − 1 cells.
  cv::Mat inside(h, w, CV_8U);
  for (int i = 0; i < w * h; ++i) inside.data[i] = world.RoomOfCell(i) >= 0 ? 255 : 0;
  cv::Mat dist;
  cv::distanceTransform(inside, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  std::vector<float> deepest(rooms, 0.0f);
  for (int i = 0; i < w * h; ++i) {
    const int room = world.RoomOfCell(i);
    if (room >= 0) deepest[room] = std::max(deepest[room], dist.at<float>(i / w, i % w));
  }
  // Doorways: 8-connected pieces of closing line (a line drawn diagonally is 8-connected only);
  // a piece touches the rooms of its cells' 8 neighbours.
  cv::Mat doorway(h, w, CV_8U);
  for (int i = 0; i < w * h; ++i) doorway.data[i] = world.IsDoorway(i) ? 1 : 0;
  cv::Mat piece;
  cv::connectedComponents(doorway, piece, 8, CV_32S);
  std::vector<std::set<int>> doors(rooms);
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      const int p = piece.at<int>(r, c);
      if (p == 0) continue;
      for (int rr = std::max(0, r - 1); rr <= std::min(h - 1, r + 1); ++rr) {
        for (int cc = std::max(0, c - 1); cc <= std::min(w - 1, c + 1); ++cc) {
          const int room = world.RoomOfCell(rr * w + cc);
          if (room >= 0) doors[room].insert(p);
        }
      }
    }
  }
  for (std::size_t k = 0; k < rooms; ++k) {
    const double width = std::max(1.0, 2.0 * deepest[k] - 1.0) * world.resolution();
    shapes[k].width = width;
    shapes[k].elongation = shapes[k].area / (width * width);
    shapes[k].doors = static_cast<int>(doors[k].size());
  }
  return shapes;
}

bool IsOffice(const RoomShape& s, const OfficeRule& rule) {
  return s.area >= rule.min_area && s.area <= rule.max_area &&
         s.elongation <= rule.max_elongation && s.doors >= 1 && s.doors <= rule.max_doors;
}

std::vector<int> OfficeRooms(const FloorplanWorld& world, const OfficeRule& rule) {
  std::vector<int> ids;
  for (const RoomShape& s : MeasureRooms(world)) {
    if (IsOffice(s, rule)) ids.push_back(s.room);
  }
  return ids;
}

std::vector<int> ChooseRooms(const FloorplanWorld& world, int count, RoomKind kind,
                             const OfficeRule& rule, const std::string& plan, std::mt19937& rng) {
  if (kind == RoomKind::kAny) return LargestRooms(world, count);
  if (count <= 0) throw Error("--rooms " + std::to_string(count) + ": must be > 0");
  std::vector<int> offices;
  bool doorways = false;
  for (const RoomShape& s : MeasureRooms(world)) {
    if (IsOffice(s, rule)) offices.push_back(s.room);
    doorways = doorways || s.doors > 0;
  }
  if (static_cast<int>(offices.size()) < count) {
    std::ostringstream out;
    out << plan << ": " << offices.size() << " of its " << world.rooms().size()
        << " rooms qualify as offices (area " << rule.min_area << "-" << rule.max_area
        << " m², elongation <= " << rule.max_elongation << ", 1-" << rule.max_doors
        << " doorways of the rooms image";
    if (!doorways) out << "; no room has a doorway: give the segmentation, --rooms-image";
    out << "), --rooms asks for " << count
        << "; use --room-kind any (the largest rooms) or fewer rooms";
    throw Error(out.str());
  }
  // Partial Fisher–Yates: the first `count` of a seeded permutation.
  for (int k = 0; k < count; ++k) {
    std::uniform_int_distribution<std::size_t> pick(k, offices.size() - 1);
    std::swap(offices[k], offices[pick(rng)]);
  }
  offices.resize(count);
  std::sort(offices.begin(), offices.end());
  return offices;
}

}  // namespace fp
