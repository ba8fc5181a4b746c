// Clouds for other tools: no-returns as NaN or dropped, VIEWPOINT and the PLY viewpoint comment,
// 3DTK and libpointmatcher text clouds, and the poses file's layouts (docs/point-cloud-io.md).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "gridnbv/core/error.hpp"
#include "gridnbv/io/cloud_io.hpp"
#include "gridnbv/io/poses_file.hpp"
#include "test_util.hpp"

namespace gridnbv {
namespace {

// Three returns and two no-returns, with the RoSi fields.
PointCloud small_scan() {
  PointCloud c;
  for (int i = 0; i < 5; ++i) {
    c.points.emplace_back(1.0f + i, 0.5f * i, 0.2f);
    c.line.push_back(static_cast<std::uint16_t>(i));
    c.beam.push_back(7);
    c.range_m.push_back(1.0f + i);
    c.returned.push_back(i % 2 == 0 ? 1 : 0);
  }
  return c;
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

TEST(CloudFormats, NoReturnsAsFlagNanOrDropped) {
  test::TempDir tmp;
  const PointCloud c = small_scan();
  for (const std::string ext : {".pcd", ".ply"}) {
    for (const auto enc : {CloudEncoding::kAscii, CloudEncoding::kBinary}) {
      const std::string base =
          tmp.file(std::string("c") + (enc == CloudEncoding::kAscii ? "a" : "b"));
      write_cloud(base + "_flag" + ext, c, CloudWriteOptions{enc, NoReturns::kFlag, std::nullopt});
      write_cloud(base + "_nan" + ext, c, CloudWriteOptions{enc, NoReturns::kNan, std::nullopt});
      write_cloud(base + "_drop" + ext, c, CloudWriteOptions{enc, NoReturns::kDrop, std::nullopt});
      const CloudReadResult flag = read_cloud(base + "_flag" + ext);
      EXPECT_EQ(flag.cloud.size(), 5u);
      EXPECT_EQ(flag.cloud.count_returns(), 3u);
      // NaN points are PCL's invalid points: read back as left out, and counted.
      const CloudReadResult nan = read_cloud(base + "_nan" + ext);
      EXPECT_EQ(nan.cloud.size(), 3u) << ext;
      EXPECT_EQ(nan.nan_points, 2u) << ext;
      EXPECT_EQ(nan.cloud.line[1], 2u);  // the fields stay with their points
      const CloudReadResult drop = read_cloud(base + "_drop" + ext);
      EXPECT_EQ(drop.cloud.size(), 3u);
      EXPECT_EQ(drop.nan_points, 0u);
    }
  }
  // A point with only some coordinates NaN is malformed.
  write_text(tmp.file("half.pcd"),
             "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n"
             "POINTS 2\nDATA ascii\n1 2 3\nnan 2 3\n");
  EXPECT_THROW(read_cloud(tmp.file("half.pcd")), Error);
}

TEST(CloudFormats, ViewpointIsWrittenAndRead) {
  test::TempDir tmp;
  const Iso3 T = iso3_from_xyzrpy(1.5, -2.0, 0.8, 0.0, 0.0, deg2rad(30));
  for (const std::string f : {"v.pcd", "v.ply"}) {
    write_cloud(tmp.file(f), small_scan(), CloudWriteOptions{std::nullopt, NoReturns::kFlag, T});
    const CloudReadResult r = read_cloud(tmp.file(f));
    ASSERT_TRUE(r.viewpoint) << f;
    EXPECT_TRUE(r.viewpoint->isApprox(T, 1e-6)) << f;
  }
  // Another tool's comment that starts with the word is a comment.
  write_text(tmp.file("other.ply"),
             "ply\nformat ascii 1.0\ncomment viewpoint of the left camera\nelement vertex 1\n"
             "property float x\nproperty float y\nproperty float z\nend_header\n1 2 3\n");
  EXPECT_FALSE(read_cloud(tmp.file("other.ply")).viewpoint);
  write_text(tmp.file("bad.pcd"),
             "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\n"
             "VIEWPOINT 0 0 0 2 0 0 0\nPOINTS 1\nDATA ascii\n1 2 3\n");
  try {
    read_cloud(tmp.file("bad.pcd"));
    ADD_FAILURE() << "a quaternion of norm 2 was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("VIEWPOINT"), std::string::npos) << e.what();
  }
}

TEST(CloudFormats, ThreeDtkScanInMetresWithItsFramesPose) {
  test::TempDir tmp;
  // 3DTK: cm, x right, y up, z forward. 100 cm ahead and 50 cm up is x 1, z 0.5 here.
  write_text(tmp.file("scan000.3d"), "0 50 100\n-20 0 300\n");
  // The slam6d pose: 200 cm forward (3DTK z), no rotation; the last line counts.
  write_text(tmp.file("scan000.frames"),
             "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1 2\n1 0 0 0 0 1 0 0 0 0 1 0 0 0 200 1 2\n");
  const CloudReadResult r = read_cloud(tmp.file("scan000.3d"));
  ASSERT_EQ(r.cloud.size(), 2u);
  EXPECT_NEAR(r.cloud.points[0].x(), 1.0, 1e-6);
  EXPECT_NEAR(r.cloud.points[0].z(), 0.5, 1e-6);
  EXPECT_NEAR(r.cloud.points[1].y(), 0.2, 1e-6);  // 20 cm left
  ASSERT_TRUE(r.pose);
  EXPECT_NEAR(r.pose->translation().x(), 2.0, 1e-9);
  EXPECT_TRUE(r.pose->linear().isApprox(Eigen::Matrix3d::Identity()));
  // A yaw to the left in 3DTK (about its y axis, up) is a yaw to the left here.
  write_text(tmp.file("scan001.3d"), "0 0 100\n");
  write_text(tmp.file("scan001.pose"), "0 0 0\n0 90 0\n");
  const CloudReadResult y = read_cloud(tmp.file("scan001.3d"));
  ASSERT_TRUE(y.pose);
  const Vec3 ahead = *y.pose * Vec3(1, 0, 0);
  EXPECT_NEAR(std::abs(ahead.y()), 1.0, 1e-9);
  EXPECT_NEAR(ahead.z(), 0.0, 1e-9);
  write_text(tmp.file("scan002.3d"), "1 2\n");
  EXPECT_THROW(read_cloud(tmp.file("scan002.3d")), Error);
}

TEST(CloudFormats, RealThreeDtkAndPointmatcherScans) {
  GRIDNBV_REQUIRE_DATA(dtk, "scans/3dtk-dat/scan002.3d");
  const CloudReadResult r = read_cloud(dtk);
  EXPECT_EQ(r.cloud.size(), 81360u);
  ASSERT_TRUE(r.pose);
  EXPECT_NE(r.pose_source.find("scan002.frames"), std::string::npos);
  EXPECT_NEAR(r.pose->translation().x(), 3.378, 0.01);  // 337.8 cm along 3DTK's z
  GRIDNBV_REQUIRE_DATA(car0, "scans/libpointmatcher-car/car_cloud400.csv");
  GRIDNBV_REQUIRE_DATA(car1, "scans/libpointmatcher-car/car_cloud401.csv");
  const CloudReadResult a = read_cloud(car0), b = read_cloud(car1);
  EXPECT_EQ(a.cloud.size(), 24989u);  // a header and 24,989 rows with normals
  EXPECT_EQ(a.ignored_fields.size(), 3u);
  EXPECT_EQ(b.cloud.size(), 25193u);  // no header, whitespace-separated
  GRIDNBV_REQUIRE_DATA(list, "scans/libpointmatcher-car/carCloudList.csv");
  EXPECT_THROW(read_cloud(list), Error);  // a list, not a cloud: the message says --poses
  const std::vector<Iso3> poses = read_poses_file(list);
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_NEAR(poses[1].translation().y(), 0.191433, 1e-6);
}

TEST(PosesFile, CsvWithHeaderTumAndTheirErrors) {
  test::TempDir tmp;
  const std::vector<Iso3> T = {iso3_from_xyzrpy(1, 2, 0.8, deg2rad(5), deg2rad(-10), deg2rad(170)),
                               iso3_from_xyzrpy(-3, 0.5, 0.8, 0, 0, deg2rad(-90))};
  write_poses_csv(tmp.file("p.csv"), T);
  const auto back = read_poses_file(tmp.file("p.csv"));
  ASSERT_EQ(back.size(), 2u);
  for (int i = 0; i < 2; ++i) EXPECT_TRUE(back[i].isApprox(T[i], 1e-9)) << i;
  // Columns by the header's names, in any order.
  write_text(tmp.file("o.csv"), "yaw_deg,x,y,z,roll_deg,pitch_deg\n90,1,2,3,0,0\n");
  const auto o = read_poses_file(tmp.file("o.csv"));
  ASSERT_EQ(o.size(), 1u);
  EXPECT_NEAR(o[0].translation().z(), 3.0, 1e-12);
  EXPECT_NEAR((o[0] * Vec3(1, 0, 0) - Vec3(1, 3, 3)).norm(), 0.0, 1e-9);
  // TUM: t x y z qx qy qz qw.
  write_text(tmp.file("t.tum"), "# evo\n0.0 1 2 0 0 0 0.7071068 0.7071068\n");
  const auto t = read_poses_file(tmp.file("t.tum"));
  ASSERT_EQ(t.size(), 1u);
  EXPECT_NEAR(rad2deg(rpy_of(t[0].linear())[2]), 90.0, 1e-4);
  for (const std::string bad :
       {"1 2 3 4 5 6\n", "x,y,z,roll,pitch,yaw\n1,2,3,4,5,6\n", "0 1 2 3 0 0 0 2\n",
        "1,2,nan,0,0,0\n", "1,2,3,0,0,0\n1 2 3 0 0 0\n"}) {
    write_text(tmp.file("bad.csv"), bad);
    try {
      read_poses_file(tmp.file("bad.csv"));
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const Error& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind(tmp.file("bad.csv"), 0), 0u) << m;
      EXPECT_NE(m.find("line "), std::string::npos) << m;
    }
  }
}

}  // namespace
}  // namespace gridnbv
