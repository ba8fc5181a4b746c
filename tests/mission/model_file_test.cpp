// model.ply: the merged model by default, every return on request (issue 23, item 4).
#include "gridnbv/mission/model_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "gridnbv/core/error.hpp"
#include "gridnbv/eval/model_error.hpp"
#include "gridnbv/io/cloud_io.hpp"
#include "test_util.hpp"

namespace gridnbv {
namespace {

// Two overlapping images of a wall: many returns per 2 cm cube.
std::vector<PointCloud> two_images() {
  std::vector<PointCloud> out(2);
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < 200; ++i)
      for (int j = 0; j < 100; ++j)
        out[k].points.emplace_back(3.0f, 0.005f * i + 0.002f * k, 0.005f * j);
  return out;
}

TEST(ModelFile, TheMergedModelByDefaultEveryReturnOnRequest) {
  test::TempDir tmp;
  const std::vector<PointCloud> images = two_images();
  const PointCloud merged = merge_model(images, 0.02);
  std::size_t slab_points = 0;
  const auto count = [&](const PointCloud& s, std::span<const std::uint32_t> first) {
    slab_points += s.size();
    ASSERT_EQ(first.size(), s.size());
    for (const auto f : first) EXPECT_LT(f, 2u);
  };
  write_model_ply(tmp.file("m.ply"), visit_each(images), 0.02, false, count);
  const PointCloud m = read_cloud(tmp.file("m.ply")).cloud;
  ASSERT_EQ(m.size(), merged.size());
  EXPECT_LT(m.size(), 40000u / 10);  // 5 mm spacing, twice: about 25 returns a cube
  EXPECT_EQ(slab_points, merged.size());
  for (std::size_t i = 0; i < m.size(); ++i) EXPECT_EQ(m.points[i], merged.points[i]) << i;
  slab_points = 0;
  write_model_ply(tmp.file("raw.ply"), visit_each(images), 0.02, true, count);
  EXPECT_EQ(read_cloud(tmp.file("raw.ply")).cloud.size(), 40000u);
  EXPECT_EQ(slab_points, merged.size());  // the evaluation sees the merged model either way
  // Nothing but the two files is left behind.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(tmp.path())) ++files, (void)e;
  EXPECT_EQ(files, 2);
  EXPECT_THROW(write_model_ply(tmp.file("no/such/dir/m.ply"), visit_each(images), 0.02, false),
               Error);
}

}  // namespace
}  // namespace gridnbv
