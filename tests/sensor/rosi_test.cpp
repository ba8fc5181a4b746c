#include "gridnbv/sensor/rosi.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "gridnbv/core/error.hpp"
#include "gridnbv/world/load.hpp"
#include "gridnbv/world/world_spec.hpp"

namespace gridnbv {
namespace {

// A closed 4 m x 6 m x 2.5 m shoebox as bare faces (no wall thickness): ranges are analytic.
TriangleMesh shoebox(double sx, double sy, double sz) {
  TriangleMesh m;
  m.add_aabb(Vec3(0, 0, -1), Vec3(sx, sy, 0));       // floor slab
  m.add_aabb(Vec3(0, 0, sz), Vec3(sx, sy, sz + 1));  // ceiling slab
  m.add_aabb(Vec3(-1, 0, 0), Vec3(0, sy, sz));       // walls
  m.add_aabb(Vec3(sx, 0, 0), Vec3(sx + 1, sy, sz));
  m.add_aabb(Vec3(-1, -1, -1), Vec3(sx + 1, 0, sz + 1));
  m.add_aabb(Vec3(-1, sy, -1), Vec3(sx + 1, sy + 1, sz + 1));
  return m;
}

// Distance from o along d to the inside of the box [0, s].
double analytic_range(const Vec3& o, const Vec3& d, const Vec3& s) {
  double t = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (d[k] > 1e-12) t = std::min(t, (s[k] - o[k]) / d[k]);
    if (d[k] < -1e-12) t = std::min(t, -o[k] / d[k]);
  }
  return t;
}

TEST(Rosi, BeamPatternIs180LinesOf360Beams) {
  const RosiScanner sc;
  ASSERT_EQ(sc.directions().size(), 64800u);
  for (const auto& d : sc.directions()) {
    EXPECT_NEAR(d.norm(), 1.0f, 1e-6);
    EXPECT_GE(d.x(), -1e-6f);  // forward hemisphere only
  }
  // Densest in the heading direction: beams within 5 deg of the heading vs within 5 deg of the
  // sideways direction (which every line also crosses only once).
  auto count_near = [&](const Vec3f& axis) {
    int n = 0;
    for (const auto& d : sc.directions()) n += d.dot(axis) > std::cos(deg2rad(5.0));
    return n;
  };
  const int center = count_near(Vec3f::UnitX());
  const int side = count_near(Vec3(0, std::cos(0.3), std::sin(0.3)).cast<float>());
  const int up = count_near(Vec3f::UnitZ());
  EXPECT_GT(center, 5 * side);
  EXPECT_GT(center, 5 * up);
  // Line 0 is the horizontal scan.
  for (int j = 0; j < 360; ++j) EXPECT_NEAR(sc.directions()[j].z(), 0.0f, 1e-6);
}

TEST(Rosi, RangesMatchAnalyticGeometryWithin1mm) {
  const Vec3 size(4, 6, 2.5);
  const RayCaster rc(shoebox(size.x(), size.y(), size.z()));
  RosiSettings s;
  s.range_noise_sigma_m = 0.0;
  s.max_range_m = 20.0;
  const RosiScanner sc(s);
  const Iso3 T = iso3_from_xyzrpy(1.3, 2.2, 0.8, 0.05, -0.1, 0.7);
  const DepthImage img = sc.scan(rc, T, 1);
  ASSERT_EQ(img.cloud.size(), 64800u);
  double worst = 0.0;
  for (std::size_t k = 0; k < img.cloud.size(); ++k) {
    ASSERT_TRUE(img.cloud.is_return(k));
    const Vec3 d = T.linear() * sc.directions()[k].cast<double>();
    const double expect = analytic_range(T.translation(), d, size);
    worst = std::max(worst, std::abs(img.cloud.range_m[k] - expect));
  }
  EXPECT_LT(worst, 1e-3);
  // Points lie on their beams at their range.
  const auto& p = img.cloud.points[1234];
  EXPECT_NEAR(p.norm(), img.cloud.range_m[1234], 1e-4);
}

TEST(Rosi, NoiseIsGaussianWithTheSetSigmaAndSeeded) {
  const Vec3 size(4, 6, 2.5);
  const RayCaster rc(shoebox(size.x(), size.y(), size.z()));
  RosiSettings s;
  s.max_range_m = 20.0;
  const RosiScanner sc(s);
  const Iso3 T = iso3_from_xyzrpy(2, 3, 1, 0, 0, 0.3);
  const DepthImage a = sc.scan(rc, T, 7), b = sc.scan(rc, T, 7), c = sc.scan(rc, T, 8);
  EXPECT_EQ(a.cloud.range_m, b.cloud.range_m);
  EXPECT_NE(a.cloud.range_m, c.cloud.range_m);
  // Into a reused image (one that held another scan): the same image.
  DepthImage reused = c;
  reused.cloud.intensity.assign(reused.cloud.size(), 1.0f);
  sc.scan_into(reused, rc, T, 7);
  EXPECT_EQ(reused.cloud.range_m, a.cloud.range_m);
  EXPECT_EQ(reused.cloud.returned, a.cloud.returned);
  EXPECT_EQ(reused.cloud.line, a.cloud.line);
  EXPECT_TRUE(reused.cloud.intensity.empty());
  double sum = 0, sum2 = 0;
  for (std::size_t k = 0; k < a.cloud.size(); ++k) {
    const Vec3 d = T.linear() * sc.directions()[k].cast<double>();
    const double e = a.cloud.range_m[k] - analytic_range(T.translation(), d, size);
    sum += e;
    sum2 += e * e;
  }
  const double n = static_cast<double>(a.cloud.size());
  EXPECT_NEAR(sum / n, 0.0, 5e-4);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.01, 5e-4);
}

TEST(Rosi, NoReturnsDownALongCorridorAreKeptWithTheirDirection) {
  const World lab = load_world("builtin:lab");
  const RayCaster rc(lab.mesh);
  const RosiScanner sc;
  // In the corridor, looking along it: the far end is beyond 8 m.
  const DepthImage along = sc.scan(rc, sc.sensor_pose({1.0, 1.0, 0.0}), 3);
  // In room A, looking at a wall 5.5 m away: everything returns.
  const DepthImage room = sc.scan(rc, sc.sensor_pose({1.5, 4.0, 0.0}), 3);
  EXPECT_GT(along.no_return_share(), 0.01);
  EXPECT_LT(room.no_return_share(), 0.001);
  // The heading beam of every line is a no-return, kept at max range along its direction.
  for (int line = 0; line < along.lines; ++line) {
    const std::size_t k = along.index(line, along.beams / 2);
    EXPECT_EQ(along.cloud.returned[k], 0);
    EXPECT_FLOAT_EQ(along.cloud.range_m[k], 8.0f);
    EXPECT_NEAR(along.cloud.points[k].x(), 8.0f, 1e-4);
    EXPECT_EQ(along.cloud.line[k], line);
    EXPECT_EQ(along.cloud.beam[k], along.beams / 2);
  }
}

TEST(Rosi, ImpossibleSettingsAreRejected) {
  RosiSettings s;
  s.lines = 0;
  EXPECT_THROW(RosiScanner{s}, Error);
  s = {};
  s.max_range_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(RosiScanner{s}, Error);
  s = {};
  s.range_noise_sigma_m = -1;
  EXPECT_THROW(RosiScanner{s}, Error);
}

}  // namespace
}  // namespace gridnbv
