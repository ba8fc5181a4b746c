#include "gridnbv/world/world_spec.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <numbers>
#include <sstream>

#include "gridnbv/core/error.hpp"
#include "gridnbv/world/builtin.hpp"
#include "gridnbv/world/load.hpp"
#include "gridnbv/world/ray_caster.hpp"
#include "test_util.hpp"

namespace gridnbv {
namespace {

const char* kRoom = R"(
gridnbv_world: 1
name: box room
ceiling_height_m: 2.5
walls:
  - points: [[0, 0], [4, 0], [4, 6], [0, 6]]
    closed: true
    height_m: 2.5
    thickness_m: 0.2
doors:
  - {center: [2, 0], width_m: 1.0, height_m: 2.0}
boxes:
  - {name: shelf, min: [1, 5, 1.5], max: [3, 5.8, 1.9]}
floor_regions:
  - {name: pit, polygon: [[1, 1], [2, 1], [2, 2], [1, 2]], z_m: -0.3}
ramps:
  - {start: [3, 1], end: [3, 3], width_m: 0.8, z_start_m: 0, z_end_m: 0.2}
rooms:
  - {name: r, polygon: [[0, 0], [4, 0], [4, 6], [0, 6]]}
start: {x: 2, y: 3, yaw_deg: 90}
)";

float down(const RayCaster& rc, double x, double y) {
  return 2.0f - rc.cast_one(Vec3f(x, y, 2.0f), Vec3f(0, 0, -1), 10.0f);
}

TEST(WorldSpec, ParsesAndBuildsEveryElement) {
  const World w = build_world(parse_world_spec(kRoom, "room.yaml"));
  EXPECT_EQ(w.name, "box room");
  ASSERT_EQ(w.doors.size(), 1u);
  EXPECT_NEAR(w.doors[0].center.x(), 2.0, 1e-9);
  EXPECT_TRUE(w.doors[0].has_lintel);
  EXPECT_NEAR(w.floor_area_m2, 24.0, 1e-9);
  ASSERT_TRUE(w.start);
  EXPECT_NEAR(w.start->yaw, deg2rad(90), 1e-12);

  const RayCaster rc(w.mesh);
  // Floor levels seen from above: main floor, pit, ramp at its middle.
  EXPECT_NEAR(down(rc, 0.5, 3.0), 0.0, 1e-4);
  EXPECT_NEAR(down(rc, 1.5, 1.5), -0.3, 1e-4);
  EXPECT_NEAR(down(rc, 3.0, 2.0), 0.1, 1e-4);
  EXPECT_NEAR(down(rc, 3.0, 1.0), 0.0, 1e-3);
  // The shelf overhangs: a ray at 1 m passes under it to the wall's inner face at y = 5.9.
  EXPECT_NEAR(rc.cast_one(Vec3f(2, 3, 1.0f), Vec3f(0, 1, 0), 10), 2.9, 1e-4);
  EXPECT_NEAR(rc.cast_one(Vec3f(2, 3, 1.7f), Vec3f(0, 1, 0), 10), 2.0, 1e-4);
  // Through the door below the lintel, into the lintel above it.
  EXPECT_TRUE(std::isinf(rc.cast_one(Vec3f(2, 3, 1.0f), Vec3f(0, -1, 0), 10)));
  EXPECT_NEAR(rc.cast_one(Vec3f(2, 3, 2.2f), Vec3f(0, -1, 0), 10), 2.9, 1e-4);
  // Beside the door the wall is solid, up to the ceiling.
  EXPECT_NEAR(rc.cast_one(Vec3f(1, 3, 1.0f), Vec3f(0, -1, 0), 10), 2.9, 1e-4);
  EXPECT_NEAR(rc.cast_one(Vec3f(1, 3, 1.0f), Vec3f(0, 0, 1), 10), 1.5, 1e-4);
  // The pit's rim is a riser: a low ray from the pit's floor hits its wall.
  EXPECT_NEAR(rc.cast_one(Vec3f(1.5f, 1.5f, -0.2f), Vec3f(1, 0, 0), 10), 0.5, 1e-4);
}

TEST(WorldSpec, EverySurfaceFacesTheRoomItIsSeenFrom) {
  // Signed distances (Sec. V-A) take their sign from the normal: a surface seen from inside a room
  // must face the viewer (normal against the ray), floors, ceilings, walls, boxes, risers alike.
  const World w = build_world(parse_world_spec(kRoom, "room.yaml"));
  const RayCaster rc(w.mesh);
  int checked = 0;
  for (int i = 0; i < 400; ++i) {
    const double a = 2 * std::numbers::pi * i / 400.0, e = std::sin(i * 0.37) * 1.4;
    const Vec3f d =
        Vec3(std::cos(a) * std::cos(e), std::sin(a) * std::cos(e), std::sin(e)).cast<float>();
    int tri = -1;
    if (std::isinf(rc.cast_one(Vec3f(2.5f, 3.5f, 1.2f), d, 20, &tri))) continue;
    const auto& t = w.mesh.triangles[tri];
    const Vec3f n = (w.mesh.vertices[t[1]] - w.mesh.vertices[t[0]])
                        .cross(w.mesh.vertices[t[2]] - w.mesh.vertices[t[0]]);
    EXPECT_LT(n.dot(d), 0) << "ray " << i;
    ++checked;
  }
  EXPECT_GT(checked, 350);
  // A box's faces point outward: positive signed volume (divergence theorem).
  TriangleMesh box;
  box.add_box(iso3_from_xyzrpy(1, 2, 3, 0.1, 0.2, 0.3), Vec3(0.5, 1, 1.5));
  double vol = 0;
  for (const auto& t : box.triangles)
    vol += box.vertices[t[0]].cast<double>().dot(
               box.vertices[t[1]].cast<double>().cross(box.vertices[t[2]].cast<double>())) /
           6;
  EXPECT_NEAR(vol, 6.0, 1e-4);
}

TEST(WorldSpec, BadInputsNameTheKey) {
  auto fails_with = [](const std::string& text, const std::string& needle) {
    try {
      build_world(parse_world_spec(text, "w.yaml"));
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).rfind("w.yaml", 0), 0u) << e.what();
      return;
    }
    ADD_FAILURE() << "no error for " << text;
  };
  fails_with("gridnbv_world: 1\nwalls:\n  - points: [[0,0]]\n", "walls[0].points");
  fails_with("gridnbv_world: 1\nwals: []\n", "wals: unknown key");
  fails_with("gridnbv_world: 1\nwalls:\n  - {points: [[0,0],[1,0]], height_m: -1}\n", "height_m");
  fails_with("gridnbv_world: 1\nwalls:\n  - {points: [[0,0],[1,0]], colour: red}\n", "colour");
  fails_with(
      "gridnbv_world: 1\nwalls:\n  - {points: [[0,0],[4,0]]}\ndoors:\n  - {center: [2, 3]}\n",
      "lies on no wall");
  fails_with("gridnbv_world: 1\nwalls:\n  - {points: [[0,0],[x,0]]}\n", "expected a number");
  fails_with("gridnbv_world: 1\nwalls:\n  - {points: [[0,0],[.nan,0]]}\n", "finite");
  fails_with("gridnbv_world: 2\nwalls: []\n", "unsupported version");
  fails_with("walls: [\n", "YAML syntax error");
  fails_with("name: x\n", "gridnbv_world");
}

TEST(BuiltinWorlds, LabMatchesThePaper) {
  // The compiled-in text is the file users read.
  std::ifstream in(std::string(GRIDNBV_SOURCE_DIR) + "/worlds/lab.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(std::string(builtin_lab_yaml()).substr(1), ss.str());

  const World w = load_world("builtin:lab");
  EXPECT_NEAR(w.floor_area_m2, 170.0, 1.0);
  int rooms = 0, floors = 0;
  for (const auto& r : w.rooms) (r.type == RegionType::kFloor ? floors : rooms)++;
  EXPECT_EQ(rooms, 3);
  EXPECT_EQ(floors, 1);
  const Room* corridor = w.room_at({10, 1});
  ASSERT_NE(corridor, nullptr);
  EXPECT_EQ(corridor->type, RegionType::kFloor);
  ASSERT_EQ(w.doors.size(), 3u);
  for (const auto& d : w.doors) {
    EXPECT_NEAR(d.width_m, 0.9, 1e-9);
    EXPECT_NEAR(d.height_m, 2.0, 1e-9);
  }
  const RayCaster rc(w.mesh);
  // The corridor is longer than the scanner's 8 m range.
  EXPECT_GT(rc.cast_one(Vec3f(1, 1, 0.8f), Vec3f(1, 0, 0), 100), 8.0f);
  // The step down at its end.
  EXPECT_NEAR(rc.cast_one(Vec3f(19, 1, 1), Vec3f(0, 0, -1), 10), 1.15, 1e-4);
  // Walls 2.6 m high, lintel at 2.0 m over the door at (3.5, 2).
  EXPECT_NEAR(rc.cast_one(Vec3f(3.5f, 1, 2.3f), Vec3f(0, 1, 0), 10), 1 - 0.075, 1e-4);
  EXPECT_TRUE(rc.cast_one(Vec3f(3.5f, 1, 1.0f), Vec3f(0, 1, 0), 10) > 4);
  // The shelf in room C is above robot height, the obstacle in room A is not.
  EXPECT_NEAR(rc.cast_one(Vec3f(18, 5, 1.7f), Vec3f(1, 0, 0), 10), 1.525, 1e-4);
  EXPECT_NEAR(rc.cast_one(Vec3f(18, 5, 0.8f), Vec3f(1, 0, 0), 10), 1.925, 1e-4);
  EXPECT_NEAR(rc.cast_one(Vec3f(1.5f, 5.25f, 0.5f), Vec3f(1, 0, 0), 10), 1.4, 1e-4);
}

TEST(BuiltinWorlds, ClinicIsAHospitalFloor) {
  const World w = load_world("builtin:clinic");
  EXPECT_GE(w.floor_area_m2, 600.0);
  int rooms = 0;
  for (const auto& r : w.rooms) rooms += r.type == RegionType::kRoom;
  EXPECT_GE(rooms, 8);
  EXPECT_GE(w.doors.size(), 8u);
  ASSERT_TRUE(w.start);
  EXPECT_EQ(w.room_at({w.start->x, w.start->y})->type, RegionType::kFloor);
  EXPECT_THROW(load_world("builtin:castle"), Error);
}

}  // namespace
}  // namespace gridnbv
