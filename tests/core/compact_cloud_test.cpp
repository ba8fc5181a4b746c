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

// A depth image in pixel order keeps its pixels as runs (about 6 bytes a return); one in any other
// order keeps every return's line and beam, and both give them back.
TEST(CompactCloud, KeepsPixelsInAnyOrder) {
  PointCloud ordered, shuffled;
  for (int l = 0; l < 180; ++l)
    for (int b = 0; b < 360; ++b) {
      const bool ret = (b / 40 + l) % 5 != 0;  // gaps of no-returns
      ordered.points.emplace_back(0.01f * b, 0.02f * l, 1.0f);
      ordered.line.push_back(static_cast<std::uint16_t>(l));
      ordered.beam.push_back(static_cast<std::uint16_t>(b));
      ordered.returned.push_back(ret);
    }
  for (std::size_t i = 0; i < ordered.size(); ++i) {
    const std::size_t k = (i * 7919) % ordered.size();  // a permutation (7919 is prime)
    shuffled.points.push_back(ordered.points[k]);
    shuffled.line.push_back(ordered.line[k]);
    shuffled.beam.push_back(ordered.beam[k]);
    shuffled.returned.push_back(ordered.returned[k]);
  }
  for (const PointCloud* c : {&ordered, &shuffled}) {
    const CompactCloud k(*c);
    EXPECT_EQ(k.image_lines(), 180);
    EXPECT_EQ(k.image_beams(), 360);
    const PointCloud d = k.decode();
    ASSERT_EQ(d.size(), c->count_returns());
    std::size_t j = 0;
    for (std::size_t i = 0; i < c->size(); ++i) {
      if (!c->is_return(i)) continue;
      ASSERT_EQ(d.line[j], c->line[i]) << i;
      ASSERT_EQ(d.beam[j], c->beam[i]) << i;
      EXPECT_LE((d.points[j] - c->points[i]).cwiseAbs().maxCoeff(), k.max_error_m() + 1e-6f);
      ++j;
    }
  }
  EXPECT_LT(CompactCloud(ordered).bytes(), ordered.count_returns() * 6 + 4096);
  EXPECT_LE(CompactCloud(shuffled).bytes(), shuffled.count_returns() * 10);
  // A structured cloud without returns keeps its size and gives back nothing.
  PointCloud none = ordered;
  none.returned.assign(none.size(), 0);
  const CompactCloud kn(none);
  EXPECT_TRUE(kn.has_structure());
  EXPECT_EQ(kn.decode().size(), 0u);
}

}  // namespace
}  // namespace gridnbv
