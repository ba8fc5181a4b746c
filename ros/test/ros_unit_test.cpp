// gridnbv_ros's conversions and rosbag input, without a rosmaster.
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <tf2_msgs/TFMessage.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "gridnbv/core/error.hpp"
#include "gridnbv/sensor/rosi.hpp"
#include "gridnbv_ros/bag_clouds.hpp"
#include "gridnbv_ros/conversions.hpp"

namespace gridnbv::ros1 {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  return fs::temp_directory_path() / ("gridnbv_ros_test_" + std::to_string(getpid()));
}

std::string temp_path(const std::string& name) {
  fs::create_directories(temp_dir());
  return (temp_dir() / name).string();
}

struct RemoveTempDir : ::testing::Environment {
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(temp_dir(), ec);
  }
};
const auto* const kCleanup = ::testing::AddGlobalTestEnvironment(new RemoveTempDir);

PointCloud small_cloud() {
  PointCloud c;
  c.points = {Vec3f(1, 2, 3), Vec3f(-1, 0.5f, 0), Vec3f(8, 0, 0)};
  c.line = {0, 0, 1}, c.beam = {3, 4, 5};
  c.range_m = {3.74f, 1.12f, 8.0f};
  c.returned = {1, 1, 0};
  return c;
}

TEST(RosConversions, ACloudSurvivesPointCloud2WithItsFields) {
  std_msgs::Header h;
  h.frame_id = "sensor";
  const PointCloud c = small_cloud();
  const sensor_msgs::PointCloud2 m = to_cloud_msg(c, h);
  EXPECT_EQ(m.width * m.height, 3u);
  EXPECT_FALSE(m.is_dense);  // the no-return is a NaN point
  const PointCloud back = from_cloud_msg(m, "t");
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back.points[0], c.points[0]);
  EXPECT_TRUE(std::isnan(back.points[2].x()));
  EXPECT_EQ(back.line, c.line);
  EXPECT_EQ(back.beam, c.beam);
  EXPECT_EQ(back.range_m, c.range_m);
  EXPECT_EQ(back.returned, c.returned);
  // Organised: lines rows.
  const sensor_msgs::PointCloud2 o = to_cloud_msg(c, h, 3, false);
  EXPECT_EQ(o.height, 3u);
  EXPECT_EQ(from_cloud_msg(o, "t").points[2], c.points[2]);
}

TEST(RosConversions, ForeignCloudsAndBrokenMessagesAreReadOrRefused) {
  sensor_msgs::PointCloud2 m;
  m.height = 1, m.width = 2, m.point_step = 32, m.row_step = 64;
  for (const auto& [name, off] : {std::pair<const char*, int>{"x", 0}, {"y", 8}, {"z", 16}}) {
    sensor_msgs::PointField f;
    f.name = name, f.offset = off, f.datatype = sensor_msgs::PointField::FLOAT64, f.count = 1;
    m.fields.push_back(f);
  }
  m.data.assign(64, 0);
  const double v[3] = {1.5, -2.0, 0.25};
  std::memcpy(m.data.data() + 32, v, sizeof v);
  const PointCloud c = from_cloud_msg(m, "velodyne");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.points[1], Vec3f(1.5f, -2.0f, 0.25f));
  EXPECT_FALSE(c.has_line());

  sensor_msgs::PointCloud2 short_data = m;
  short_data.data.resize(40);
  EXPECT_THROW(from_cloud_msg(short_data, "t"), Error);
  sensor_msgs::PointCloud2 no_z = m;
  no_z.fields.pop_back();
  try {
    from_cloud_msg(no_z, "/points");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "/points: needs the fields x, y and z");
  }
  sensor_msgs::PointCloud2 beyond = m;
  beyond.fields[2].offset = 30;
  EXPECT_THROW(from_cloud_msg(beyond, "t"), Error);
}

TEST(RosConversions, TheGridBecomesAMapAndLayers) {
  NavGrid g;
  PointCloud floor;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) floor.points.push_back(Vec3f(0.05f * i, 0.05f * j, 0.0f));
  for (int k = 0; k < 40; ++k)
    for (int z = 0; z < 20; ++z) floor.points.push_back(Vec3f(2.0f, 0.05f * k, 0.1f * z));
  g.insert(floor);
  std_msgs::Header h;
  h.frame_id = "map";
  const nav_msgs::OccupancyGrid map = to_occupancy_msg(g, h);
  ASSERT_EQ(map.data.size(), static_cast<std::size_t>(g.width()) * g.height());
  EXPECT_NEAR(map.info.resolution, g.cell_m(), 1e-6);
  const auto at = [&](const nav_msgs::OccupancyGrid& m, double x, double y) {
    const auto c = g.cell_of(Vec2(x, y));
    return m.data[g.index(c->x(), c->y())];
  };
  EXPECT_EQ(at(map, 1.0, 1.0), 0);    // ground
  EXPECT_EQ(at(map, 2.0, 1.0), 100);  // the wall
  const nav_msgs::OccupancyGrid wall = to_layer_msg(g, kWall, h);
  EXPECT_EQ(at(wall, 2.0, 1.0), 100);
  EXPECT_EQ(at(wall, 1.0, 1.0), 0);
  const nav_msgs::OccupancyGrid explored = to_layer_msg(g, kExplored, h);
  EXPECT_EQ(explored.data[0], -1);  // the margin
}

geometry_msgs::TransformStamped tf_at(double t, const std::string& parent, const std::string& child,
                                      const Iso3& T) {
  geometry_msgs::TransformStamped s;
  s.header.stamp = ros::Time(t), s.header.frame_id = parent, s.child_frame_id = child;
  s.transform = to_transform_msg(T);
  return s;
}

// The scanner's mounting base_link -> sensor in /tf_static.
tf2_msgs::TFMessage write_mount(rosbag::Bag& bag, const Iso3& T_base_sensor) {
  tf2_msgs::TFMessage mount;
  mount.transforms.push_back(tf_at(1.0, "base_link", "sensor", T_base_sensor));
  bag.write("/tf_static", ros::Time(1.0), mount);
  return mount;
}

// A cloud of `points` in the sensor frame at t.
void write_cloud(rosbag::Bag& bag, double t, const std::vector<Vec3f>& points) {
  std_msgs::Header h;
  h.stamp = ros::Time(t), h.frame_id = "sensor";
  PointCloud c;
  c.points = points;
  bag.write("/points", ros::Time(t), to_cloud_msg(c, h, 0, false));
}

// A bag as a robot records it: clouds in the sensor frame, TF map -> base -> sensor.
std::string write_bag(const std::string& name) {
  const std::string path = temp_path(name);
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  const tf2_msgs::TFMessage mount = write_mount(bag, iso3_from_xyzrpy(0, 0, 0.8, 0, 0, 0));
  for (int i = 0; i < 3; ++i) {
    const double t = 2.0 + i;
    tf2_msgs::TFMessage m;
    m.transforms.push_back(tf_at(t, "map", "base_link", iso3_from_xyzrpy(i, 0, 0, 0, 0, 0.5 * i)));
    bag.write("/tf", ros::Time(t), m);
    write_cloud(bag, t, {Vec3f(1, 0, 0), Vec3f::Constant(std::numeric_limits<float>::quiet_NaN())});
  }
  bag.write("/status", ros::Time(5.0), mount);  // a topic of another type
  bag.close();
  return path;
}

TEST(RosBag, CloudsAreTakenIntoTheFixedFrameByTheBagsTf) {
  const std::string path = write_bag("tf.bag");
  const BagClouds r = read_bag_clouds(path, {"/points", true, "map", 100}, RosiSettings{});
  ASSERT_EQ(r.clouds.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(r.clouds[i].size(), 1u);  // the NaN point is left out
    const Iso3 want =
        iso3_from_xyzrpy(i, 0, 0, 0, 0, 0.5 * i) * iso3_from_xyzrpy(0, 0, 0.8, 0, 0, 0);
    EXPECT_LT((r.clouds[i].points[0].cast<double>() - want * Vec3(1, 0, 0)).norm(), 1e-5) << i;
    EXPECT_LT((r.T_fixed_sensor[i].matrix() - want.matrix()).norm(), 1e-9);
  }
  // Without --tf: as recorded.
  const BagClouds raw = read_bag_clouds(path, {"/points", false, "map", 100}, RosiSettings{});
  EXPECT_EQ(raw.clouds[2].points[0], Vec3f(1, 0, 0));
}

TEST(RosBag, BadBagsTopicsAndFramesAreRefusedByName) {
  const std::string path = write_bag("bad.bag");
  const auto message = [&](const std::string& file, const BagCloudsSettings& s) {
    try {
      read_bag_clouds(file, s, RosiSettings{});
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(path, {"/nothing", false, "map", 100})
                .find("no messages on '/nothing'; the bag holds"),
            std::string::npos);
  EXPECT_NE(message(path, {"/status", false, "map", 100}).find("not a sensor_msgs/PointCloud2"),
            std::string::npos);
  EXPECT_NE(message(path, {"/points", true, "world", 100}).find("could be taken into 'world'"),
            std::string::npos);
  EXPECT_NE(message(path, {"/points", false, "map", 2}).find("more than 2 clouds"),
            std::string::npos);
  const std::string junk = temp_path("junk.bag");
  std::ofstream(junk) << "not a bag";
  EXPECT_EQ(message(junk, {"/points", false, "map", 100}).rfind(junk + ": cannot read the bag", 0),
            0u);
  EXPECT_EQ(
      message(temp_path("missing.bag"), {"/points", false, "map", 100}).find("cannot read the bag"),
      temp_path("missing.bag").size() + 2);
}

// A replay's bag: TF odom -> base_link for the first two clouds only, the mounting in /tf_static,
// and nav_msgs/Odometry for all three.
std::string write_replay_bag(const std::string& name) {
  const std::string path = temp_path(name);
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  write_mount(bag, iso3_from_xyzrpy(0.1, 0, 0.8, 0, 0, 0));
  for (int i = 0; i < 3; ++i) {
    const double t = 2.0 + i;
    const Iso3 base = iso3_from_xyzrpy(i, 0.5, 0, 0, 0, 0.5 * i);
    if (i < 2) {
      tf2_msgs::TFMessage m;
      m.transforms.push_back(tf_at(t, "odom", "base_link", base));
      bag.write("/tf", ros::Time(t), m);
    }
    nav_msgs::Odometry o;
    o.header.stamp = ros::Time(t - 0.01), o.header.frame_id = "odom";
    o.pose.pose = to_pose_msg(base);
    bag.write("/odom", ros::Time(t), o);
    write_cloud(bag, t, {Vec3f(2, 0, 0), Vec3f(1, 1.5f, 0.5f)});
  }
  bag.close();
  return path;
}

TEST(RosBag, AReplayReadsDepthImagesWithTheirOdometry) {
  const std::string path = write_replay_bag("replay.bag");
  const RosiSettings rosi;
  for (const bool by_topic : {false, true}) {
    BagImages bag(path, {"/points", "odom", "base_link", by_topic ? "/odom" : "", 100}, rosi);
    bool from_bag = false;
    const Iso3 mount = bag.T_base_sensor(Iso3::Identity(), &from_bag);
    EXPECT_TRUE(from_bag);
    EXPECT_NEAR(mount.translation().z(), 0.8, 1e-9);
    EXPECT_EQ(bag.messages(), 3u);
    int n = 0;
    while (const auto img = bag.next()) {
      EXPECT_NEAR(img->odometry.x, n, 1e-9);
      EXPECT_NEAR(img->odometry.y, 0.5, 1e-9);
      EXPECT_NEAR(img->odometry.yaw, 0.5 * n, 1e-9);
      EXPECT_NEAR(img->image.stamp_s, 2.0 + n, 1e-9);
      // A full RoSi image: every beam, the two points among the returns.
      EXPECT_EQ(img->image.cloud.size(),
                static_cast<std::size_t>(rosi.lines * rosi.beams_per_line));
      EXPECT_EQ(img->image.cloud.count_returns(), 2u);
      const Iso3 want = iso3_from_xyzrpy(n, 0.5, 0, 0, 0, 0.5 * n) * mount;
      EXPECT_LT((img->image.T_world_sensor.matrix() - want.matrix()).norm(), 1e-9);
      ++n;
    }
    // By TF the third cloud has no odometry and is left out; the odometry topic has all three.
    EXPECT_EQ(n, by_topic ? 3 : 2);
    EXPECT_EQ(bag.skipped(), by_topic ? 0u : 1u);
  }
}

TEST(RosBag, AReplayWithoutOdometryOrOfTheWrongTopicIsRefusedByName) {
  const std::string path = write_replay_bag("replay_bad.bag");
  const auto message = [&](const BagImagesSettings& s) {
    try {
      BagImages bag(path, s, RosiSettings{});
      while (bag.next()) {
      }
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({"/points", "world", "base_link", "", 100})
                .find("none of its 3 clouds on /points has odometry at its stamp (TF world"),
            std::string::npos);
  EXPECT_NE(message({"/points", "odom", "base_link", "/points", 100}).find("not nav_msgs/Odometry"),
            std::string::npos);
  EXPECT_NE(message({"/odom", "odom", "base_link", "", 100}).find("not sensor_msgs/PointCloud2"),
            std::string::npos);
  EXPECT_NE(message({"/points", "odom", "base_link", "/nothing", 100}).find("no messages on"),
            std::string::npos);
  EXPECT_NE(message({"/points", "odom", "base_link", "", 2}).find("more than 2 clouds"),
            std::string::npos);
  // Without the mounting in the bag, the caller's is taken.
  BagImages bag(path, {"/points", "odom", "base", "", 100}, RosiSettings{});
  bool from_bag = true;
  EXPECT_EQ(bag.T_base_sensor(Iso3::Identity(), &from_bag).matrix(), Iso3::Identity().matrix());
  EXPECT_FALSE(from_bag);
}

}  // namespace
}  // namespace gridnbv::ros1
