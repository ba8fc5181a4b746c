#include "gridnbv/world/footprint.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "gridnbv/core/error.hpp"
#include "gridnbv/eval/coverage.hpp"
#include "gridnbv/world/load.hpp"
#include "gridnbv/world/ray_caster.hpp"
#include "test_util.hpp"
#include "world_checks.hpp"

namespace gridnbv {
namespace {

struct Wall {
  double x0, y0, x1, y1;  // centre line, axis-aligned
};

// SDF boxes 0.2 m thick and 2.5 m high along the walls' centre lines.
std::string sdf_walls(const std::vector<Wall>& walls) {
  std::ostringstream o;
  o << "<model name='building'><static>true</static>";
  int k = 0;
  for (const Wall& w : walls) {
    const double cx = 0.5 * (w.x0 + w.x1), cy = 0.5 * (w.y0 + w.y1);
    const double sx = std::abs(w.x1 - w.x0) + 0.2, sy = std::abs(w.y1 - w.y0) + 0.2;
    o << "<link name='w" << k++ << "'><collision name='c'><pose>" << cx << ' ' << cy
      << " 1.25 0 0 0</pose><geometry><box><size>" << sx << ' ' << sy
      << " 2.5</size></box></geometry></collision></link>";
  }
  o << "</model>";
  return o.str();
}

// An L-shaped building: a 20 x 10 m wing and a 10 x 10 m wing on top of its left half, joined by a
// 0.9 m door, with a 0.9 m door to the outside in the right wall.
std::vector<Wall> l_building() {
  return {{0, 0, 20, 0},    {20, 0, 20, 4.55}, {20, 5.45, 20, 10},
          {20, 10, 10, 10}, {10, 10, 10, 20},  {10, 20, 0, 20},
          {0, 20, 0, 0},    {0, 10, 4.55, 10}, {5.45, 10, 10, 10}};
}
// Free floor inside the walls (their inner faces 0.1 m off the centre lines), and the door
// between the wings.
constexpr double kLInsideM2 = 19.8 * 9.8 + 9.8 * 9.8 + 0.9 * 0.2;

std::string world_file(const std::string& body) {
  return "<?xml version='1.0'?><sdf version='1.6'><world name='w'>" + body + "</world></sdf>";
}

TEST(Footprint, AGroundPlaneFloorsOnlyTheLShapedBuilding) {
  test::TempDir tmp;
  for (const char* ground :
       {"<include><uri>model://ground_plane</uri></include>",
        "<include><uri>https://fuel.gazebosim.org/1.0/OpenRobotics/models/Ground Plane</uri>"
        "</include>",
        "<model name='g'><link name='l'><collision name='c'><geometry><plane><normal>0 0 1"
        "</normal><size>100 100</size></plane></geometry></collision></link></model>"}) {
    SCOPED_TRACE(ground);
    test::write_text(tmp.file("l.world"),
                     world_file(std::string(ground) + "<include><uri>model://sun</uri></include>" +
                                sdf_walls(l_building())));
    const World w = load_world(tmp.file("l.world"));
    EXPECT_TRUE(w.warnings.empty());
    EXPECT_NEAR(w.floor_area_m2, kLInsideM2, 0.02 * kLInsideM2);
    ASSERT_TRUE(w.start);
    const RayCaster rc(w.mesh);
    test::expect_open_start(w, rc, *w.start, 2.0, 0.01);
    // The coverage reference is the inside: the robot fits through the outside door, but there is
    // no floor beyond it (not in the L's concave outside either).
    const CoverageReference ref(w, rc, *w.start);
    EXPECT_NEAR(ref.reachable_floor_m2(), kLInsideM2, 0.03 * kLInsideM2);
    EXPECT_TRUE(std::isinf(rc.cast_one(Vec3f(15, 15, 1), Vec3f(0, 0, -1), 5)));
    EXPECT_TRUE(std::isinf(rc.cast_one(Vec3f(21, 5, 1), Vec3f(0, 0, -1), 5)));
    EXPECT_NEAR(rc.cast_one(Vec3f(15, 5, 1), Vec3f(0, 0, -1), 5), 1.0, 1e-4);
  }
  // Asked for, the plane floors everything, as Gazebo has it.
  MeshLoadSettings all;
  all.floor.ground_plane = GroundPlane::kEverywhere;
  const World w = load_world(tmp.file("l.world"), {{}, all});
  const RayCaster rc(w.mesh);
  EXPECT_NEAR(rc.cast_one(Vec3f(15, 15, 1), Vec3f(0, 0, -1), 5), 1.0, 1e-4);
}

TEST(Footprint, AGroundPlaneUnderWallsThatEncloseNothingFloorsAllWithAWarning) {
  test::TempDir tmp;
  test::write_text(tmp.file("open.world"),
                   world_file("<include><uri>model://ground_plane</uri></include>" +
                              sdf_walls({{0, 0, 10, 0}, {0, 0, 0, 10}})));
  const World w = load_world(tmp.file("open.world"));
  ASSERT_EQ(w.warnings.size(), 1u);
  EXPECT_NE(w.warnings[0].find("enclose no area"), std::string::npos);
  EXPECT_NEAR(RayCaster(w.mesh).cast_one(Vec3f(5, 5, 1), Vec3f(0, 0, -1), 5), 1.0, 1e-4);
}

TEST(Footprint, AMeshWithoutFloorGetsOneWithAWarningOrIsRefused) {
  test::TempDir tmp;
  test::write_text(tmp.file("room.world"),
                   world_file(sdf_walls({{0, 0, 6, 0}, {6, 0, 6, 4}, {6, 4, 0, 4}, {0, 4, 0, 0}})));
  const World w = load_world(tmp.file("room.world"));
  ASSERT_EQ(w.warnings.size(), 1u);
  EXPECT_NE(w.warnings[0].find("a floor was added"), std::string::npos);
  // Within a ring of 5 cm cells along the walls (19.2 m).
  EXPECT_NEAR(w.floor_area_m2, 5.8 * 3.8, 1.0);
  ASSERT_TRUE(w.start);  // on the ridge farthest from the walls
  EXPECT_NEAR(w.start->x, 3.0, 1.1);
  EXPECT_NEAR(w.start->y, 2.0, 0.1);
  const RayCaster rc(w.mesh);
  test::expect_open_start(w, rc, *w.start, 1.8, 0.01);
  MeshLoadSettings refuse;
  refuse.floor.add_missing_floor = false;
  try {
    load_world(tmp.file("room.world"), {{}, refuse});
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("room.world"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("add_missing_floor"), std::string::npos);
  }
  // A wall and nothing else: no floor and nothing enclosed: a floor under all of it, or refused.
  test::write_text(tmp.file("wall.obj"),
                   "v 0 0 0\nv 5 0 0\nv 5 0 2\nv 0 0 2\nf 1 2 3 4\nf 4 3 2 1\n");
  const World wall = load_world(tmp.file("wall.obj"));
  ASSERT_EQ(wall.warnings.size(), 1u);
  EXPECT_NE(wall.warnings[0].find("no floor"), std::string::npos);
  EXPECT_NEAR(RayCaster(wall.mesh).cast_one(Vec3f(2, 0.5f, 1), Vec3f(0, 0, -1), 5), 1.0, 1e-4);
  try {
    load_world(tmp.file("wall.obj"), {{}, refuse});
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("wall.obj"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("no floor"), std::string::npos);
  }
}

TEST(Footprint, TheFloorLevelIsTheTopOfASlabAndAMeshWithFloorIsLeftAlone) {
  TriangleMesh m;
  m.add_aabb(Vec3(-1, -1, -0.1), Vec3(7, 5, 0));  // a floor slab, top at 0
  for (const Wall& wl : std::vector<Wall>{{0, 0, 6, 0}, {6, 0, 6, 4}, {6, 4, 0, 4}, {0, 4, 0, 0}})
    m.add_aabb(Vec3(std::min(wl.x0, wl.x1) - 0.1, std::min(wl.y0, wl.y1) - 0.1, 0),
               Vec3(std::max(wl.x0, wl.x1) + 0.1, std::max(wl.y0, wl.y1) + 0.1, 2.5));
  EXPECT_NEAR(floor_level(m), 0.0, 1e-6);
  World w;
  w.mesh = m;
  settle_mesh_floor(w, std::nullopt, {}, "slab");
  EXPECT_TRUE(w.warnings.empty());
  EXPECT_EQ(w.mesh.num_triangles(), m.num_triangles());
  EXPECT_NEAR(w.floor_z_m, 0.0, 1e-6);
  EXPECT_NEAR(w.floor_area_m2, 5.8 * 3.8, 0.6);
  ASSERT_TRUE(w.start);
}

TEST(Footprint, MissingModelsAreListedTogetherAndCanBeSkipped) {
  test::TempDir tmp;
  const std::string body =
      "<include><uri>model://sun</uri></include>"
      "<include><uri>model://ground_plane</uri></include>"
      "<include><uri>model://chair_a</uri><pose>3 2 0 0 0 0</pose></include>"
      "<include><uri>model://chair_a</uri><pose>4 2 0 0 0 0</pose></include>"
      "<include><uri>model://table_b</uri></include>"
      "<model name='m'><link name='l'><collision name='c'><geometry><mesh>"
      "<uri>meshes/lamp.dae</uri></mesh></geometry></collision></link></model>" +
      sdf_walls({{0, 0, 6, 0}, {6, 0, 6, 4}, {6, 4, 0, 4}, {0, 4, 0, 0}});
  test::write_text(tmp.file("house.world"), world_file(body));
  try {
    load_world(tmp.file("house.world"));
    ADD_FAILURE();
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("3 models or meshes not found"), std::string::npos) << m;
    EXPECT_NE(m.find("model://chair_a"), std::string::npos);
    EXPECT_EQ(m.find("model://chair_a"), m.rfind("model://chair_a"));  // once
    EXPECT_NE(m.find("model://table_b"), std::string::npos);
    EXPECT_NE(m.find("meshes/lamp.dae"), std::string::npos);
    EXPECT_EQ(m.find("sun"), std::string::npos);
    EXPECT_EQ(m.find("ground_plane"), std::string::npos);
    EXPECT_NE(m.find(tmp.path().string()), std::string::npos);  // the folders searched
    EXPECT_NE(m.find("--skip-missing-models"), std::string::npos);
  }
  MeshLoadSettings skip;
  skip.skip_missing_models = true;
  const World w = load_world(tmp.file("house.world"), {{}, skip});
  ASSERT_EQ(w.warnings.size(), 1u);
  EXPECT_NE(w.warnings[0].find("model://table_b"), std::string::npos);
  EXPECT_NEAR(w.floor_area_m2, 5.8 * 3.8, 1.0);  // the ground plane under the room only
}

TEST(Footprint, APlaneThatIsNotUnderEverythingIsASurface) {
  test::TempDir tmp;
  test::write_text(
      tmp.file("shelf.world"),
      world_file("<model name='s'><pose>3 2 1.5 0 0 0</pose><link name='l'><collision name='c'>"
                 "<geometry><plane><size>1 1</size></plane></geometry></collision></link></model>"
                 "<include><uri>model://ground_plane</uri></include>" +
                 sdf_walls({{0, 0, 6, 0}, {6, 0, 6, 4}, {6, 4, 0, 4}, {0, 4, 0, 0}})));
  const World w = load_world(tmp.file("shelf.world"));
  const RayCaster rc(w.mesh);
  EXPECT_NEAR(rc.cast_one(Vec3f(3, 2, 2), Vec3f(0, 0, -1), 5), 0.5, 1e-4);
  EXPECT_NEAR(rc.cast_one(Vec3f(1, 1, 2), Vec3f(0, 0, -1), 5), 2.0, 1e-4);
}

}  // namespace
}  // namespace gridnbv
