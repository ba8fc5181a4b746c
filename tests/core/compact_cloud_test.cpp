#include "gridnbv/core/compact_cloud.hpp"

#include <gtest/gtest.h>

#include "gridnbv/core/error.hpp"

namespace gridnbv {
namespace {

TEST(CompactCloud, KeepsTheReturnsWithinHalfAStepAndTheirPixels) {
  PointCloud c;
  for (int i = 0; i < 100; ++i) {
    c.points.emplace_back(0.37f * i - 7.9f, 0.011f * i, 2.5f - 0.03f * i);
    c.line.push_back(static_cast<std::uint16_t>(i / 10));
    c.beam.push_back(static_cast<std::uint16_t>(i % 10));
    c.range_m.push_back(c.points.back().norm());
    c.returned.push_back(i % 7 != 0);  // every 7th a no-return
  }
  const CompactCloud k(c);
  EXPECT_EQ(k.size(), c.count_returns());
  EXPECT_TRUE(k.has_structure());
  EXPECT_LE(k.max_error_m(), 28.7f / 32767);  // the step: at most twice extent / 32767
  EXPECT_LT(k.bytes(), c.count_returns() * 12);
  const PointCloud d = k.decode();
  ASSERT_EQ(d.size(), k.size());
  std::size_t j = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!c.is_return(i)) continue;
    EXPECT_LE((d.points[j] - c.points[i]).cwiseAbs().maxCoeff(), k.max_error_m() + 1e-6f);
    EXPECT_EQ(d.line[j], c.line[i]);
    EXPECT_EQ(d.beam[j], c.beam[i]);
    EXPECT_NEAR(d.range_m[j], c.range_m[i], 2 * k.max_error_m());
    ++j;
  }
  Iso3 T = Iso3::Identity();
  T.translation() = Vec3(10, 0, 0);
  EXPECT_NEAR(k.decode_points(T).points[0].x(), d.points[0].x() + 10, 1e-5);
  // A long-range image keeps its points too, on a coarser step.
  PointCloud far;
  far.points = {Vec3f(900.0f, 0, 0), Vec3f(-1.0f, 0.5f, 0)};
  const CompactCloud kf(far);
  EXPECT_NEAR(kf.decode().points[0].x(), 900.0f, kf.max_error_m());
  EXPECT_FALSE(kf.has_structure());
  far.points[1].x() = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(CompactCloud{far}, Error);
}

}  // namespace
}  // namespace gridnbv
