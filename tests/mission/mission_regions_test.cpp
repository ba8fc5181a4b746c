// The regions of a whole mission's grid against the built-in worlds' rooms and doors.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "gridnbv/mission/simulated_mission.hpp"
#include "gridnbv/world/load.hpp"
#include "test_util.hpp"

namespace gridnbv {
namespace {

MissionReport mission(const std::string& world, PoseSource poses, const std::string& out) {
  MissionOptions o;
  o.world = world;
  o.out_dir = out;
  o.images = false;
  Config c;
  c.explorer.pose_source = poses;
  return run_simulated_mission(o, c);
}

// Every room of the world one region of type room, the corridor one of type corridor, the
// doors found where the world has them.
void expect_rooms_and_corridor(const MissionReport& r, int rooms) {
  const MissionRegions& m = r.map_regions;
  int room = 0, corridor = 0, hall = 0;
  for (const auto& g : m.regions)
    ++(g.type == RegionType::kRoom ? room : g.type == RegionType::kFloor ? corridor : hall);
  EXPECT_EQ(m.regions.size(), static_cast<std::size_t>(rooms + 1));
  EXPECT_EQ(room, rooms);
  EXPECT_EQ(corridor, 1);
  EXPECT_EQ(hall, 0);
  ASSERT_TRUE(m.rooms && m.door_score);
  EXPECT_GE(m.rooms->recall, 0.95);
  EXPECT_GE(m.rooms->precision, 0.95);
  EXPECT_GE(m.door_score->precision, 0.95);
  EXPECT_GE(m.door_score->recall, 0.95);
}

// While exploring (regions.rule shape, the default): every region the explorer entered typed
// as the world's room there is (the clinic's 10 m rooms are longer than the scanner's range, and
// the no-return rule takes them for floors).
void expect_typed_on_entry(const MissionReport& r, const std::string& world, int regions) {
  const World w = load_world(world);
  ASSERT_EQ(r.exploration.regions.size(), static_cast<std::size_t>(regions));
  for (const RegionRecord& rec : r.exploration.regions) {
    const auto room = std::find_if(w.rooms.begin(), w.rooms.end(),
                                   [&](const Room& m) { return m.contains(rec.spot); });
    ASSERT_NE(room, w.rooms.end()) << rec.spot.transpose();
    EXPECT_EQ(rec.type, room->type) << room->name << " " << rec.width_m << " m wide";
  }
}

TEST(MissionRegions, TheLabsRoomsCorridorAndDoors) {
  test::TempDir tmp;
  const MissionReport r = mission("builtin:lab", PoseSource::kRegistration, tmp.file("lab"));
  expect_rooms_and_corridor(r, 3);
  expect_typed_on_entry(r, "builtin:lab", 4);
}

TEST(MissionRegions, TheClinicsRoomsCorridorAndDoors) {
  test::TempDir tmp;
  const MissionReport r = mission("builtin:clinic", PoseSource::kGroundTruth, tmp.file("c"));
  expect_rooms_and_corridor(r, 10);
  expect_typed_on_entry(r, "builtin:clinic", 11);
}

// A world that knows neither rooms nor doors (a mesh, an SDF world): the mission still writes its
// regions, with no score.
TEST(MissionRegions, AWorldWithoutRoomsOrDoors) {
  test::TempDir tmp;
  test::write_text(tmp.file("box.yaml"), R"(gridnbv_world: 1
ceiling_height_m: 2.5
defaults: {wall_height_m: 2.5, wall_thickness_m: 0.15}
walls:
  - {points: [[0, 0], [5, 0], [5, 4], [0, 4]], closed: true}
start: {x: 2.5, y: 2.0, yaw_deg: 0}
)");
  const MissionReport r = mission(tmp.file("box.yaml"), PoseSource::kGroundTruth, tmp.file("out"));
  EXPECT_FALSE(r.map_regions.rooms);
  EXPECT_FALSE(r.map_regions.door_score);
  ASSERT_EQ(r.map_regions.regions.size(), 1u);
  EXPECT_EQ(r.map_regions.regions[0].type, RegionType::kRoom);
  EXPECT_TRUE(std::filesystem::exists(tmp.file("out") + "/regions.json"));
  EXPECT_TRUE(std::filesystem::exists(tmp.file("out") + "/summary.json"));
}

}  // namespace
}  // namespace gridnbv
