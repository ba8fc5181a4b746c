#include "gridnbv/io/cloud_io.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "gridnbv/core/error.hpp"
#include "gridnbv/sensor/rosi.hpp"
#include "gridnbv/world/load.hpp"
#include "test_util.hpp"

namespace gridnbv {
namespace {

PointCloud lab_scan() {
  const World lab = load_world("builtin:lab");
  const RayCaster rc(lab.mesh);
  const RosiScanner sc;
  PointCloud c = sc.scan(rc, sc.sensor_pose({1.0, 1.0, 0.0}), 5).world_cloud();
  c.intensity.resize(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) c.intensity[i] = static_cast<float>(i % 97) * 0.5f;
  return c;
}

void expect_equal(const PointCloud& a, const PointCloud& b, float tol) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    ASSERT_LE((a.points[i] - b.points[i]).norm(), tol) << i;
  EXPECT_EQ(a.line, b.line);
  EXPECT_EQ(a.beam, b.beam);
  EXPECT_EQ(a.returned, b.returned);
  ASSERT_EQ(a.range_m.size(), b.range_m.size());
  for (std::size_t i = 0; i < a.range_m.size(); ++i) ASSERT_NEAR(a.range_m[i], b.range_m[i], tol);
  ASSERT_EQ(a.intensity.size(), b.intensity.size());
}

TEST(CloudIo, RoundTripsEveryFormatWithAllFields) {
  test::TempDir tmp;
  const PointCloud c = lab_scan();
  ASSERT_GT(c.size() - c.count_returns(), 0u);  // no-returns are kept
  for (const auto& [file, fmt] : std::vector<std::pair<std::string, CloudEncoding>>{
           {"a.ply", CloudEncoding::kAscii},
           {"b.ply", CloudEncoding::kBinary},
           {"c.pcd", CloudEncoding::kAscii},
           {"d.pcd", CloudEncoding::kBinary},
           {"e.pcd", CloudEncoding::kBinaryCompressed}}) {
    write_cloud(tmp.file(file), c, fmt);
    const CloudReadResult r = read_cloud(tmp.file(file));
    expect_equal(c, r.cloud, fmt == CloudEncoding::kAscii ? 1e-5f : 0.0f);
    EXPECT_TRUE(r.ignored_fields.empty()) << file;
  }
  // Compression pays on a depth image.
  EXPECT_LT(std::filesystem::file_size(tmp.file("e.pcd")),
            std::filesystem::file_size(tmp.file("d.pcd")));
}

TEST(CloudIo, LzfRoundTripAndCorruption) {
  std::vector<unsigned char> in(100000);
  for (std::size_t i = 0; i < in.size(); ++i)
    in[i] = static_cast<unsigned char>((i * 7) % 13 + (i / 1000));
  const auto comp = lzf_compress(in.data(), in.size());
  std::vector<unsigned char> out(in.size());
  ASSERT_TRUE(lzf_decompress(comp.data(), comp.size(), out.data(), out.size()));
  EXPECT_EQ(in, out);
  EXPECT_FALSE(lzf_decompress(comp.data(), comp.size() / 2, out.data(), out.size()));
  std::vector<unsigned char> bad = {0xE0, 0xFF, 0xFF};  // back-reference before the start
  EXPECT_FALSE(lzf_decompress(bad.data(), bad.size(), out.data(), out.size()));
}

// Every bad input: an Error whose one-line message starts with the file's name.
void expect_bad(const std::string& path, const std::string& needle) {
  try {
    read_cloud(path);
    ADD_FAILURE() << "no error for " << path;
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(path, 0), 0u) << m;
    EXPECT_NE(m.find(needle), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

TEST(CloudIo, BadPlyInputs) {
  test::TempDir tmp;
  expect_bad(tmp.file("missing.ply"), "no such file");
  const std::string hdr =
      "ply\nformat binary_little_endian 1.0\nelement vertex 10\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n";
  test::write_text(tmp.file("trunc.ply"), hdr + std::string(50, '\0'));
  expect_bad(tmp.file("trunc.ply"), "the file holds");
  test::write_text(tmp.file("huge.ply"),
                   "ply\nformat binary_little_endian 1.0\nelement vertex 999999999999\n"
                   "property float x\nproperty float y\nproperty float z\nend_header\n");
  expect_bad(tmp.file("huge.ply"), "promises");
  test::write_text(tmp.file("nohdr.ply"),
                   "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n");
  expect_bad(tmp.file("nohdr.ply"), "end_header");
  test::write_text(tmp.file("magic.ply"), "PLY?\n");
  expect_bad(tmp.file("magic.ply"), "not a PLY");
  test::write_text(tmp.file("type.ply"),
                   "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                   "property float y\nproperty quad z\nend_header\n1 2 3\n");
  expect_bad(tmp.file("type.ply"), "unknown property type 'quad'");
  test::write_text(tmp.file("nan.ply"),
                   "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
                   "property float y\nproperty float z\nend_header\n1 2 3\nnan 2 3\n");
  expect_bad(tmp.file("nan.ply"), "point 1 has a non-finite coordinate");
  test::write_text(tmp.file("text.ply"),
                   "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                   "property float y\nproperty float z\nend_header\n1 two 3\n");
  expect_bad(tmp.file("text.ply"), "not a number");
  test::write_text(tmp.file("noxyz.ply"),
                   "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                   "end_header\n1\n");
  expect_bad(tmp.file("noxyz.ply"), "no x, y and z");
  test::write_text(tmp.file("short.ply"),
                   "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                   "property float y\nproperty float z\nend_header\n1 2 3\n");
  expect_bad(tmp.file("short.ply"), "promises");
  // A binary NaN.
  std::string bin = hdr;
  bin.replace(bin.find("vertex 10"), 9, "vertex 1");
  float xyz[3] = {1, std::numeric_limits<float>::quiet_NaN(), 3};
  bin.append(reinterpret_cast<const char*>(xyz), 12);
  test::write_text(tmp.file("binnan.ply"), bin);
  expect_bad(tmp.file("binnan.ply"), "non-finite");
}

TEST(CloudIo, BadPcdInputs) {
  test::TempDir tmp;
  expect_bad(tmp.file("missing.pcd"), "no such file");
  const std::string hdr =
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 10\nHEIGHT 1\nPOINTS "
      "10\n";
  test::write_text(tmp.file("trunc.pcd"), hdr + "DATA binary\n" + std::string(60, '\0'));
  expect_bad(tmp.file("trunc.pcd"), "the file holds");
  test::write_text(tmp.file("ascii.pcd"), hdr + "DATA ascii\n1 2 3\n4 5 6\n");
  expect_bad(tmp.file("ascii.pcd"), "promises");
  test::write_text(tmp.file("type.pcd"),
                   "FIELDS x y z\nSIZE 4 4 4\nTYPE F F Q\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n");
  expect_bad(tmp.file("type.pcd"), "unknown field type 'Q'");
  test::write_text(tmp.file("size.pcd"),
                   "FIELDS x y z\nSIZE 4 4 3\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n");
  expect_bad(tmp.file("size.pcd"), "unknown type F3");
  test::write_text(
      tmp.file("count.pcd"),
      "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 2\nPOINTS 3\nDATA ascii\n");
  expect_bad(tmp.file("count.pcd"), "differs from POINTS");
  test::write_text(tmp.file("nodata.pcd"), "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\n");
  expect_bad(tmp.file("nodata.pcd"), "no DATA line");
  test::write_text(
      tmp.file("nan.pcd"),
      "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA ascii\nnan 1 2\n");
  expect_bad(tmp.file("nan.pcd"), "non-finite");
  test::write_text(tmp.file("fmt.pcd"), hdr + "DATA zip\n");
  expect_bad(tmp.file("fmt.pcd"), "unknown DATA format");
  // binary_compressed: sizes that do not add up, a huge claimed size, corrupt LZF.
  auto compressed = [&](std::uint32_t csize, std::uint32_t usize, const std::string& payload) {
    std::string s = hdr + "DATA binary_compressed\n";
    s.append(reinterpret_cast<const char*>(&csize), 4);
    s.append(reinterpret_cast<const char*>(&usize), 4);
    return s + payload;
  };
  test::write_text(tmp.file("c1.pcd"), compressed(4, 119, "abcd"));
  expect_bad(tmp.file("c1.pcd"), "need 120");
  test::write_text(tmp.file("c2.pcd"), compressed(4000, 120, "abcd"));
  expect_bad(tmp.file("c2.pcd"), "exceeds the file");
  test::write_text(tmp.file("c3.pcd"), compressed(3, 120, std::string("\xE0\xFF\xFF", 3)));
  expect_bad(tmp.file("c3.pcd"), "corrupt LZF");
  expect_bad(tmp.file("x.xyz"), "unknown point cloud format");
}

TEST(CloudIo, WritesAreAtomicAndValidated) {
  test::TempDir tmp;
  PointCloud c;
  c.points = {Vec3f(1, 2, 3)};
  write_cloud(tmp.file("ok.ply"), c);
  PointCloud bad = c;
  bad.points.push_back(Vec3f(std::numeric_limits<float>::quiet_NaN(), 0, 0));
  EXPECT_THROW(write_cloud(tmp.file("ok.ply"), bad), Error);
  EXPECT_EQ(read_cloud(tmp.file("ok.ply")).cloud.size(), 1u);  // the old file is intact
  bad = c;
  bad.line = {1, 2};
  EXPECT_THROW(write_cloud(tmp.file("ok.pcd"), bad), Error);
  EXPECT_FALSE(std::filesystem::exists(tmp.file("ok.pcd")));
  EXPECT_THROW(write_cloud(tmp.file("no/such/dir/x.ply"), c), Error);
  for (const auto& e : std::filesystem::directory_iterator(tmp.path()))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
}

TEST(CloudIoRealData, SmallGicpPairPly) {
  GRIDNBV_REQUIRE_DATA(src, "scans/small-gicp-pair/source.ply");
  const CloudReadResult r = read_cloud(src);
  EXPECT_EQ(r.cloud.size(), 69792u);
  EXPECT_TRUE(r.cloud.has_intensity());  // scalar_intensity
}

TEST(CloudIoRealData, PclCompressedAndAsciiPcd) {
  GRIDNBV_REQUIRE_DATA(room, "scans/pcl-room-scans/room_scan1.pcd");
  GRIDNBV_REQUIRE_DATA(bunny, "scans/pcl-bunny/bun0.pcd");
  EXPECT_EQ(read_cloud(room).cloud.size(), 112586u);
  const CloudReadResult b = read_cloud(bunny);
  EXPECT_EQ(b.cloud.size(), 397u);
  EXPECT_EQ(b.ignored_fields.size(), 4u);  // normal_x normal_y normal_z curvature
  GRIDNBV_REQUIRE_DATA(old, "scans/pcl-bunny/bun4.pcd");
  EXPECT_EQ(read_cloud(old).cloud.size(), 361u);
}

}  // namespace
}  // namespace gridnbv
