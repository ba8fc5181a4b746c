#include "gridnbv/grid/floor_level.hpp"

#include <gtest/gtest.h>

#include "gridnbv/io/cloud_io.hpp"
#include "gridnbv/sensor/rosi.hpp"
#include "gridnbv/world/load.hpp"
#include "test_util.hpp"

namespace gridnbv {
namespace {

TEST(FloorLevel, FindsTheFloorOfWorldAndSensorFrameScans) {
  const World lab = load_world("builtin:lab");
  const RayCaster rc(lab.mesh);
  const RosiScanner sc;
  const DepthImage img = sc.scan(rc, sc.sensor_pose({1.0, 1.0, 0.0}), 5);
  const auto world = estimate_floor_z({img.world_cloud()});
  ASSERT_TRUE(world);
  EXPECT_NEAR(*world, 0.0, 0.03);
  // In its own frame the scanner is the origin: the floor lies its mounting height below.
  const auto sensor = estimate_floor_z({img.cloud});
  ASSERT_TRUE(sensor);
  EXPECT_NEAR(*sensor, -img.T_world_sensor.translation().z(), 0.03);
  EXPECT_FALSE(estimate_floor_z({PointCloud{}}));
}

TEST(FloorLevelRealData, PclRoomScanHasItsFloorBelowTheSensor) {
  GRIDNBV_REQUIRE_DATA(room, "scans/pcl-room-scans/room_scan1.pcd");
  const auto z = estimate_floor_z({read_cloud(room).cloud});
  ASSERT_TRUE(z);
  EXPECT_NEAR(*z, -1.3, 0.15);
}

}  // namespace
}  // namespace gridnbv
