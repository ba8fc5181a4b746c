#include "gridnbv/grid/nav_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <numbers>

#include "gridnbv/core/error.hpp"
#include "test_util.hpp"

namespace gridnbv {
namespace {

// Points at the centres of a rectangle of 5 cm cells [x0, x1) x [y0, y1), at each height in zs.
void fill(PointCloud& c, double x0, double y0, double x1, double y1,
          std::initializer_list<double> zs) {
  for (double x = x0 + 0.025; x < x1; x += 0.05)
    for (double y = y0 + 0.025; y < y1; y += 0.05)
      for (double z : zs) c.points.emplace_back(x, y, z);
}

// A floor plane z(x, y) sampled at every cell centre.
template <class F>
void floor_fn(PointCloud& c, double x0, double y0, double x1, double y1, F z) {
  for (double x = x0 + 0.025; x < x1; x += 0.05)
    for (double y = y0 + 0.025; y < y1; y += 0.05) c.points.emplace_back(x, y, z(x, y));
}

Eigen::Vector2i at(const NavGrid& g, double x, double y) { return *g.cell_of({x, y}); }

TEST(NavGrid, DirectAndIndirectAttributesPerHeightBand) {
  PointCloud c;
  fill(c, 0, 0, 4, 4, {0.0});                 // floor
  fill(c, 1.0, 1.0, 1.05, 1.05, {0.5});       // a low obstacle (the robot would hit it)
  fill(c, 2.0, 1.0, 2.05, 1.05, {1.5});       // a high obstacle only (an overhang)
  fill(c, 3.0, 1.0, 3.05, 1.05, {0.5, 1.5});  // low and high: a wall
  fill(c, 2.0, 3.0, 2.05, 3.05, {2.6});       // the ceiling: explored, no obstacle
  fill(c, 5.0, 5.0, 5.05, 5.05, {2.6});       // ceiling only, no floor seen
  NavGrid g;
  const InsertStats st = g.insert(c);
  EXPECT_EQ(st.points, c.size());
  auto flags = [&](double x, double y) {
    const auto p = at(g, x, y);
    return g.cell(p.x(), p.y()).flags;
  };
  EXPECT_EQ(flags(0.5, 0.5) & (kExplored | kGround | kLowObstacle | kHighObstacle),
            kExplored | kGround);
  EXPECT_TRUE(flags(1.01, 1.01) & kLowObstacle);
  EXPECT_FALSE(flags(1.01, 1.01) & (kHighObstacle | kGround | kWall));
  EXPECT_TRUE(flags(2.01, 1.01) & kHighObstacle);
  EXPECT_TRUE(flags(2.01, 1.01) & kGround);  // drivable below an overhang
  EXPECT_FALSE(flags(2.01, 1.01) & (kLowObstacle | kWall));
  EXPECT_TRUE(flags(3.01, 1.01) & kWall);
  EXPECT_EQ(flags(2.01, 3.01) & (kGround | kHighObstacle | kLowObstacle), kGround);
  EXPECT_EQ(flags(5.01, 5.01) & (kExplored | kGround | kHighObstacle), kExplored);
  const auto p = at(g, 3.01, 1.01);
  EXPECT_NEAR(g.min_z(p.x(), p.y()), 0.0, 1e-3);
  EXPECT_NEAR(g.max_z(p.x(), p.y()), 1.5, 1e-3);
  EXPECT_FALSE(g.is_explored(at(g, 4.5, 4.5).x(), at(g, 4.5, 4.5).y()));
}

TEST(NavGrid, NearObstacleInflatesLowObstaclesByTheRobotRadius) {
  PointCloud c;
  fill(c, 0, 0, 4, 4, {0.0});
  fill(c, 2.0, 2.0, 2.05, 2.05, {0.3});
  GridSettings s;
  s.robot_radius_m = 0.3;
  NavGrid g(s);
  g.insert(c);
  const auto o = at(g, 2.025, 2.025);
  EXPECT_FALSE(g.is_near_obstacle(o.x(), o.y()));  // the obstacle itself
  EXPECT_TRUE(g.has_low_obstacle(o.x(), o.y()));
  EXPECT_TRUE(g.is_near_obstacle(o.x() + 6, o.y()));       // 0.30 m
  EXPECT_TRUE(g.is_near_obstacle(o.x() + 4, o.y() + 4));   // 0.28 m
  EXPECT_FALSE(g.is_near_obstacle(o.x() + 7, o.y()));      // 0.35 m
  EXPECT_FALSE(g.is_near_obstacle(o.x() + 5, o.y() + 5));  // 0.35 m
  EXPECT_FALSE(g.is_drivable(o.x() + 3, o.y()));
  EXPECT_TRUE(g.is_drivable(o.x() + 8, o.y()));
}

TEST(NavGrid, StepsDownAndUpAreNotDrivable) {
  PointCloud c;
  fill(c, 0, 0, 2, 2, {0.0});
  fill(c, 2, 0, 4, 2, {-0.15});  // a step down at x = 2
  fill(c, 0, 2, 4, 4, {0.0});
  fill(c, 0, 4, 4, 6, {0.12});  // a step up at y = 4
  NavGrid g;
  g.insert(c);
  auto step = [&](double x, double y) {
    const auto p = at(g, x, y);
    return g.is_step(p.x(), p.y());
  };
  auto drivable = [&](double x, double y) {
    const auto p = at(g, x, y);
    return g.is_drivable(p.x(), p.y());
  };
  EXPECT_TRUE(step(1.99, 1.0));
  EXPECT_TRUE(step(2.01, 1.0));
  EXPECT_FALSE(step(1.5, 1.0));
  EXPECT_FALSE(step(2.5, 1.0));
  EXPECT_TRUE(step(1.0, 3.99));
  EXPECT_TRUE(step(1.0, 4.01));
  EXPECT_FALSE(step(1.0, 4.5));
  EXPECT_TRUE(drivable(1.0, 3.0));
  EXPECT_TRUE(drivable(2.5, 1.0));  // the lower level is ground, only its edge is not drivable
  EXPECT_FALSE(drivable(2.01, 1.0));
  // The upper level's points are its ground, not low obstacles.
  const auto up = at(g, 1.0, 5.0);
  EXPECT_TRUE(g.is_ground(up.x(), up.y()));
}

// Issue 26: a step is a height change the points show, not a cell whose floor was not sampled.
// A wall seen from afar has no floor points at its foot: its cells' lowest points lie 2 to 30 cm
// up, within the ground band (a wall cell 7 cm up even counts as ground: its points below 8 cm).
TEST(NavGrid, UnsampledFloorAtAWallsFootIsNoStep) {
  PointCloud c;
  fill(c, 0, 0, 2, 2, {0.0});
  fill(c, 2, 0, 2.1, 2, {0.2, 0.5, 1.5});     // wall cells, their lowest points 20 cm up
  fill(c, 0, 2, 2.1, 2.1, {0.07, 0.5, 1.5});  // another wall, lowest points 7 cm up
  NavGrid g;
  g.insert(c);
  std::size_t steps = 0;
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) steps += g.is_step(x, y);
  EXPECT_EQ(steps, 0u);
  EXPECT_TRUE(g.is_drivable(at(g, 1.5, 1.0).x(), at(g, 1.5, 1.0).y()));
  // A real step beside a wall is still one: two levels of several cells each.
  fill(c, 0, -2, 2, 0, {-0.15});
  NavGrid h;
  h.insert(c);
  EXPECT_TRUE(h.is_step(at(h, 1.0, 0.01).x(), at(h, 1.0, 0.01).y()));
  EXPECT_TRUE(h.is_step(at(h, 1.0, -0.01).x(), at(h, 1.0, -0.01).y()));
}

TEST(NavGrid, UnexploredHolesAreNotDrivableNextToThem) {
  PointCloud c;
  for (double x = 0.025; x < 3; x += 0.05)
    for (double y = 0.025; y < 3; y += 0.05)
      if (!(x > 1.4 && x < 1.6 && y > 1.4 && y < 1.6)) c.points.emplace_back(x, y, 0.0);
  NavGrid g;
  g.insert(c);
  const auto h = at(g, 1.5, 1.5);
  EXPECT_FALSE(g.is_explored(h.x(), h.y()));
  EXPECT_FALSE(g.is_drivable(h.x() - 2, h.y()));  // next to the hole
  EXPECT_TRUE(g.is_drivable(h.x() - 4, h.y()));
}

TEST(NavGrid, RampsUnderTheSlopeLimitStayDrivable) {
  GridSettings s;
  s.slope_max_deg = 10.0;
  for (const double deg : {5.0, 20.0}) {
    PointCloud c;
    const double k = std::tan(deg * std::numbers::pi / 180.0);
    fill(c, 0, 0, 2, 2, {0.0});
    floor_fn(c, 2, 0, 2.0 + 0.25 / k, 2, [&](double x, double) { return (x - 2.0) * k; });
    NavGrid g(s);
    g.insert(c);
    const auto mid = at(g, 2.0 + 0.12 / k, 1.0);  // halfway up (0.12 m above the floor)
    EXPECT_TRUE(g.is_ground(mid.x(), mid.y())) << deg;
    EXPECT_EQ(g.is_drivable(mid.x(), mid.y()), deg < 10.0) << deg;
  }
}

TEST(NavGrid, IncrementalInsertionEqualsOneBatchAndClearedAgain) {
  PointCloud a, b;
  fill(a, 0, 0, 3, 3, {0.0});
  fill(a, 1, 1, 1.2, 1.2, {0.4});
  fill(b, 2, 2, 5, 5, {-0.01});
  fill(b, 4, 0, 4.1, 5, {0.2, 1.2, 2.0});
  fill(b, 0.9, 0.9, 1.1, 1.1, {-0.2});  // lowers the ground under the old obstacle
  NavGrid inc;
  inc.insert(a);
  const std::size_t explored_a = inc.count(kExplored);
  const InsertStats st = inc.insert(b);
  EXPECT_GT(st.cells_rechecked, 0u);
  EXPECT_EQ(st.cells_newly_explored, inc.count(kExplored) - explored_a);
  EXPECT_LT(st.cells_newly_explored, st.cells_touched);  // b also touches cells a explored
  PointCloud ab = a;
  ab.append(b);
  NavGrid batch;
  batch.insert(ab);
  NavGrid rebuilt;
  rebuilt.insert(b);
  rebuilt.clear();
  rebuilt.insert(a);
  rebuilt.insert(b);
  // Same attributes at every place (the extents may differ: growth depends on the order).
  for (const NavGrid* g : {&batch, &rebuilt}) {
    std::size_t compared = 0;
    for (int y = 0; y < inc.height(); ++y)
      for (int x = 0; x < inc.width(); ++x) {
        const GridCell& p = inc.cell(x, y);
        const auto q = g->cell_of(inc.cell_center(x, y));
        if (!q) {
          ASSERT_FALSE(p.flags & kExplored);
          continue;
        }
        const GridCell& o = g->cell(q->x(), q->y());
        ASSERT_EQ(p.flags, o.flags) << x << "," << y;
        ASSERT_EQ(inc.near_count(x, y), g->near_count(q->x(), q->y())) << x << "," << y;
        ASSERT_EQ(p.z_min_mm, o.z_min_mm);
        ASSERT_EQ(p.bins, o.bins);
        compared += (p.flags & kExplored) != 0;
      }
    EXPECT_GT(compared, 5000u);
  }
}

TEST(NavGrid, GrowsWithDataAndRefusesUnboundedGrowth) {
  NavGrid g;
  PointCloud c;
  fill(c, 0, 0, 1, 1, {0.0});
  g.insert(c);
  const int w = g.width();
  PointCloud far;
  fill(far, -30, 40, -29, 41, {0.0});
  EXPECT_TRUE(g.insert(far).grew);
  EXPECT_GT(g.width(), w);
  EXPECT_TRUE(g.is_explored(at(g, 0.5, 0.5).x(), at(g, 0.5, 0.5).y()));  // old data kept in place
  EXPECT_TRUE(g.is_explored(at(g, -29.5, 40.5).x(), at(g, -29.5, 40.5).y()));
  PointCloud wild;
  wild.points = {Vec3f(0, 0, 0), Vec3f(1e6f, 1e6f, 0)};
  EXPECT_THROW(g.insert(wild), Error);
  // No-returns are not surfaces.
  PointCloud nr;
  nr.points = {Vec3f(100, 100, 0)};
  nr.returned = {0};
  EXPECT_EQ(g.insert(nr).points, 0u);
}

// A point inside the grid but in its outermost cells (the grid grew for something else, say void
// marks) must still find every cell a recheck reads inside the grid: it grows the grid.
TEST(NavGrid, PointsAtTheGridsEdgeGrowIt) {
  NavGrid g;
  PointCloud c;
  fill(c, 0, 0, 1, 1, {0.0});
  g.insert(c);
  for (const Vec2& corner : {g.cell_center(0, 0), g.cell_center(g.width() - 1, g.height() - 1)}) {
    PointCloud edge;
    edge.points.emplace_back(static_cast<float>(corner.x()), static_cast<float>(corner.y()), 0.0f);
    edge.points.emplace_back(static_cast<float>(corner.x()), static_cast<float>(corner.y()), 0.5f);
    EXPECT_TRUE(g.insert(edge).grew);
    const auto p = at(g, corner.x(), corner.y());
    EXPECT_GE(std::min({p.x(), p.y(), g.width() - 1 - p.x(), g.height() - 1 - p.y()}), 12);
    EXPECT_TRUE(g.has_low_obstacle(p.x(), p.y()));
  }
}

TEST(NavGrid, EighteenBytesPerCell) {
  EXPECT_EQ(sizeof(GridCell) + 2 * sizeof(std::uint16_t), 18u);
  PointCloud c;
  fill(c, 0, 0, 10, 10, {0.0});
  NavGrid g;
  g.insert(c);
  EXPECT_EQ(g.memory_bytes(), static_cast<std::size_t>(g.width()) * g.height() * 18);
}

// Issue 20, item 4: a gap of 0.6 m stops drivable cells (0.35 m inflation) but not passable ones
// (more than 0.28 m from both sides); 0.5 m stops both.
TEST(NavGrid, PassableCellsKeepThePassageRadiusFromObstacles) {
  for (const double gap : {0.6, 0.5}) {
    PointCloud c;
    fill(c, 0, 0, 4, 4, {0.0});
    fill(c, 2.0, 0, 2.05, 2.0, {0.5});
    fill(c, 2.0, 2.0 + gap, 2.05, 4.0, {0.5});
    NavGrid g;
    g.insert(c);
    bool passable = false, drivable = false;
    for (double y = 2.0; y < 2.0 + gap; y += 0.05) {
      const auto p = at(g, 2.025, y + 0.025);
      passable = passable || g.is_passable(p.x(), p.y());
      drivable = drivable || g.is_drivable(p.x(), p.y());
      EXPECT_TRUE(!g.is_drivable(p.x(), p.y()) || g.is_passable(p.x(), p.y()));
    }
    EXPECT_FALSE(drivable) << gap;
    EXPECT_EQ(passable, gap > 0.5) << gap;
  }
}

TEST(NavGrid, SaveLoadRoundTripAndBadFiles) {
  test::TempDir tmp;
  PointCloud c;
  fill(c, 0, 0, 3, 2, {0.0});
  fill(c, 1, 1, 1.5, 1.5, {0.5, 1.5});
  GridSettings s;
  s.robot_radius_m = 0.25;
  s.passage_radius_m = 0.2;
  NavGrid g(s);
  g.insert(c);
  g.save(tmp.file("g.gnbv"));
  const NavGrid h = NavGrid::load(tmp.file("g.gnbv"));
  EXPECT_EQ(h.settings().robot_radius_m, 0.25);
  ASSERT_EQ(h.cells().size(), g.cells().size());
  EXPECT_EQ(0,
            std::memcmp(h.cells().data(), g.cells().data(), g.cells().size() * sizeof(GridCell)));
  EXPECT_EQ(h.settings().passage_radius_m, 0.2);
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) {
      ASSERT_EQ(h.near_count(x, y), g.near_count(x, y));
      ASSERT_EQ(h.tight_count(x, y), g.tight_count(x, y));
    }
  {  // A version 2 file (no passage settings, as checkpoints before them) loads with defaults
    // capped at its inflation.
    std::ifstream in(tmp.file("g.gnbv"), std::ios::binary);
    std::string v3((std::istreambuf_iterator<char>(in)), {});
    std::string v2 = v3.substr(0, 16 + 4 + 12 * 8) + v3.substr(16 + 4 + 14 * 8);
    v2[15] = 2;
    v2[16] = 12;
    test::write_text(tmp.file("v2.gnbv"), v2);
    const NavGrid o = NavGrid::load(tmp.file("v2.gnbv"));
    EXPECT_EQ(o.settings().passage_radius_m, std::min(GridSettings{}.passage_radius_m, 0.25));
    EXPECT_EQ(o.settings().passage_cost, GridSettings{}.passage_cost);
    EXPECT_EQ(0,
              std::memcmp(o.cells().data(), g.cells().data(), g.cells().size() * sizeof(GridCell)));
  }
  test::write_text(tmp.file("x.gnbv"), "not a grid");
  EXPECT_THROW(NavGrid::load(tmp.file("x.gnbv")), Error);
  std::filesystem::resize_file(tmp.file("g.gnbv"),
                               std::filesystem::file_size(tmp.file("g.gnbv")) - 5);
  EXPECT_THROW(NavGrid::load(tmp.file("g.gnbv")), Error);
  EXPECT_THROW(NavGrid::load(tmp.file("none.gnbv")), Error);
}

TEST(NavGrid, ImpossibleSettingsAreRejected) {
  GridSettings s;
  s.robot_height_m = 3.0;
  EXPECT_THROW(NavGrid{s}, Error);
  s = {};
  s.cell_m = std::nan("");
  EXPECT_THROW(NavGrid{s}, Error);
  s = {};
  s.ceiling_cutoff_m = 3.5;
  EXPECT_THROW(NavGrid{s}, Error);
  s = {};
  s.passage_radius_m = 0.5;  // more than robot_radius_m
  EXPECT_THROW(NavGrid{s}, Error);
  s = {};
  s.passage_cost = -1.0;
  EXPECT_THROW(NavGrid{s}, Error);
}

}  // namespace
}  // namespace gridnbv
