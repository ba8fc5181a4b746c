#include "gridnbv/world/mesh_loader.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "gridnbv/core/error.hpp"
#include "gridnbv/io/mesh_io.hpp"
#include "gridnbv/sim/start_poses.hpp"
#include "gridnbv/world/load.hpp"
#include "gridnbv/world/ray_caster.hpp"
#include "test_util.hpp"
#include "world_checks.hpp"

namespace gridnbv {
namespace {

const char* kCubeObj =
    "v 0 0 0\nv 1 0 0\nv 1 2 0\nv 0 2 0\nv 0 0 3\nv 1 0 3\nv 1 2 3\nv 0 2 3\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

TEST(MeshLoader, ObjWithUnitScaleAndUpAxis) {
  test::TempDir tmp;
  test::write_text(tmp.file("cube.obj"), kCubeObj);
  MeshLoadSettings s;
  TriangleMesh m = load_mesh_file(tmp.file("cube.obj"), s);
  EXPECT_EQ(m.num_triangles(), 12u);  // quads triangulated
  EXPECT_NEAR(m.bounds().max.z(), 3.0, 1e-6);
  s.unit_scale = 0.5;
  EXPECT_NEAR(load_mesh_file(tmp.file("cube.obj"), s).bounds().max.z(), 1.5, 1e-6);
  // y-up: the file's y (2 m) becomes the height, its z becomes -y.
  s.unit_scale = 1.0;
  s.up_axis = UpAxis::kY;
  m = load_mesh_file(tmp.file("cube.obj"), s);
  EXPECT_NEAR(m.bounds().max.z(), 2.0, 1e-6);
  EXPECT_NEAR(m.bounds().min.y(), -3.0, 1e-6);
}

TEST(MeshLoader, StlAndOurOwnPlyExportRoundTrip) {
  test::TempDir tmp;
  test::write_text(
      tmp.file("t.stl"),
      "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
      "endloop\nendfacet\nendsolid t\n");
  EXPECT_EQ(load_mesh_file(tmp.file("t.stl"), {}).num_triangles(), 1u);
  const World lab = load_world("builtin:lab");
  write_mesh(tmp.file("lab.ply"), lab.mesh);
  write_mesh(tmp.file("lab.obj"), lab.mesh);
  for (const char* f : {"lab.ply", "lab.obj"}) {
    const World w = load_world(tmp.file(f));
    EXPECT_EQ(w.mesh.num_triangles(), lab.mesh.num_triangles()) << f;
    EXPECT_NEAR(w.mesh.surface_area(), lab.mesh.surface_area(), 1e-3 * lab.mesh.surface_area())
        << f;
  }
}

TEST(MeshLoader, BadFilesGiveErrors) {
  test::TempDir tmp;
  EXPECT_THROW(load_world(tmp.file("none.obj")), Error);
  test::write_text(tmp.file("bad.ply"),
                   "ply\nformat ascii 1.0\nelement vertex 3\nend_header\n1 2\n");
  EXPECT_THROW(load_world(tmp.file("bad.ply")), Error);
  test::write_text(tmp.file("empty.obj"), "# nothing\n");
  EXPECT_THROW(load_world(tmp.file("empty.obj")), Error);
}

TEST(SdfLoader, BoxesCylindersNestedModelsAndIncludes) {
  test::TempDir tmp;
  std::filesystem::create_directories(tmp.path() / "models/crate/meshes");
  test::write_text(tmp.file("models/crate/meshes/cube.obj"), kCubeObj);
  test::write_text(tmp.file("models/crate/model.sdf"), R"(<?xml version="1.0"?>
<sdf version="1.6"><model name="crate"><link name="l"><collision name="c"><geometry>
<mesh><uri>model://crate/meshes/cube.obj</uri><scale>0.5 0.5 0.5</scale></mesh>
</geometry></collision><visual name="v"><geometry><box><size>9 9 9</size></box></geometry></visual>
</link></model></sdf>)");
  std::filesystem::create_directories(tmp.path() / "worlds");
  test::write_text(tmp.file("worlds/w.world"), R"(<?xml version="1.0"?>
<sdf version="1.6"><world name="w">
<include><uri>https://fuel.gazebosim.org/1.0/OpenRobotics/models/Ground Plane</uri></include>
<model name="room"><pose>10 0 0 0 0 0</pose>
  <link name="wall"><pose>0 2 0 0 0 0</pose>
    <collision name="c"><pose>0 0 1 0 0 0</pose><geometry><box><size>4 0.2 2</size></box></geometry></collision>
  </link>
  <model name="inner"><pose>0 -1 0 0 0 1.5707963</pose>
    <link name="pillar"><collision name="c"><pose>0 0 1 0 0 0</pose>
      <geometry><cylinder><radius>0.25</radius><length>2</length></cylinder></geometry></collision></link>
  </model>
</model>
<model name="wrapped"><include><uri>model://crate</uri></include><pose>-5 0 0 0 0 0</pose></model>
</world></sdf>)");
  const World w = load_world(tmp.file("worlds/w.world"));
  const RayCaster rc(w.mesh);
  // Wall of the room model: centre (10, 2), 0.2 thick, 2 m high.
  EXPECT_NEAR(rc.cast_one(Vec3f(10, 0, 1), Vec3f(0, 1, 0), 20), 1.9, 1e-4);
  EXPECT_TRUE(std::isinf(rc.cast_one(Vec3f(10, 0, 2.5f), Vec3f(0, 1, 0), 20)));
  // Pillar of the nested model at (10, -1), radius 0.25 (faceted: within 1 cm).
  EXPECT_NEAR(rc.cast_one(Vec3f(10, 0, 1), Vec3f(0, -1, 0), 20), 0.75, 0.01);
  // The included crate, scaled by 0.5 and placed by the wrapper's pose: x in [-5, -4.5].
  EXPECT_NEAR(rc.cast_one(Vec3f(-7, 0.5f, 0.5f), Vec3f(1, 0, 0), 20), 2.0, 1e-4);
  // The fuel ground plane became a floor; the fuel model itself is named in the notes.
  EXPECT_NEAR(rc.cast_one(Vec3f(0, 0, 1), Vec3f(0, 0, -1), 20), 1.0, 1e-4);
  EXPECT_FALSE(w.notes.empty());
  // The model's own model.sdf, opened directly, finds its model://crate/... mesh without
  // --model-path (issue 26).
  const World crate = load_world(tmp.file("models/crate/model.sdf"));
  EXPECT_NEAR(crate.bounds().size().z(), 1.5, 1e-3);  // the cube at its scale 0.5
  EXPECT_EQ(crate.warnings.size(), 1u);  // it has no floor: one was added, with a warning
}

TEST(SdfLoader, ErrorsNameTheFile) {
  test::TempDir tmp;
  test::write_text(
      tmp.file("a.world"),
      "<sdf><world><model name='m'><link name='l'><collision name='c'>"
      "<geometry><box><size>1 1</size></box></geometry></collision></link></model></world></sdf>");
  try {
    load_world(tmp.file("a.world"));
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("a.world"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("size"), std::string::npos);
  }
  test::write_text(tmp.file("b.world"),
                   "<sdf><world><include><uri>model://nowhere</uri></include></world></sdf>");
  try {  // the error lists where it looked
    load_world(tmp.file("b.world"));
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("model://nowhere"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find(tmp.path().string()), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("--model-path"), std::string::npos);
  }
  test::write_text(tmp.file("c.world"), "<sdf><world>");
  EXPECT_THROW(load_world(tmp.file("c.world")), Error);
  test::write_text(tmp.file("stage.world"),
                   "include \"pioneer.inc\"\nfloorplan ( bitmap \"a.png\" )\n");
  EXPECT_THROW(load_world(tmp.file("stage.world")), Error);
}

TEST(SdfRealData, TurtleBot3House) {
  GRIDNBV_REQUIRE_DATA(path, "models3d/turtlebot3-house/worlds/turtlebot3_house.world");
  const World w = load_world(path);
  const Vec3 size = w.bounds().size();
  EXPECT_GT(size.x(), 10.0);
  EXPECT_GT(size.y(), 8.0);
  EXPECT_NEAR(w.bounds().max.z(), 2.5, 0.3);
  EXPECT_GT(w.floor_area_m2, 50.0);
}

TEST(SdfRealData, AwsSmallHouse) {
  GRIDNBV_REQUIRE_DATA(path, "models3d/aws-small-house/worlds/small_house.world");
  const World w = load_world(path);
  const Vec3 size = w.bounds().size();
  // SOURCES.md: 19 x 11.4 m, about 180 m2.
  EXPECT_NEAR(size.x(), 19.0, 0.5);
  EXPECT_NEAR(size.y(), 11.4, 0.5);
  EXPECT_NEAR(w.floor_area_m2, 180.0, 40.0);
  const RayCaster rc(w.mesh);
  // A scanner in the living room sees walls all around: most beams return.
  int hits = 0;
  for (int k = 0; k < 36; ++k)
    hits += std::isfinite(
        rc.cast_one(Vec3f(0, 0, 0.8f), Vec3f(std::cos(k * 0.1745f), std::sin(k * 0.1745f), 0), 15));
  EXPECT_GT(hits, 30);
}

}  // namespace
}  // namespace gridnbv

namespace gridnbv {
namespace {

// The default start of a mesh world (interior_start, the mission's rule for worlds without one)
// stands on the floor in the open (issue 26: inside, never on a streak or outside).
void expect_open_interior_start(const World& w, double clear_m) {
  const RayCaster rc(w.mesh);
  const auto s = interior_start(w, rc);
  ASSERT_TRUE(s);
  test::expect_open_start(w, rc, *s, clear_m, 0.05);
}

TEST(SdfRealData, DefaultStartsAreInTheOpen) {
  GRIDNBV_REQUIRE_DATA(tb3, "models3d/turtlebot3-house/worlds/turtlebot3_house.world");
  GRIDNBV_REQUIRE_DATA(aws, "models3d/aws-small-house/worlds/small_house.world");
  expect_open_interior_start(load_world(tb3), 0.6);
  expect_open_interior_start(load_world(aws), 0.6);
}

}  // namespace
}  // namespace gridnbv
