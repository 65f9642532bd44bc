// Floor-plan worlds: loading, ground-truth rooms, appearance and ray casting (see the header).
#include "fp/simulation/floorplan_world.h"

#include <mrpt/system/filesystem.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "fp/common/error.h"
#include "fp/sensors/image_file.h"

namespace fp {

const OptionTable<WorldOptions>& WorldOptions::Table() {
  using O = WorldOptions;
  static const OptionTable<O> table{{
      RealKey("resolution", &O::resolution, Above(0)),
      IntegerKey("free_threshold", &O::free_threshold, Interval('[', 1, 255, ']')),
      RealKey("min_room_area", &O::min_room_area, AtLeast(0)),
      RealKey("stretch_max_length", &O::stretch_max_length, Above(0)),
      RealKey("min_stretch_length", &O::min_stretch_length, AtLeast(0)),
      RealKey("reflector_probability", &O::reflector_probability, Interval('[', 0, 1, ']')),
      RealKey("reflector_width", &O::reflector_width, Above(0)),
      RealKey("furniture_height", &O::furniture_height, Above(0)),
      RealKey("person_radius", &O::person_radius, Above(0)),
      EnumerationKey("appearance", &O::appearance,
                     {{"flat", WallAppearance::kFlat}, {"realistic", WallAppearance::kRealistic}}),
      RealKey("poster_probability", &O::poster_probability, Interval('[', 0, 1, ']')),
      RealKey("window_probability", &O::window_probability, Interval('[', 0, 1, ']')),
      RealKey("door_height", &O::door_height, Above(0)),
  }};
  return table;
}

void WorldOptions::Validate() const {
  Table().Validate(*this);
  Table().RequireBelow(*this, "min_stretch_length", "stretch_max_length");
}

namespace {

// Grey levels of an image; transparent pixels (alpha < 128) count as black (not free).
cv::Mat LoadGrey(const std::string& path, const char* what) {
  const cv::Mat img = ReadImageFile(path, what, kMaxPlanPixels, /*unchanged=*/true);
  cv::Mat img8;
  if (img.depth() != CV_8U) {
    img.convertTo(img8, CV_8U, img.depth() == CV_16U ? 1.0 / 257.0 : 1.0);
  } else {
    img8 = img;
  }
  cv::Mat grey;
  if (img8.channels() == 1) {
    grey = img8.clone();
  } else if (img8.channels() == 3) {
    cv::cvtColor(img8, grey, cv::COLOR_BGR2GRAY);
  } else if (img8.channels() == 4) {
    cv::cvtColor(img8, grey, cv::COLOR_BGRA2GRAY);
    std::vector<cv::Mat> ch;
    cv::split(img8, ch);
    grey.setTo(0, ch[3] < 128);
  } else if (img8.channels() == 2) {
    std::vector<cv::Mat> ch;
    cv::split(img8, ch);
    grey = ch[0].clone();
    grey.setTo(0, ch[1] < 128);
  } else {
    throw Error(path + ": " + what + " has an unsupported number of channels");
  }
  return grey;
}

}  // namespace

std::vector<int> LabelComponents(int w, int h, const std::vector<std::uint8_t>& mask, int& count) {
  std::vector<int> label(mask.size(), -1);
  count = 0;
  std::vector<int> stack;
  for (int i = 0; i < w * h; ++i) {
    if (!mask[i] || label[i] >= 0) continue;
    label[i] = count;
    stack.push_back(i);
    while (!stack.empty()) {
      const int k = stack.back();
      stack.pop_back();
      const int c = k % w, r = k / w;
      const int nb[4][2] = {{c + 1, r}, {c - 1, r}, {c, r + 1}, {c, r - 1}};
      for (const auto& n : nb) {
        if (n[0] < 0 || n[1] < 0 || n[0] >= w || n[1] >= h) continue;
        const int j = n[1] * w + n[0];
        if (mask[j] && label[j] < 0) {
          label[j] = count;
          stack.push_back(j);
        }
      }
    }
    ++count;
  }
  return label;
}

FloorplanWorld::FloorplanWorld(const std::string& floorplan, const std::string& rooms_image,
                               const std::string& changed_plan, const WorldOptions& options,
                               std::uint32_t seed, const std::string& wall_colours)
    : options_(options) {
  options_.Validate();
  const cv::Mat plan = LoadGrey(floorplan, "floor plan");
  width_ = plan.cols;
  height_ = plan.rows;
  const std::size_t n = static_cast<std::size_t>(width_) * height_;
  wall_.assign(n, 0);
  furniture_.assign(n, 0);
  std::size_t free_count = 0;
  for (int r = 0; r < height_; ++r) {
    for (int c = 0; c < width_; ++c) {
      const bool occ = plan.at<std::uint8_t>(r, c) < options_.free_threshold;
      wall_[r * width_ + c] = occ ? 1 : 0;
      free_count += occ ? 0 : 1;
    }
  }
  if (free_count == 0) {
    throw Error(floorplan + ": no free space (no pixel with grey >= free_threshold=" +
                std::to_string(options_.free_threshold) + ")");
  }
  const auto same_size = [&](const cv::Mat& m, const std::string& path) {
    if (m.cols != width_ || m.rows != height_) {
      throw Error(path + ": image is " + std::to_string(m.cols) + "x" + std::to_string(m.rows) +
                  ", the floor plan " + floorplan + " is " + std::to_string(width_) + "x" +
                  std::to_string(height_));
    }
  };
  if (!changed_plan.empty()) {
    const cv::Mat changed = LoadGrey(changed_plan, "changed floor plan");
    same_size(changed, changed_plan);
    for (std::size_t i = 0; i < n; ++i) {
      const int r = static_cast<int>(i) / width_, c = static_cast<int>(i) % width_;
      furniture_[i] = (!wall_[i] && changed.at<std::uint8_t>(r, c) < options_.free_threshold);
    }
  }
  std::vector<std::uint8_t> free_mask(n);
  if (!rooms_image.empty()) {
    const cv::Mat rooms = LoadGrey(rooms_image, "rooms image");
    same_size(rooms, rooms_image);
    for (std::size_t i = 0; i < n; ++i) {
      const int r = static_cast<int>(i) / width_, c = static_cast<int>(i) % width_;
      free_mask[i] = !wall_[i] && rooms.at<std::uint8_t>(r, c) >= options_.free_threshold;
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) free_mask[i] = !wall_[i];
  }
  int count = 0;
  const std::vector<int> labels = LabelComponents(width_, height_, free_mask, count);
  Build(labels, seed);
  if (!wall_colours.empty()) {
    const cv::Mat colours = ReadImageFile(wall_colours, "wall colours image", kMaxPlanPixels);
    same_size(colours, wall_colours);
    painted_.assign(n, {0, 0, 0});
    is_painted_.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      const auto& bgr =
          colours.at<cv::Vec3b>(static_cast<int>(i) / width_, static_cast<int>(i) % width_);
      if (wall_[i] && !(bgr[0] == bgr[1] && bgr[1] == bgr[2])) {
        painted_[i] = {bgr[2], bgr[1], bgr[0]};
        is_painted_[i] = 1;
      }
    }
  }
  if (rooms_.empty() && !rooms_image.empty()) {
    throw Error(rooms_image + ": no free region of at least min_room_area=" +
                std::to_string(options_.min_room_area) + " m²");
  }
}

FloorplanWorld::FloorplanWorld(int width, int height, const std::vector<std::uint8_t>& occupied,
                               const std::vector<int>& room_labels, const WorldOptions& options,
                               std::uint32_t seed)
    : options_(options), width_(width), height_(height) {
  options_.Validate();
  const std::size_t n = static_cast<std::size_t>(width) * height;
  if (width <= 0 || height <= 0 || occupied.size() != n || room_labels.size() != n) {
    throw Error("FloorplanWorld: raster sizes do not match width x height");
  }
  wall_.resize(n);
  for (std::size_t i = 0; i < n; ++i) wall_[i] = occupied[i] ? 1 : 0;
  furniture_.assign(n, 0);
  if (std::count(wall_.begin(), wall_.end(), 0) == 0) throw Error("FloorplanWorld: no free space");
  Build(room_labels, seed);
}

void FloorplanWorld::Build(const std::vector<int>& labels, std::uint32_t seed) {
  BuildRooms(labels);
  doorway_.assign(labels.size(), 0);
  for (std::size_t i = 0; i < labels.size(); ++i) doorway_[i] = !wall_[i] && labels[i] < 0;
  // Clearance: distance from each free cell to the nearest wall or furniture cell.
  cv::Mat free_img(height_, width_, CV_8U);
  for (int i = 0; i < width_ * height_; ++i) {
    free_img.data[i] = (wall_[i] || furniture_[i]) ? 0 : 255;
  }
  cv::Mat dist;
  cv::distanceTransform(free_img, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  clearance_.resize(static_cast<std::size_t>(width_) * height_);
  for (int r = 0; r < height_; ++r) {
    for (int c = 0; c < width_; ++c) {
      // Cells at the image border are as close to "outside" as to a wall.
      const float border = static_cast<float>(std::min({c + 1, r + 1, width_ - c, height_ - r}));
      clearance_[r * width_ + c] =
          static_cast<float>(std::min(dist.at<float>(r, c), border) * options_.resolution);
    }
  }
  BuildAppearance(seed);
}

void FloorplanWorld::BuildRooms(const std::vector<int>& labels) {
  const double cell_area = options_.resolution * options_.resolution;
  std::map<int, Room> by_label;
  for (int i = 0; i < width_ * height_; ++i) {
    const int l = labels[i];
    if (l < 0 || wall_[i]) continue;
    auto it = by_label.find(l);
    if (it == by_label.end()) {
      it = by_label.emplace(l, Room{}).first;
      it->second.first_pixel = static_cast<std::size_t>(i);
    }
    ++it->second.pixels;
  }
  std::vector<std::pair<int, Room>> rooms;
  for (auto& [l, room] : by_label) {
    room.area = static_cast<double>(room.pixels) * cell_area;
    if (room.area >= options_.min_room_area && room.pixels > 0) rooms.emplace_back(l, room);
  }
  std::sort(rooms.begin(), rooms.end(), [](const auto& a, const auto& b) {
    if (a.second.pixels != b.second.pixels) return a.second.pixels > b.second.pixels;
    return a.second.first_pixel < b.second.first_pixel;
  });
  std::map<int, int> id_of_label;
  rooms_.clear();
  for (std::size_t k = 0; k < rooms.size(); ++k) {
    rooms[k].second.id = static_cast<int>(k);
    id_of_label[rooms[k].first] = static_cast<int>(k);
    rooms_.push_back(rooms[k].second);
  }
  room_of_cell_.assign(static_cast<std::size_t>(width_) * height_, -1);
  for (int i = 0; i < width_ * height_; ++i) {
    if (labels[i] < 0 || wall_[i]) continue;
    const auto it = id_of_label.find(labels[i]);
    if (it != id_of_label.end()) room_of_cell_[i] = it->second;
  }
}

bool FloorplanWorld::IsOccupied(int col, int row) const {
  if (col < 0 || row < 0 || col >= width_ || row >= height_) return false;
  const int i = row * width_ + col;
  return wall_[i] || furniture_[i];
}

bool FloorplanWorld::CellOf(double x, double y, int& col, int& row) const {
  col = static_cast<int>(std::floor(x / options_.resolution));
  row = height_ - 1 - static_cast<int>(std::floor(y / options_.resolution));
  return col >= 0 && row >= 0 && col < width_ && row < height_;
}

void FloorplanWorld::CellCentre(int col, int row, double& x, double& y) const {
  x = (col + 0.5) * options_.resolution;
  y = (height_ - row - 0.5) * options_.resolution;
}

int FloorplanWorld::RoomAt(double x, double y) const {
  int c = 0, r = 0;
  if (!CellOf(x, y, c, r)) return -1;
  return room_of_cell_[r * width_ + c];
}

RayHit FloorplanWorld::CastRay(double x, double y, double angle, double max_range,
                               const std::vector<Person>& people, bool see_furniture) const {
  RayHit out;
  out.range = max_range;
  const double res = options_.resolution;
  const double px = x / res, py = height_ - y / res;  // continuous (col, row) coordinates
  const double dx = std::cos(angle), dy = -std::sin(angle);
  int col = static_cast<int>(std::floor(px)), row = static_cast<int>(std::floor(py));
  const double inf = std::numeric_limits<double>::infinity();
  const int step_c = dx > 0 ? 1 : -1, step_r = dy > 0 ? 1 : -1;
  const double delta_c = dx != 0 ? 1.0 / std::fabs(dx) : inf;
  const double delta_r = dy != 0 ? 1.0 / std::fabs(dy) : inf;
  double next_c = dx != 0 ? (dx > 0 ? (col + 1 - px) : (px - col)) * delta_c : inf;
  double next_r = dy != 0 ? (dy > 0 ? (row + 1 - py) : (py - row)) * delta_r : inf;
  const double t_end = max_range / res;
  double t = 0.0;
  while (t <= t_end) {
    if (col < 0 || row < 0 || col >= width_ || row >= height_) break;
    const int i = row * width_ + col;
    if (wall_[i] || (see_furniture && furniture_[i])) {
      out.range = t * res;
      out.hit = true;
      out.cell = i;
      break;
    }
    if (next_c < next_r) {
      t = next_c;
      next_c += delta_c;
      col += step_c;
    } else {
      t = next_r;
      next_r += delta_r;
      row += step_r;
    }
  }
  // People: discs, intersected exactly (in metres).
  const double ux = std::cos(angle), uy = std::sin(angle), rad = options_.person_radius;
  for (std::size_t k = 0; k < people.size(); ++k) {
    const double ox = x - people[k].x, oy = y - people[k].y;
    const double b = ox * ux + oy * uy, c = ox * ox + oy * oy - rad * rad;
    const double disc = b * b - c;
    if (disc < 0) continue;
    const double t_hit = -b - std::sqrt(disc);
    if (t_hit >= 0 && t_hit < out.range && t_hit <= max_range) {
      out.range = t_hit;
      out.hit = true;
      out.cell = -1;
      out.person = static_cast<int>(k);
    }
  }
  return out;
}

std::array<std::uint8_t, 3> FloorplanWorld::CellColour(int cell) const {
  if (cell >= 0 && !is_painted_.empty() && is_painted_[cell]) return painted_[cell];
  if (cell < 0 || stretch_of_cell_[cell] < 0) return {150, 150, 150};
  return stretch_rgb_[stretch_of_cell_[cell]];
}

std::vector<Person> FloorplanWorld::PeopleFor(int count, std::uint32_t seed, int frame,
                                              double robot_x, double robot_y) const {
  std::vector<Person> people;
  if (count <= 0) return people;
  std::seed_seq seq{seed, static_cast<std::uint32_t>(frame), 0x9e3779b9u};
  std::mt19937 rng(seq);
  // Near the robot (1..4 m), where they occlude what it senses.
  std::uniform_real_distribution<double> dist(1.0, 4.0), ang(-M_PI, M_PI);
  std::uniform_int_distribution<int> colour(30, 220);
  const double need = options_.person_radius + 0.05;
  for (int tries = 0; tries < 50 * count && static_cast<int>(people.size()) < count; ++tries) {
    const double d = dist(rng), a = ang(rng);
    Person p;
    p.x = robot_x + d * std::cos(a);
    p.y = robot_y + d * std::sin(a);
    p.rgb = {static_cast<std::uint8_t>(colour(rng)), static_cast<std::uint8_t>(colour(rng)),
             static_cast<std::uint8_t>(colour(rng))};
    int c = 0, r = 0;
    if (!CellOf(p.x, p.y, c, r) || clearance_[r * width_ + c] < need) continue;
    people.push_back(p);
  }
  return people;
}

}  // namespace fp
