#include "gridnbv/world/floorplan.hpp"

#include <stb_image.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "gridnbv/core/error.hpp"
#include "gridnbv/core/format.hpp"
#include "gridnbv/core/raster_components.hpp"
#include "gridnbv/core/raster_distance.hpp"
#include "gridnbv/core/raster_openings.hpp"
#include "io/yaml_util.hpp"

namespace gridnbv {

OpeningSettings FloorPlanSettings::door_openings() const {
  OpeningSettings o;
  o.min_width_m = door_min_width_m;
  o.max_width_m = door_max_width_m;
  o.max_depth_m = max_wall_thickness_m;
  o.side_margin_m = door_side_margin_m;
  o.separation_radius_m = door_separation_radius_m;
  return o;
}

Vec2 OccupancyPlan::cell_center(double col, double row) const {
  const Vec2 local((col + 0.5) * resolution_m, (height - row - 0.5) * resolution_m);
  return origin + Eigen::Rotation2Dd(origin_yaw) * local;
}

namespace {

// Binary PGM/PPM (P5, P6) and BMP state their pixel data's size in the header; stb_image fills a
// short file's missing pixels with zeros (walls) instead of failing, so the size is checked first.
void check_pixel_data(const std::string& path, int w, int h, int comp) {
  std::ifstream in(path, std::ios::binary);
  std::string head(64, '\0');
  in.read(head.data(), 64);
  head.resize(static_cast<std::size_t>(in.gcount()));
  std::error_code ec;
  const std::uint64_t file = std::filesystem::file_size(path, ec);
  std::uint64_t need = 0;  // bytes the header promises
  if (head.size() >= 2 && head[0] == 'P' && (head[1] == '5' || head[1] == '6')) {
    std::istringstream hs(head.substr(2));
    std::string tok;
    std::vector<long long> v;
    while (v.size() < 3 && hs >> tok) {
      if (tok[0] == '#') {
        std::getline(hs, tok);
        continue;
      }
      v.push_back(std::atoll(tok.c_str()));
    }
    const std::uint64_t sample = v.size() == 3 && v[2] > 255 ? 2 : 1;
    need = static_cast<std::uint64_t>(w) * h * (head[1] == '6' ? 3 : 1) * sample;
  } else if (head.size() >= 30 && head[0] == 'B' && head[1] == 'M') {
    std::uint32_t offset = 0;
    std::uint16_t bpp = 0, compression_lo = 0;
    std::memcpy(&offset, head.data() + 10, 4);
    std::memcpy(&bpp, head.data() + 28, 2);
    if (head.size() >= 32) std::memcpy(&compression_lo, head.data() + 30, 2);
    if (compression_lo != 0) return;  // run-length coded: no fixed size
    const std::uint64_t row = (static_cast<std::uint64_t>(w) * bpp + 31) / 32 * 4;
    need = offset + row * h;
  } else {
    (void)comp;
    return;  // PNG and JPEG are compressed: the decoder itself fails on a short file
  }
  if (file < need)
    throw Error(path, "truncated: the header promises " + std::to_string(w) + "x" +
                          std::to_string(h) + " pixels (" + std::to_string(need) +
                          " bytes), the file has " + std::to_string(file) + " bytes");
}

void check_resolution(const std::string& path, const std::string& key, double m) {
  if (!(m >= kMinResolutionM && m <= kMaxResolutionM))
    throw Error(path, key + " must lie in [" + fmt_g(kMinResolutionM) + ", " +
                          fmt_g(kMaxResolutionM) + "] m a pixel, got " + fmt_g(m));
}

}  // namespace

OccupancyPlan read_plan_image(const std::string& path, const FloorPlanSettings& s,
                              const WorldLimits& limits) {
  if (!(s.meters_per_pixel > 0) || !std::isfinite(s.meters_per_pixel))
    throw Error(path,
                "a floor-plan bitmap needs its scale: meters_per_pixel must be > 0 "
                "(CLI: --meters-per-pixel)");
  check_resolution(path, "meters_per_pixel", s.meters_per_pixel);
  if (!(s.free_thresh < s.occupied_thresh))
    throw Error(path, "free_thresh must be below occupied_thresh");
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error(path, "is a folder, not an image");
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(path, "no such file");
  int w = 0, h = 0, comp = 0;
  if (!stbi_info(path.c_str(), &w, &h, &comp))
    throw Error(path, std::string("not a readable image: ") + stbi_failure_reason());
  if (w <= 0 || h <= 0) throw Error(path, "empty image");
  if (static_cast<std::uint64_t>(w) * h > limits.max_image_pixels)
    throw Error(path, "image of " + std::to_string(w) + "x" + std::to_string(h) +
                          " pixels, more than limits.max_image_pixels (" +
                          std::to_string(limits.max_image_pixels) + ")");
  check_pixel_data(path, w, h, comp);
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &comp, 0);
  if (!data) throw Error(path, std::string("cannot decode image: ") + stbi_failure_reason());
  OccupancyPlan plan;
  plan.width = w;
  plan.height = h;
  plan.resolution_m = s.meters_per_pixel;
  plan.cells.resize(static_cast<std::size_t>(w) * h);
  // As map_server: the mean of the colour channels (alpha ignored) gives the darkness.
  const int colour = comp >= 3 ? 3 : 1;
  for (std::size_t i = 0; i < plan.cells.size(); ++i) {
    double sum = 0.0;
    for (int c = 0; c < colour; ++c) sum += data[i * comp + c];
    const double gray = sum / colour;
    double p = (255.0 - gray) / 255.0;
    if (s.negate) p = 1.0 - p;
    plan.cells[i] = p > s.occupied_thresh ? OccupancyPlan::kOccupied
                    : p < s.free_thresh   ? OccupancyPlan::kFree
                                          : OccupancyPlan::kUnknown;
  }
  stbi_image_free(data);
  return plan;
}

OccupancyPlan read_ros_map(const std::string& yaml_path, FloorPlanSettings s,
                           const WorldLimits& limits) {
  const yamlu::Reader r{yaml_path};
  const YAML::Node n = yamlu::load_file(yaml_path);
  if (!n.IsMap() || !n["image"]) r.fail("", "not a ROS map_server map (no 'image' key)");
  r.check_keys(
      n, {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode"}, "");
  const std::string mode = r.get_string(n, "mode", "", "trinary");
  if (mode != "trinary") r.fail("mode", "only 'trinary' maps are supported, got '" + mode + "'");
  s.meters_per_pixel = r.get_double(n, "resolution", "");
  check_resolution(yaml_path, "resolution", s.meters_per_pixel);
  if (n["negate"]) {
    const YAML::Node neg = n["negate"];
    s.negate = neg.Scalar() == "1" || (neg.Scalar() != "0" && r.to_bool(neg, "negate"));
  }
  s.occupied_thresh = r.get_double(n, "occupied_thresh", "", s.occupied_thresh);
  s.free_thresh = r.get_double(n, "free_thresh", "", s.free_thresh);
  std::vector<double> origin = {0, 0, 0};
  if (n["origin"]) origin = r.to_doubles(n["origin"], "origin");
  if (origin.size() != 3) r.fail("origin", "expected [x, y, yaw]");
  if (std::max(std::abs(origin[0]), std::abs(origin[1])) > 1e4)
    r.fail("origin", "must lie within 10 km of the map frame's origin");
  if (std::abs(origin[2]) > 20 * std::numbers::pi)
    r.fail("origin", "yaw must lie within +-20 pi rad");
  origin[2] = std::remainder(origin[2], 2 * std::numbers::pi);
  std::filesystem::path img = r.to_string(n["image"], "image");
  if (img.is_relative()) img = std::filesystem::path(yaml_path).parent_path() / img;
  OccupancyPlan plan = read_plan_image(img.string(), s, limits);
  plan.origin = {origin[0], origin[1]};
  plan.origin_yaw = origin[2];
  return plan;
}

namespace {

using Mask = std::vector<std::uint8_t>;

// Two wall cells touching only at a corner leave a gap that rays at a glancing angle, and the
// robot's 8-connected planner, could slip through: fill one of the two free corner cells.
void close_diagonal_gaps(OccupancyPlan& p) {
  auto occ = [&](int c, int r) { return p.at(c, r) == OccupancyPlan::kOccupied; };
  for (int r = 0; r + 1 < p.height; ++r)
    for (int c = 0; c + 1 < p.width; ++c) {
      const bool a = occ(c, r), b = occ(c + 1, r), d = occ(c, r + 1), e = occ(c + 1, r + 1);
      if ((a && e && !b && !d) || (b && d && !a && !e))
        p.cells[static_cast<std::size_t>(r) * p.width + c + (a ? 1 : 0)] = OccupancyPlan::kOccupied;
    }
}

using Rect = CellRect;

// Free cells connected to the plan's border through free cells are outside the building (unknown
// cells of a SLAM map do not connect: they were never seen). Gaps in walls narrower
// than `seal_m` (broken walls of SLAM maps) do not connect: the flood runs only through cells at
// least seal_m / 2 from a wall, and its region then grows back by seal_m / 2 (a morphological
// closing of the walls, for this test only).
Mask inside_mask(const OccupancyPlan& p, const std::vector<int>& wall_dist, double seal_m) {
  const int w = p.width, h = p.height;
  const int r3 =
      static_cast<int>(std::round(1.5 * seal_m / p.resolution_m));  // seal_m / 2 in thirds
  Mask flood(p.cells.size(), 0);
  std::deque<std::size_t> q;
  auto seed = [&](int c, int r, bool on_border) {
    const std::size_t i = static_cast<std::size_t>(r) * w + c;
    if (p.cells[i] == OccupancyPlan::kFree && (on_border || wall_dist[i] >= r3) && !flood[i]) {
      flood[i] = 1;
      q.push_back(i);
    }
  };
  for (int c = 0; c < w; ++c) seed(c, 0, true), seed(c, h - 1, true);
  for (int r = 0; r < h; ++r) seed(0, r, true), seed(w - 1, r, true);
  while (!q.empty()) {
    const std::size_t i = q.front();
    q.pop_front();
    const int c = static_cast<int>(i % w), r = static_cast<int>(i / w);
    if (c > 0) seed(c - 1, r, false);
    if (c + 1 < w) seed(c + 1, r, false);
    if (r > 0) seed(c, r - 1, false);
    if (r + 1 < h) seed(c, r + 1, false);
  }
  // Grown back through free cells only: across a wall it would eat into the building.
  Mask free(p.cells.size(), 0);
  for (std::size_t i = 0; i < free.size(); ++i) free[i] = p.cells[i] == OccupancyPlan::kFree;
  const auto grown = geodesic_distance(flood, free, w, h, r3);
  Mask inside(p.cells.size(), 0);
  for (std::size_t i = 0; i < inside.size(); ++i)
    inside[i] = p.cells[i] == OccupancyPlan::kFree && grown[i] > r3;
  return inside;
}

// The inside at seal_m, and the building: the largest part the walls enclose once openings
// narrower than entrances_m are closed. A building's wide entrance or a corridor cut off at the
// plan's edge lets the outside flood in at seal_m, while closing such openings holds it; an
// outline drawn beside the building (a neighbouring wing) is enclosed then too but is a part of
// its own, and stays outside.
Mask building_inside(const OccupancyPlan& p, const std::vector<int>& wall_dist, double seal_m,
                     double entrances_m) {
  Mask inside = inside_mask(p, wall_dist, seal_m);
  if (!(entrances_m > seal_m) || seal_m <= 0) return inside;
  const auto big =
      label_components(inside_mask(p, wall_dist, entrances_m), p.width, p.height, false);
  std::vector<std::size_t> size(*std::max_element(big.begin(), big.end()) + 1, 0);
  for (const int k : big) ++size[k];
  size[0] = 0;
  const auto largest = std::max_element(size.begin(), size.end()) - size.begin();
  if (largest == 0) return inside;
  for (std::size_t i = 0; i < big.size(); ++i)
    if (big[i] == largest) inside[i] = 1;
  return inside;
}

}  // namespace

namespace {

// A rectangle of cells (inclusive) as an oriented box from z0 to z1.
void add_cells(TriangleMesh& mesh, const OccupancyPlan& p, const Rect& rc, double z0, double z1) {
  const double res = p.resolution_m;
  const Vec2 c = p.cell_center(0.5 * (rc.c0 + rc.c1), 0.5 * (rc.r0 + rc.r1));
  Iso3 T = Iso3::Identity();
  T.translation() = Vec3(c.x(), c.y(), 0.5 * (z0 + z1));
  T.linear() = Eigen::AngleAxisd(p.origin_yaw, Vec3::UnitZ()).toRotationMatrix();
  mesh.add_box(
      T, Vec3(0.5 * (rc.c1 - rc.c0 + 1) * res, 0.5 * (rc.r1 - rc.r0 + 1) * res, 0.5 * (z1 - z0)));
}

// Door-wide openings (core/raster_openings.hpp): a lintel over each (unless doors are as high as
// the walls) and its semantics.
void add_doors(World& world, const OccupancyPlan& p, const FloorPlanSettings& s) {
  // Only where the robot can go: the free area holding the start (a shaft drawn as a box with
  // its diagonals, or a closed-off part of the plan, has gaps but no doors).
  Mask free(p.cells.size());
  for (std::size_t i = 0; i < free.size(); ++i) free[i] = p.cells[i] == OccupancyPlan::kFree;
  const auto label = label_components(free, p.width, p.height, false);
  int reachable = 0;
  if (world.start) {
    const Vec2 local =
        Eigen::Rotation2Dd(-p.origin_yaw) * (Vec2(world.start->x, world.start->y) - p.origin);
    const int c = static_cast<int>(std::floor(local.x() / p.resolution_m));
    const int r = p.height - 1 - static_cast<int>(std::floor(local.y() / p.resolution_m));
    if (c >= 0 && r >= 0 && c < p.width && r < p.height)
      reachable = label[static_cast<std::size_t>(r) * p.width + c];
  }
  std::vector<OpeningCell> cells(p.cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i)
    cells[i] = free[i] && (!reachable || label[i] == reachable) ? OpeningCell::kFree
               : p.cells[i] == OccupancyPlan::kOccupied         ? OpeningCell::kWall
                                                                : OpeningCell::kOther;
  const Eigen::Rotation2Dd R(p.origin_yaw);
  for (const RasterOpening& o :
       find_openings(cells, p.width, p.height, p.resolution_m, s.door_openings())) {
    const Rect box{o.c0, o.r0, o.c1, o.r1};
    if (s.door_height_m < s.wall_height_m)
      add_cells(world.mesh, p, box, s.door_height_m, s.wall_height_m);
    Door d;
    d.center = p.cell_center(0.5 * (o.c0 + o.c1), 0.5 * (o.r0 + o.r1));
    // An opening along the image's rows sits in a wall running along x: its normal is y.
    d.normal = R * (o.along_rows ? Vec2::UnitY() : Vec2::UnitX());
    d.width_m = o.width_m;
    d.height_m = s.door_height_m;
    d.has_lintel = s.door_height_m < s.wall_height_m;
    world.doors.push_back(d);
  }
}

// A horizontal quad over a rectangle of cells at height z: a floor (normal up) or a ceiling.
void add_level(TriangleMesh& mesh, const OccupancyPlan& p, const Rect& rc, double z, bool up) {
  const double res = p.resolution_m;
  const Eigen::Rotation2Dd R(p.origin_yaw);
  // Rows count down from the top; y up.
  const auto corner = [&](int col, int row) -> Vec2 {
    return p.origin + R * Vec2(col * res, (p.height - row) * res);
  };
  const auto v = [&](int col, int row) {
    const Vec2 xy = corner(col, row);
    return Vec3f(static_cast<float>(xy.x()), static_cast<float>(xy.y()), static_cast<float>(z));
  };
  const Vec3f a = v(rc.c0, rc.r1 + 1), b = v(rc.c1 + 1, rc.r1 + 1), c = v(rc.c1 + 1, rc.r0),
              d = v(rc.c0, rc.r0);
  if (up)
    mesh.add_quad(a, b, c, d);
  else
    mesh.add_quad(a, d, c, b);
}

// The floor at 0 and the ceiling (0: none) over the plan. The ceiling leaves out the outer cells
// (a solid block's top at wall height and a ceiling at the same height would be one surface
// facing both ways), the floor too unless floor_over_outer (void: no floor there).
void add_floor_and_ceiling(TriangleMesh& mesh, const OccupancyPlan& p, const Mask& outer,
                           bool floor_over_outer, double ceiling_m) {
  const Rect whole{0, 0, p.width - 1, p.height - 1};
  std::vector<Rect> rest;
  if (!outer.empty()) {
    Mask keep(outer.size());
    for (std::size_t i = 0; i < keep.size(); ++i) keep[i] = !outer[i];
    rest = rectangles_of(keep, p.width, p.height);
  } else {
    rest = {whole};
  }
  if (floor_over_outer)
    add_level(mesh, p, whole, 0.0, true);
  else
    for (const Rect& rc : rest) add_level(mesh, p, rc, 0.0, true);
  if (ceiling_m > 0)
    for (const Rect& rc : rest) add_level(mesh, p, rc, ceiling_m, false);
}

// The plan's 4-connected free areas (label 1..N per cell, 0 elsewhere) and the main one: the
// largest.
struct FreeAreas {
  std::vector<int> label;
  int main = 0;
  Mask main_mask() const {
    Mask m(label.size());
    for (std::size_t i = 0; i < m.size(); ++i) m[i] = main && label[i] == main;
    return m;
  }
};

FreeAreas free_areas(const OccupancyPlan& p) {
  Mask free(p.cells.size());
  for (std::size_t i = 0; i < free.size(); ++i) free[i] = p.cells[i] == OccupancyPlan::kFree;
  FreeAreas a{label_components(free, p.width, p.height, false)};
  std::vector<std::size_t> size(*std::max_element(a.label.begin(), a.label.end()) + 1, 0);
  for (const int k : a.label) ++size[k];
  size[0] = 0;
  a.main = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
  return a;
}

// Unknown cells, and free areas cut off from the main one that the unknown bounds more than
// walls do: the ends of laser streaks, specks seen through windows. A free area that walls
// enclose (a room drawn closed) or the plan's white background stays free.
Mask outer_cells(const OccupancyPlan& p, const FreeAreas& a) {
  const int n = *std::max_element(a.label.begin(), a.label.end());
  std::vector<std::size_t> by_unknown(n + 1, 0), by_wall(n + 1, 0);
  const int dc[4] = {1, -1, 0, 0}, dr[4] = {0, 0, 1, -1};
  for (int r = 0; r < p.height; ++r)
    for (int c = 0; c < p.width; ++c) {
      const int k = a.label[static_cast<std::size_t>(r) * p.width + c];
      if (!k) continue;
      for (int d = 0; d < 4; ++d) {
        const int nc = c + dc[d], nr = r + dr[d];
        if (nc < 0 || nr < 0 || nc >= p.width || nr >= p.height) continue;
        const std::uint8_t v = p.at(nc, nr);
        by_unknown[k] += v == OccupancyPlan::kUnknown;
        by_wall[k] += v == OccupancyPlan::kOccupied;
      }
    }
  Mask outer(p.cells.size(), 0);
  for (std::size_t i = 0; i < outer.size(); ++i) {
    const int k = a.label[i];
    outer[i] =
        p.cells[i] == OccupancyPlan::kUnknown || (k && k != a.main && by_unknown[k] > by_wall[k]);
  }
  return outer;
}

// Whether at least half of the plan's border is unknown: a SLAM map, whose free cells at the
// border are where the mapping stopped (a corridor running off the map), not the outside.
bool unknown_around(const OccupancyPlan& p) {
  std::size_t unknown = 0, all = 0;
  const auto count = [&](int c, int r) { ++all, unknown += p.at(c, r) == OccupancyPlan::kUnknown; };
  for (int c = 0; c < p.width; ++c) count(c, 0), count(c, p.height - 1);
  for (int r = 1; r + 1 < p.height; ++r) count(0, r), count(p.width - 1, r);
  return 2 * unknown >= all;
}

// The building's inside, its floor area, and the start: the inside cell farthest from any wall
// (walls: whatever bounds the robot). The inside is the free space not connected to the plan's
// border (inside_mask) or, given (a SLAM map whose unknown is not free), its main free area.
void set_inside_and_start(World& world, const OccupancyPlan& p, const Mask& walls,
                          const FloorPlanSettings& s, const Mask* given_inside, bool slam_map) {
  const double res = p.resolution_m;
  const auto dist = chamfer_distance(walls, p.width, p.height);
  const Mask inside = given_inside
                          ? *given_inside
                          : building_inside(p, dist, s.seal_gaps_below_m, s.entrances_below_m);
  const auto n_inside = std::count(inside.begin(), inside.end(), 1);
  world.floor_area_m2 = static_cast<double>(n_inside) * res * res;
  // Walls count as inside too (so coverage may ask about the cells next to them).
  world.inside = {p.width, p.height, res, p.origin_yaw, p.origin, inside};
  for (std::size_t i = 0; i < inside.size(); ++i)
    if (walls[i]) world.inside.inside[i] = 1;
  if (n_inside == 0) {
    world.notes.push_back(
        "no free space is enclosed by walls: the plan has no inside, so no start");
    return;
  }
  // On the largest connected part of the inside: a closed box drawn beside the building (an
  // annex left empty, a legend) may hold the cell farthest from any wall.
  const std::size_t best = *plan_start_cell(inside, dist, p.width, p.height);
  const Vec2 sp =
      p.cell_center(static_cast<double>(best % p.width), static_cast<double>(best / p.width));
  world.start = Pose2{sp.x(), sp.y(), 0.0};
  world.notes.push_back(
      slam_map ? "start chosen by rule: the cell of the main free area farthest from any wall "
                 "(a SLAM map: its border is mostly unknown)"
               : "start chosen by rule: the cell of the inside's largest part farthest from "
                 "any wall");
}

}  // namespace

std::optional<std::size_t> plan_start_cell(const std::vector<std::uint8_t>& inside,
                                           const std::vector<int>& wall_dist, int w, int h) {
  if (inside.empty()) return std::nullopt;
  const auto part = label_components(inside, w, h, false);
  std::vector<std::size_t> size(*std::max_element(part.begin(), part.end()) + 1, 0);
  for (const int k : part) ++size[k];
  size[0] = 0;
  const int largest = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
  if (largest == 0) return std::nullopt;
  std::size_t best = 0;
  int best_d = -1;
  for (std::size_t i = 0; i < inside.size(); ++i)
    if (part[i] == largest && wall_dist[i] > best_d) best_d = wall_dist[i], best = i;
  return best;
}

void add_plan_floor(TriangleMesh& mesh, const OccupancyPlan& p,
                    const std::vector<std::uint8_t>& mask, double z) {
  for (const CellRect& rc : rectangles_of(mask, p.width, p.height)) add_level(mesh, p, rc, z, true);
}

std::vector<std::uint8_t> plan_inside(const OccupancyPlan& input, double seal_gaps_below_m,
                                      double entrances_below_m) {
  OccupancyPlan p = input;
  close_diagonal_gaps(p);
  Mask walls(p.cells.size());
  for (std::size_t i = 0; i < walls.size(); ++i) walls[i] = p.cells[i] == OccupancyPlan::kOccupied;
  return building_inside(p, chamfer_distance(walls, p.width, p.height), seal_gaps_below_m,
                         entrances_below_m);
}

namespace {

// The free cells around the building join `outer`; returns their count and leaves in `inside`
// the building's inside as drawn. Around: outside the inside and outside every part enclosed once
// openings narrower than entrances_below_m are closed (a wing cut off at the plan's edge, an
// outline drawn beside the building), i.e. the open background. Nothing is marked when nothing
// is enclosed, or when the inside is under a quarter of the free space: more likely a building
// whose outer wall has an opening wider than entrances_below_m than one on a large sheet
// (`warning` says so).
std::size_t mark_surroundings(const OccupancyPlan& p, const FloorPlanSettings& s, Mask& outer,
                              Mask& inside, std::string& warning) {
  Mask walls(p.cells.size());
  for (std::size_t i = 0; i < walls.size(); ++i) walls[i] = p.cells[i] == OccupancyPlan::kOccupied;
  const auto dist = chamfer_distance(walls, p.width, p.height);
  inside = building_inside(p, dist, s.seal_gaps_below_m, s.entrances_below_m);
  const auto n_inside = static_cast<std::size_t>(std::count(inside.begin(), inside.end(), 1));
  if (n_inside == 0) return 0;
  const Mask enclosed = inside_mask(p, dist, std::max(s.seal_gaps_below_m, s.entrances_below_m));
  Mask around(inside.size(), 0);
  std::size_t n = 0;
  for (std::size_t i = 0; i < inside.size(); ++i)
    if (p.cells[i] == OccupancyPlan::kFree && !inside[i] && !enclosed[i]) around[i] = 1, ++n;
  if (4 * n_inside < n_inside + n) {
    warning = "the building's inside (" + fmt_g(n_inside * p.resolution_m * p.resolution_m, 4) +
              " m2) is under a quarter of the plan's free space, so the space around it is left "
              "free: an outer wall may have an opening wider than floorplan.entrances_below_m (" +
              fmt_g(s.entrances_below_m, 3) + " m)";
    return 0;
  }
  for (std::size_t i = 0; i < around.size(); ++i) outer[i] = outer[i] || around[i];
  return n;
}

}  // namespace

World build_plan_world(const OccupancyPlan& input, const FloorPlanSettings& s,
                       const std::string& name) {
  if (input.width <= 0 || input.height <= 0) throw Error(name, "empty plan");
  if (!(s.wall_height_m > 0)) throw Error(name, "wall_height_m must be > 0");
  if (!(s.door_height_m > 0 && s.door_height_m <= s.wall_height_m))
    throw Error(name, "door_height_m must lie in (0, wall_height_m]");
  OccupancyPlan p = input;
  close_diagonal_gaps(p);
  World world;
  world.name = name;
  const FreeAreas areas = s.unknown == UnknownCells::kFree ? FreeAreas{} : free_areas(p);
  Mask outer = s.unknown == UnknownCells::kFree ? Mask{} : outer_cells(p, areas);
  const auto mark_outer = [&] {
    for (std::size_t i = 0; i < outer.size(); ++i)
      if (outer[i])
        p.cells[i] =
            s.unknown == UnknownCells::kSolid ? OccupancyPlan::kOccupied : OccupancyPlan::kUnknown;
  };
  mark_outer();
  const auto n_outer = std::count(outer.begin(), outer.end(), 1);
  // Doors are read off the plan as drawn: the surroundings made solid below would make every
  // outer wall look thick, and a corridor's narrowing beside it a door.
  const OccupancyPlan drawn = p;
  // A plan on free background (not a SLAM map): the free space around the building is no more
  // the building than unknown space is, and a simulated robot must not drive out into it.
  const bool slam_map = s.unknown != UnknownCells::kFree && unknown_around(input);
  Mask drawn_inside;  // the inside as drawn, before the surroundings are made solid
  std::string around_warning;
  const auto n_around = s.unknown == UnknownCells::kFree || slam_map
                            ? 0
                            : mark_surroundings(p, s, outer, drawn_inside, around_warning);
  mark_outer();
  Mask walls(p.cells.size());
  for (std::size_t i = 0; i < walls.size(); ++i) walls[i] = p.cells[i] == OccupancyPlan::kOccupied;
  for (const Rect& rc : rectangles_of(walls, p.width, p.height))
    add_cells(world.mesh, p, rc, 0.0, s.wall_height_m);
  add_floor_and_ceiling(world.mesh, p, outer, s.unknown != UnknownCells::kVoid, s.ceiling_height_m);
  const double cell2 = p.resolution_m * p.resolution_m;
  if (n_outer > 0)
    world.notes.push_back(fmt_g(static_cast<double>(n_outer) * cell2, 4) +
                          " m2 of unknown or cut-off cells made " + to_string(s.unknown) +
                          " (floorplan.unknown)");
  if (n_around > 0)
    world.notes.push_back(fmt_g(static_cast<double>(n_around) * cell2, 4) +
                          " m2 of free space around the building made " + to_string(s.unknown) +
                          " (floorplan.unknown)");
  if (!around_warning.empty()) world.warnings.push_back(around_warning);
  // The void bounds the start as a wall does.
  Mask bounds = walls;
  for (std::size_t i = 0; i < outer.size(); ++i) bounds[i] = bounds[i] || outer[i];
  // The main area is never outer: marking the outer cells leaves it as it was.
  if (slam_map) drawn_inside = areas.main_mask();
  set_inside_and_start(world, p, bounds, s, drawn_inside.empty() ? nullptr : &drawn_inside,
                       slam_map);
  add_doors(world, drawn, s);
  return world;
}

}  // namespace gridnbv
