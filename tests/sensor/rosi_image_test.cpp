#include "gridnbv/sensor/rosi_image.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "gridnbv/core/error.hpp"
#include "gridnbv/core/random.hpp"

namespace gridnbv {
namespace {

// A synthetic RoSi image: every beam returns at a range that varies with the beam; every 7th beam
// is a no-return.
DepthImage synthetic(const RosiScanner& sc) {
  DepthImage img;
  img.lines = sc.settings().lines, img.beams = sc.settings().beams_per_line;
  PointCloud& c = img.cloud;
  const auto& d = sc.directions();
  for (std::size_t k = 0; k < d.size(); ++k) {
    const bool ret = k % 7 != 0;
    const float r = ret ? 1.0f + 0.5f * std::sin(0.01f * static_cast<float>(k)) : 8.0f;
    c.points.push_back(d[k] * r);
    c.line.push_back(static_cast<std::uint16_t>(k / img.beams));
    c.beam.push_back(static_cast<std::uint16_t>(k % img.beams));
    c.range_m.push_back(r);
    c.returned.push_back(ret ? 1 : 0);
  }
  return img;
}

TEST(RosiImage, ACloudWithLinesAndBeamsIsTakenBeamByBeam) {
  const RosiScanner sc;
  const DepthImage want = synthetic(sc);
  PointCloud shuffled = want.cloud;
  Rng rng(3);
  for (std::size_t k = shuffled.size() - 1; k > 0; --k) {
    const std::size_t j = rng.next() % (k + 1);
    std::swap(shuffled.points[k], shuffled.points[j]);
    std::swap(shuffled.line[k], shuffled.line[j]);
    std::swap(shuffled.beam[k], shuffled.beam[j]);
    std::swap(shuffled.range_m[k], shuffled.range_m[j]);
    std::swap(shuffled.returned[k], shuffled.returned[j]);
  }
  const DepthImage got = rosi_image_from_cloud(shuffled, sc.settings(), "t");
  ASSERT_EQ(got.cloud.size(), want.cloud.size());
  EXPECT_EQ(got.lines, 180);
  EXPECT_EQ(got.beams, 360);
  EXPECT_EQ(got.cloud.returned, want.cloud.returned);
  for (std::size_t k = 0; k < want.cloud.size(); ++k)
    ASSERT_LT((got.cloud.points[k] - want.cloud.points[k]).norm(), 1e-5f) << k;
}

// A driver's plain xyz cloud (no-returns as NaN, in any order) is binned back to its beams. The
// heading beam (alpha = 0) is one direction shared by all lines: only one of them keeps a point.
TEST(RosiImage, APlainCloudIsBinnedByTheRosiGeometry) {
  const RosiScanner sc;
  const DepthImage want = synthetic(sc);
  PointCloud plain;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t k = want.cloud.size(); k-- > 0;)
    plain.points.push_back(want.cloud.is_return(k) ? want.cloud.points[k] : Vec3f(nan, nan, nan));
  const DepthImage got = rosi_image_from_cloud(plain, sc.settings(), "t");
  ASSERT_EQ(got.cloud.size(), want.cloud.size());
  std::size_t differ = 0;
  for (std::size_t k = 0; k < want.cloud.size(); ++k) {
    if (want.cloud.beam[k] == 180) continue;
    differ += got.cloud.returned[k] != want.cloud.returned[k] ||
              (got.cloud.points[k] - want.cloud.points[k]).norm() > 1e-4f;
  }
  EXPECT_EQ(differ, 0u);
  // No-returns lie at max range along their beam.
  EXPECT_EQ(got.cloud.returned[7], 0);
  EXPECT_NEAR(got.cloud.range_m[7], 8.0f, 1e-6f);
  EXPECT_LT((got.cloud.points[7] - sc.directions()[7] * 8.0f).norm(), 1e-4f);
}

TEST(RosiImage, RangeLimitsAndBadFieldsAreApplied) {
  RosiSettings s;
  s.lines = 4, s.beams_per_line = 8;
  PointCloud c;
  c.points = {Vec3f(0.01f, 0, 0), Vec3f(20, 0, 0), Vec3f(2, 0, 0)};
  DepthImage img = rosi_image_from_cloud(c, s, "t");
  EXPECT_EQ(img.cloud.count_returns(), 1u);  // too close and too far are no-returns
  c.points = {Vec3f(2, 0, 0)};
  c.line = {4}, c.beam = {0};
  try {
    rosi_image_from_cloud(c, s, "cloud.pcd");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cloud.pcd: point 0 has line 4"), std::string::npos);
  }
  c.line.clear(), c.beam.clear();
  c.points = {Vec3f(std::numeric_limits<float>::infinity(), 0, 0)};
  EXPECT_THROW(rosi_image_from_cloud(c, s, "t"), Error);
}

}  // namespace
}  // namespace gridnbv
