#include "gridnbv/grid/doors.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "gridnbv/core/error.hpp"
#include "gridnbv/grid/regions.hpp"
#include "gridnbv/grid/ros_map.hpp"
#include "gridnbv/io/png.hpp"
#include "gridnbv/render/grid_image.hpp"
#include "gridnbv/render/plan_image.hpp"
#include "gridnbv/render/step_frame.hpp"
#include "gridnbv/sensor/rosi.hpp"
#include "gridnbv/world/load.hpp"
#include "gridnbv/world/world_spec.hpp"
#include "test_util.hpp"

namespace gridnbv {
namespace {

// FastRoomScan (Sec. IV): n depth images 360/n degrees apart at one spot, ground-truth poses.
std::vector<DepthImage> fast_room_scan(const RayCaster& rc, const RosiScanner& sc, const Vec2& p,
                                       std::uint64_t seed, int n = 4) {
  std::vector<DepthImage> out;
  for (int k = 0; k < n; ++k)
    out.push_back(
        sc.scan(rc, sc.sensor_pose({p.x(), p.y(), 2 * std::numbers::pi * k / n}), seed + k));
  return out;
}

NavGrid grid_of(const World& w, std::initializer_list<Vec2> spots,
                std::vector<std::vector<DepthImage>>* rings = nullptr, std::uint64_t seed = 100) {
  const RayCaster rc(w.mesh);
  const RosiScanner sc;
  NavGrid g;
  for (const Vec2& p : spots) {
    auto ring = fast_room_scan(rc, sc, p, seed);
    seed += 10;
    for (const auto& img : ring) g.insert(img.world_cloud());
    if (rings) rings->push_back(std::move(ring));
  }
  return g;
}

// True doors matched to found ones within tol; returns the unmatched found doors.
int false_doors(const std::vector<Door>& truth, const std::vector<GridDoor>& found, double tol) {
  int extra = 0;
  for (const auto& f : found) {
    bool matched = false;
    for (const auto& t : truth) matched = matched || (t.center - f.center).norm() <= tol;
    extra += !matched;
  }
  return extra;
}

TEST(Doors, WithAndWithoutLintelTooNarrowAndTooWideRejected) {
  const World w = build_world(parse_world_spec(R"(
gridnbv_world: 1
ceiling_height_m: 2.6
defaults: {wall_height_m: 2.6, wall_thickness_m: 0.15}
walls:
  - {points: [[0, 0], [12, 0], [12, 8], [0, 8]], closed: true}
  - {points: [[0, 4], [12, 4]]}
doors:
  - {center: [2, 4], width_m: 0.9, height_m: 2.0}    # a door with a lintel
  - {center: [5, 4], width_m: 0.9, height_m: 2.6}    # an opening without lintel
  - {center: [8, 4], width_m: 0.35, height_m: 2.0}   # too narrow for the robot
  - {center: [10.5, 4], width_m: 2.2, height_m: 2.0} # too wide: a passage
)",
                                               "doors.yaml"));
  const NavGrid g = grid_of(w, {{3, 2}, {9, 2}, {3, 6}, {9, 6}});
  const auto doors = find_doors(g);
  ASSERT_EQ(doors.size(), 2u) << "found " << doors.size();
  int lintel = -1, open = -1;
  for (int i = 0; i < 2; ++i) (doors[i].has_lintel ? lintel : open) = i;
  ASSERT_GE(lintel, 0);
  ASSERT_GE(open, 0);
  EXPECT_NEAR((doors[lintel].center - Vec2(2, 4)).norm(), 0.0, 0.1);
  EXPECT_NEAR((doors[open].center - Vec2(5, 4)).norm(), 0.0, 0.1);
  for (const auto& d : doors) {
    EXPECT_NEAR(d.width_m, 0.9, 0.1);
    EXPECT_NEAR(std::abs(d.normal.y()), 1.0, 1e-6);
    EXPECT_TRUE(d.side_explored[0] && d.side_explored[1]);
    EXPECT_FALSE(d.open());
  }
  // Scanned from one side only, the far side of a door is not explored.
  const NavGrid half = grid_of(w, {{3, 2}});
  const auto one = find_doors(half);
  ASSERT_GE(one.size(), 1u);
  bool open_door = false;
  for (const auto& d : one) open_door = open_door || d.open();
  EXPECT_TRUE(open_door);
}

TEST(Doors, BuiltinLabEveryDoorWithin10cmAndNoFalseDoor) {
  const World lab = load_world("builtin:lab");
  // The same with other noise: detection must not hinge on one draw.
  for (const std::uint64_t seed : {1u, 1000u, 77777u}) {
    const auto d = find_doors(
        grid_of(lab, {{1.5, 4.0}, {10.0, 4.0}, {16.5, 5.0}, {10.0, 1.0}}, nullptr, seed));
    EXPECT_EQ(d.size(), 3u) << "seed " << seed;
    EXPECT_EQ(false_doors(lab.doors, d, 0.1), 0) << "seed " << seed;
  }
  std::vector<std::vector<DepthImage>> rings;
  const NavGrid g = grid_of(lab, {{1.5, 4.0}, {10.0, 4.0}, {16.5, 5.0}, {10.0, 1.0}}, &rings);
  const auto doors = find_doors(g);
  EXPECT_EQ(false_doors(lab.doors, doors, 0.1), 0);
  for (const auto& t : lab.doors) {
    double best = 1e9;
    for (const auto& f : doors) best = std::min(best, (t.center - f.center).norm());
    EXPECT_LE(best, 0.1) << "door at " << t.center.transpose();
  }
  EXPECT_EQ(doors.size(), lab.doors.size());

  // Room vs floor from the FastRoomScan rings: rooms are rooms, the corridor is a floor.
  const char* expect[] = {"room", "room", "room", "corridor"};
  for (std::size_t i = 0; i < rings.size(); ++i) {
    const auto r = classify_region_type(rings[i]);
    EXPECT_STREQ(to_string(r.type), expect[i])
        << "ring " << i << ": no-return share " << r.no_return_share;
  }

  // Regions bounded by walls and doors: the three rooms and the corridor.
  const RegionMap m = segment_regions(g, doors);
  auto region_at = [&](double x, double y) {
    const auto c = g.cell_of({x, y});
    return m.at(c->x(), c->y());
  };
  const int a = region_at(1.5, 3.0), b = region_at(10.0, 3.5), c = region_at(16.5, 4.0),
            corr = region_at(10.0, 1.0);
  EXPECT_GE(a, 0);
  EXPECT_GE(corr, 0);
  EXPECT_NE(a, b);
  EXPECT_NE(a, corr);
  EXPECT_NE(b, c);
  EXPECT_NE(b, corr);
  EXPECT_EQ(m.regions[corr].doors.size(), 3u);

  // A robot stopped at the corridor's edge of door B's opening stands on the door's barrier
  // (no region), but belongs to the corridor; one just inside room B to room B.
  const auto edge = g.cell_of({10.0, 1.84}), inside = g.cell_of({10.0, 2.2});
  EXPECT_LT(m.at(edge->x(), edge->y()), 0);
  EXPECT_EQ(region_near(m, edge->x(), edge->y(), 10), corr);
  EXPECT_EQ(region_near(m, inside->x(), inside->y(), 10), b);
  EXPECT_EQ(region_near(m, 0, 0, 0), -1);  // the grid's corner, unexplored, and no search
}

TEST(Doors, ClinicDoorsOfScannedRoomsAndNoFalseDoor) {
  const World w = load_world("builtin:clinic");
  const NavGrid g = grid_of(w, {{5, 1.2}, {15, 1.2}, {5, 5.4}, {15, 5.4}, {5, -3}, {15, -3}});
  const auto doors = find_doors(g);
  EXPECT_EQ(false_doors(w.doors, doors, 0.1), 0);
  int near_truth = 0;
  for (const auto& t : w.doors)
    for (const auto& f : doors) near_truth += (t.center - f.center).norm() <= 0.1;
  EXPECT_GE(near_truth, 4);
}

// Step images show the explored area (and the robot), scaled to fill their canvas, not the
// unknown the grid also holds around each view.
TEST(GridExport, StepImagesAreCroppedToTheExploredArea) {
  const World lab = load_world("builtin:lab");
  const NavGrid g = grid_of(lab, {{1.5, 4.0}});
  const StepImageSettings s;
  const ImageRgb img =
      render_step_frame(g, find_doors(g), nullptr, {1.5, 4.0, 0.0}, {}, {1, "MakeFirstScan"}, s);
  // The drawn cells' extent in the map area (below the header, left of the legend, above the
  // scale bar).
  const int x_end = s.width_px - 190, y0 = 26, y1 = s.height_px - 40;
  int lo_x = img.width, hi_x = -1, lo_y = img.height, hi_y = -1;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < x_end; ++x)
      if (img.get(x, y) != Rgb{70, 70, 70})
        lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x), lo_y = std::min(lo_y, y),
        hi_y = std::max(hi_y, y);
  const double wide = static_cast<double>(hi_x - lo_x) / x_end,
               tall = static_cast<double>(hi_y - lo_y) / (y1 - y0);
  EXPECT_GT(std::max(wide, tall), 0.7) << wide << " x " << tall;
  const CellWindow outside{0, 0, g.width(), 0};
  EXPECT_THROW(render_grid(g, {}, 2, &outside), Error);
}

TEST(GridExport, PngAndRosMapThatMapServerConventionsReadBack) {
  test::TempDir tmp;
  const World lab = load_world("builtin:lab");
  const NavGrid g = grid_of(lab, {{1.5, 4.0}});
  const auto doors = find_doors(g);
  write_png(tmp.file("grid.png"), render_grid(g, doors));
  write_ros_map(g, tmp.file("map.yaml"));
  // Our own ROS map loader reads it back: walls where the grid has them.
  FloorPlanSettings fs;
  const OccupancyPlan plan = read_ros_map(tmp.file("map.yaml"), fs);
  ASSERT_EQ(plan.width, g.width());
  ASSERT_EQ(plan.height, g.height());
  std::size_t agree = 0, walls = 0;
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) {
      const Vec2 c = g.cell_center(x, y);
      const Vec2 pc = plan.cell_center(x, plan.height - 1 - y);
      ASSERT_NEAR((c - pc).norm(), 0.0, 1e-6);
      if (!g.is_wall(x, y)) continue;
      ++walls;
      agree += plan.at(x, plan.height - 1 - y) == OccupancyPlan::kOccupied;
    }
  EXPECT_GT(walls, 100u);
  EXPECT_EQ(agree, walls);
}

}  // namespace
}  // namespace gridnbv
