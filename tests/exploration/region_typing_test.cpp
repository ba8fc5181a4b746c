#include "gridnbv/exploration/region_typing.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "gridnbv/sensor/rosi.hpp"
#include "gridnbv/world/load.hpp"

namespace gridnbv {
namespace {

// A FastRoomScan ring (Sec. IV) at p, ground-truth poses, into a grid.
NavGrid ring_at(const World& w, const Vec2& p) {
  const RayCaster rc(w.mesh);
  const RosiScanner sc;
  NavGrid g;
  for (int k = 0; k < 4; ++k)
    g.insert(
        sc.scan(rc, sc.sensor_pose({p.x(), p.y(), std::numbers::pi * k / 2}), 7 + k).world_cloud());
  return g;
}

// After its ring, the lab's room A is a room although the obstacle in its middle shadows much of
// it: the unseen is no bound of its width. The corridor, seen from inside over 8 m, is one.
TEST(RegionTyping, TheLabsRoomAndCorridorAfterTheirRings) {
  const World lab = load_world("builtin:lab");
  const SegmentSettings s;
  const NavGrid room_ring = ring_at(lab, {1.5, 4.0});
  const auto room = region_at(room_ring, {1.5, 4.0}, s);
  ASSERT_TRUE(room);
  EXPECT_EQ(room->type, RegionType::kRoom);
  EXPECT_GT(room->width_m, 5.0) << room->area_m2;  // 7 m x 6.5 m less the walls
  const NavGrid corridor_ring = ring_at(lab, {10.0, 1.0});
  const auto corridor = region_at(corridor_ring, {10.0, 1.0}, s);
  ASSERT_TRUE(corridor);
  EXPECT_EQ(corridor->type, RegionType::kFloor);
  EXPECT_NEAR(corridor->width_m, 1.85, 0.2);
  EXPECT_FALSE(region_at(corridor_ring, {500.0, 500.0}, s));  // off the grid
}

// The clinic's corridor seen from its end, and one of its 10 m rooms, longer than the scanner's
// range: the no-return share of both rings is several per cent.
TEST(RegionTyping, TheClinicsCorridorFromItsEndAndALongRoom) {
  const World clinic = load_world("builtin:clinic");
  const SegmentSettings s;
  const auto corridor = region_at(ring_at(clinic, {2.0, 1.2}), {2.0, 1.2}, s);
  ASSERT_TRUE(corridor);
  EXPECT_EQ(corridor->type, RegionType::kFloor) << corridor->elongation;
  const auto room = region_at(ring_at(clinic, {7.0, 6.0}), {7.0, 6.0}, s);
  ASSERT_TRUE(room);
  EXPECT_EQ(room->type, RegionType::kRoom) << room->width_m;
}

TEST(RegionTyping, FreeSpaceRowsFlippedForMapPgm) {
  const NavGrid g = ring_at(load_world("builtin:lab"), {10.0, 1.0});
  const FreeSpaceMap up = grid_free_space(g), down = grid_free_space(g, true);
  const FreeSpaceMap explored = grid_free_space(g, false, FreeCells::kExplored);
  ASSERT_EQ(up.free.size(), down.free.size());
  ASSERT_EQ(up.unknown.size(), up.free.size());
  std::size_t free = 0, seen = 0;
  for (int r = 0; r < up.height; ++r)
    for (int c = 0; c < up.width; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * up.width + c;
      const std::size_t j = static_cast<std::size_t>(up.height - 1 - r) * up.width + c;
      EXPECT_EQ(up.free[i], down.free[j]);
      EXPECT_EQ(up.unknown[i], down.unknown[j]);
      EXPECT_FALSE(up.free[i] && up.unknown[i]);
      EXPECT_TRUE(!up.free[i] || explored.free[i]);  // ground is explored
      free += up.free[i], seen += explored.free[i];
    }
  EXPECT_GT(free, 1000u);
  EXPECT_GT(seen, free);  // beyond the sparse far floor, the ceiling above it
}

}  // namespace
}  // namespace gridnbv
