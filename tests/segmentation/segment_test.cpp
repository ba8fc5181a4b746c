#include "gridnbv/segmentation/segment.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "../test_util.hpp"
#include "gridnbv/core/error.hpp"
#include "gridnbv/core/random.hpp"
#include "gridnbv/core/raster_distance.hpp"
#include "gridnbv/mission/segment_files.hpp"

namespace gridnbv {
namespace {

// A plan drawn in metres on a raster of 5 cm cells: everything blocked, then free rectangles
// carved and blocked ones put back.
struct Plan {
  FreeSpaceMap m;
  Plan(double w_m, double h_m) {
    m.cell_m = 0.05;
    m.width = static_cast<int>(std::lround(w_m / m.cell_m));
    m.height = static_cast<int>(std::lround(h_m / m.cell_m));
    m.free.assign(static_cast<std::size_t>(m.width) * m.height, 0);
  }
  void set(double x0, double y0, double x1, double y1, std::uint8_t v) {
    for (int r = 0; r < m.height; ++r)
      for (int c = 0; c < m.width; ++c) {
        const double x = (c + 0.5) * m.cell_m, y = (r + 0.5) * m.cell_m;
        if (x >= x0 && x < x1 && y >= y0 && y < y1)
          m.free[static_cast<std::size_t>(r) * m.width + c] = v;
      }
  }
  void room(double x0, double y0, double x1, double y1) { set(x0, y0, x1, y1, 1); }
  void block(double x0, double y0, double x1, double y1) { set(x0, y0, x1, y1, 0); }
  int region_at(const Segmentation& s, double x, double y) const {
    return s.at(static_cast<int>(x / m.cell_m), static_cast<int>(y / m.cell_m));
  }
};

TEST(Segmentation, EuclideanDistanceIsExact) {
  Rng rng(7);
  const int w = 37, h = 23;
  std::vector<std::uint8_t> seed(w * h, 0);
  for (auto& s : seed) s = rng.uniform() < 0.03;
  const std::vector<float> d2 = euclidean_distance_sq(seed, w, h);
  for (int i = 0; i < w * h; ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (int j = 0; j < w * h; ++j)
      if (seed[j])
        best = std::min(best, std::pow(i % w - j % w, 2.0) + std::pow(i / w - j / w, 2.0));
    EXPECT_EQ(d2[i], static_cast<float>(best)) << "cell " << i;
  }
  EXPECT_TRUE(std::isinf(euclidean_distance_sq(std::vector<std::uint8_t>(6, 0), 3, 2)[0]));
}

TEST(Segmentation, TwoRoomsAndTheirDoor) {
  Plan p(10.2, 5.2);
  p.room(0.1, 0.1, 10.1, 5.1);
  p.block(5.0, 0.0, 5.2, 5.2);
  p.room(5.0, 2.0, 5.2, 2.9);  // a 0.9 m door
  const Segmentation s = segment_free_space(p.m);
  ASSERT_EQ(s.regions.size(), 2u);
  EXPECT_NE(p.region_at(s, 2.0, 2.5), p.region_at(s, 8.0, 2.5));
  ASSERT_EQ(s.doors.size(), 1u);
  EXPECT_NEAR(s.doors[0].width_m, 0.9, 0.1);
  EXPECT_NEAR(s.doors[0].center_px.x() * p.m.cell_m, 5.1, 0.3);
  EXPECT_NEAR(s.doors[0].center_px.y() * p.m.cell_m, 2.45, 0.1);
  for (const auto& r : s.regions) {
    EXPECT_EQ(r.type, RegionType::kRoom);
    EXPECT_NEAR(r.area_m2, 24.5, 0.5);
    EXPECT_EQ(r.neighbours.size(), 1u);
  }
}

// A corridor with three rooms off it and a hall at its end with two more doors: the types by
// shape and connections.
TEST(Segmentation, CorridorRoomsAndHall) {
  Plan p(34.0, 12.0);
  p.room(0.2, 0.2, 20.0, 2.2);  // corridor, 2 m wide
  for (int i = 0; i < 3; ++i) {
    const double x0 = 0.2 + 6.6 * i;
    p.room(x0, 2.4, x0 + 6.4, 7.8);
    p.room(x0 + 2.0, 2.2, x0 + 2.9, 2.4);  // door
  }
  p.room(20.2, 0.2, 33.8, 7.8);   // a 13.6 x 7.6 m hall
  p.room(20.0, 0.7, 20.2, 1.7);   // open to the corridor
  p.room(19.8, 5.0, 20.2, 5.9);   // a door to the third room
  p.room(24.0, 8.0, 30.0, 11.8);  // and one more room
  p.room(26.0, 7.8, 26.9, 8.0);
  const Segmentation s = segment_free_space(p.m);
  ASSERT_EQ(s.regions.size(), 6u);
  const int corridor = p.region_at(s, 10.0, 1.2), hall = p.region_at(s, 27.0, 4.0);
  EXPECT_EQ(s.regions[corridor - 1].type, RegionType::kFloor);
  EXPECT_EQ(s.regions[hall - 1].type, RegionType::kHall);
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(s.regions[p.region_at(s, 3.4 + 6.6 * i, 5.0) - 1].type, RegionType::kRoom);
  EXPECT_EQ(s.regions[p.region_at(s, 27.0, 10.0) - 1].type, RegionType::kRoom);
  EXPECT_EQ(s.doors.size(), 6u);
}

// Chair legs and a column standing free do not cut a room; a bench narrowing a corridor does not
// cut the corridor; a niche below the minimum area joins its room.
TEST(Segmentation, ClutterNarrowingsAndNichesCutNothing) {
  Plan p(20.4, 7.4);
  p.room(0.2, 0.2, 20.2, 2.6);    // corridor 2.4 m
  p.block(9.0, 2.15, 11.0, 2.6);  // a bench: 1.95 m left
  p.room(0.2, 2.8, 8.2, 7.2);     // a room with a door to the corridor
  p.room(3.0, 2.6, 3.9, 2.8);
  for (double x = 1.0; x < 8.0; x += 0.7)
    for (double y = 3.5; y < 7.0; y += 0.7) p.block(x, y, x + 0.1, y + 0.1);  // legs
  p.block(5.0, 4.0, 5.4, 4.4);                                                // a column
  p.room(8.2, 6.0, 9.2, 7.0);                                                 // a 1 m² niche
  const Segmentation s = segment_free_space(p.m);
  EXPECT_EQ(s.regions.size(), 2u);
  EXPECT_EQ(p.region_at(s, 1.0, 1.0), p.region_at(s, 19.0, 1.0));
  EXPECT_EQ(p.region_at(s, 8.7, 6.5), p.region_at(s, 2.0, 5.0));
  EXPECT_EQ(s.regions[p.region_at(s, 1.0, 1.0) - 1].type, RegionType::kFloor);
  EXPECT_EQ(p.region_at(s, 1.05, 3.55), 0);  // a leg is no free space
}

TEST(Segmentation, OnlyTheLargestFreeAreaUnlessAsked) {
  Plan p(12.0, 5.0);
  p.room(0.2, 0.2, 6.0, 4.8);
  p.room(7.0, 0.2, 11.8, 4.8);  // closed off
  EXPECT_EQ(segment_free_space(p.m).regions.size(), 1u);
  SegmentSettings all;
  all.largest_component_only = false;
  EXPECT_EQ(segment_free_space(p.m, all).regions.size(), 2u);
}

// A map with free background around a closed building (b31-like): only the inside is segmented,
// unless asked; the building's door (0.9 m) does not connect the two.
TEST(Segmentation, TheFreeSpaceAroundABuildingIsNotPartOfIt) {
  OccupancyPlan plan;
  plan.width = 200, plan.height = 160, plan.resolution_m = 0.05;
  plan.cells.assign(static_cast<std::size_t>(plan.width) * plan.height, OccupancyPlan::kFree);
  for (int r = 40; r < 120; ++r)
    for (int c = 40; c < 160; ++c) {
      const bool wall = r < 43 || r >= 117 || c < 43 || c >= 157;
      const bool door = c < 43 && r >= 70 && r < 88;
      if (wall && !door) plan.cells[static_cast<std::size_t>(r) * plan.width + c] = 1;
    }
  const SegmentSource inside = segment_source_from_plan(plan, "b.png", true, 1.0);
  const Segmentation s = segment_free_space(inside.map);
  ASSERT_EQ(s.regions.size(), 1u);
  EXPECT_NEAR(s.regions[0].area_m2, 5.7 * 3.7, 0.3);
  EXPECT_EQ(s.at(10, 10), 0);
  const SegmentSource all = segment_source_from_plan(plan, "b.png", false);
  EXPECT_EQ(segment_free_space(all.map).regions.size(), 2u);
}

TEST(Segmentation, BadInputAndSettingsAreErrors) {
  FreeSpaceMap m;
  EXPECT_THROW(segment_free_space(m), Error);
  m.width = 2, m.height = 2, m.free = {1, 1, 1};
  EXPECT_THROW(segment_free_space(m), Error);
  m.free.push_back(1);
  for (const double bad : {std::nan(""), 1e-300, 0.0, 1e300}) {
    m.cell_m = bad;
    EXPECT_THROW(segment_free_space(m), Error) << bad;
  }
  m.cell_m = 0.05;
  EXPECT_NO_THROW(segment_free_space(m));
  SegmentSettings s;
  s.door_max_width_share = 1.5;
  EXPECT_THROW(s.validate(), Error);
  s = {};
  s.door_min_width_m = 2.0;
  EXPECT_THROW(s.validate(), Error);
  s = {};
  s.clutter_max_area_m2 = std::numeric_limits<double>::infinity();
  EXPECT_THROW(s.validate(), Error);
}

TEST(Segmentation, ScoresFollowTheBenchmarksProtocol) {
  // Two rooms of 200 cells each; a segmentation that joins them and one that gets them right.
  std::vector<int> truth(400, 1);
  std::fill(truth.begin() + 200, truth.end(), 2);
  std::vector<std::uint16_t> joined(400, 1), right(400, 1);
  std::fill(right.begin() + 200, right.end(), 2);
  SegmentationScore s = score_segmentation(right, truth);
  EXPECT_DOUBLE_EQ(s.recall, 1.0);
  EXPECT_DOUBLE_EQ(s.precision, 1.0);
  s = score_segmentation(joined, truth);
  EXPECT_DOUBLE_EQ(s.recall, 1.0);
  EXPECT_DOUBLE_EQ(s.precision, 0.5);
  // Segments and rooms of at most 100 cells are left out.
  std::fill(right.begin(), right.begin() + 50, 3);
  s = score_segmentation(right, truth);
  EXPECT_EQ(s.segments, 2);
  EXPECT_DOUBLE_EQ(s.recall, 0.875);
  const DoorScore d = score_doors({{0, 0}, {5, 0}, {5.2, 0}}, {{0.1, 0}, {5.1, 0}, {9, 9}});
  EXPECT_EQ(d.matched, 2);
  EXPECT_NEAR(d.precision, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(d.recall, 2.0 / 3.0, 1e-12);
}

// The four maps of the room segmentation benchmark in ../shared/data, against their human
// ground truth (docs/segmentation.md states the figures).
void check_benchmark(const char* suffix, double min_recall, double min_precision) {
  double recall = 0, precision = 0;
  int maps = 0;
  for (const std::string name : {"lab_ipa", "office_a", "Freiburg52_scan", "NLB"}) {
    const std::string dir = "floorplans/ipa-room-segmentation/";
    GRIDNBV_REQUIRE_DATA(map, dir + name + suffix + ".png");
    GRIDNBV_REQUIRE_DATA(gt, dir + name + "_gt_segmentation.png");
    SegmentInputOptions o;
    o.meters_per_pixel = 0.05;
    const SegmentSource src = load_segment_source(map, o);
    const Segmentation seg = segment_free_space(src.map);
    const SegmentationScore s = score_segmentation(seg.label, ground_truth_from_image(gt, src));
    EXPECT_GE(s.recall, 0.85) << name << suffix;
    EXPECT_GE(s.precision, 0.9) << name << suffix;
    recall += s.recall, precision += s.precision, ++maps;
  }
  EXPECT_GE(recall / maps, min_recall);
  EXPECT_GE(precision / maps, min_precision);
}

TEST(Segmentation, RoomSegmentationBenchmarkWithoutFurniture) { check_benchmark("", 0.95, 0.95); }
TEST(Segmentation, RoomSegmentationBenchmarkWithFurniture) {
  check_benchmark("_furnitures", 0.90, 0.95);
}

}  // namespace
}  // namespace gridnbv
