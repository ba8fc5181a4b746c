#include "gridnbv/mapping/map_model.hpp"

#include <gtest/gtest.h>

#include "gridnbv/core/error.hpp"
#include "gridnbv/sensor/rosi.hpp"
#include "gridnbv/world/load.hpp"

namespace gridnbv {
namespace {

struct Images {
  World world = load_world("builtin:lab");
  RayCaster rc{world.mesh};
  RosiScanner sc;
  PointCloud at(const Pose2& p, std::uint64_t seed) {
    return sc.scan(rc, sc.sensor_pose(p, world.floor_z_m), seed).cloud;  // sensor frame
  }
};

// The map after a loop closure is the map built from every image at the corrected poses, and a
// view's unseen marks stay.
TEST(MapModel, ARebuildEqualsTheMapBuiltAtTheCorrectedPoses) {
  Images im;
  const Pose2 a{1.5, 4.0, 0.0}, b{2.2, 3.2, 1.0}, c{2.8, 4.6, -2.0};
  const Pose2 b_off{b.x + 0.12, b.y - 0.05, b.yaw + 0.02};  // b as odometry had it
  const PointCloud ia = im.at(a, 1), ib = im.at(b, 2), ic = im.at(c, 3);
  const Vec2 hidden(26.025, 12.025);  // a cell no image sees (outside the building)
  const Iso3 T_bs = im.sc.settings().T_base_sensor();

  MapModel m(GridSettings{}, T_bs);
  m.add(ia, a);
  m.add(ib, b_off);
  m.mark_unseen(std::vector<Vec2>{hidden});
  const PoseUpdate corrected{{a, b, c}, true};
  const std::size_t before = m.grid().count_explored();
  const MapUpdate up = m.add(ic, c, corrected);
  EXPECT_TRUE(up.rebuilt);
  EXPECT_EQ(m.rebuilds(), 1);
  EXPECT_EQ(up.cells_newly_explored, m.grid().count_explored() - before);

  MapModel fresh(GridSettings{}, T_bs);
  fresh.add(ia, a);
  fresh.add(ib, b);
  fresh.add(ic, c);
  fresh.mark_unseen(std::vector<Vec2>{hidden});
  const NavGrid& g = m.grid();
  const NavGrid& f = fresh.grid();
  std::size_t compared = 0;
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x) {
      const auto q = g.cell_of(f.cell_center(x, y));
      if (!q) {
        ASSERT_FALSE(f.is_explored(x, y));
        continue;
      }
      ASSERT_EQ(f.cell(x, y).flags, g.cell(q->x(), q->y()).flags) << x << ", " << y;
      compared += f.is_explored(x, y);
    }
  EXPECT_GT(compared, 1000u);
  const auto h = g.cell_of(hidden);
  ASSERT_TRUE(h);
  EXPECT_TRUE(g.is_unseen(h->x(), h->y()));
  // The model follows the poses too.
  const auto clouds = m.world_clouds(), expected = fresh.world_clouds();
  ASSERT_EQ(clouds.size(), 3u);
  for (std::size_t i = 0; i < clouds.size(); ++i) {
    ASSERT_EQ(clouds[i].size(), expected[i].size());
    for (std::size_t k = 0; k < clouds[i].size(); k += 97)
      EXPECT_LT((clouds[i].points[k] - expected[i].points[k]).norm(), 1e-4f);
  }
}

// Issue 26: the grid stays the size of what the images could see. Loop closures do not grow it
// (each rebuild had grown it by the margin on every side: b31's grid ended 6 times the
// building), and it covers the sensor's range around each image (its no-returns), so the
// unknown a view could see is on the grid.
TEST(MapModel, TheGridCoversTheViewsAndRebuildsDoNotGrowIt) {
  Images im;
  const Iso3 T_bs = im.sc.settings().T_base_sensor();
  MapModel m(GridSettings{}, T_bs);
  const Pose2 a{1.5, 4.0, 0.0};
  const PointCloud first = im.at(a, 1);
  m.add(first, a);
  const int w = m.grid().width(), h = m.grid().height();
  const double range = im.sc.settings().max_range_m;
  const Eigen::Isometry3f T = im.sc.sensor_pose(a, im.world.floor_z_m).cast<float>();
  std::size_t misses = 0;
  for (std::size_t i = 0; i < first.size(); ++i) {
    misses += !first.is_return(i);
    const Vec3f p = T * first.points[i];
    ASSERT_TRUE(m.grid().cell_of(p.head<2>().cast<double>())) << "point " << i;
  }
  EXPECT_GT(misses, 0u);  // a few beams leave through the door at max range
  for (int i = 0; i < 20; ++i)
    m.add(im.at(a, 2 + i), a, PoseUpdate{std::vector<Pose2>(i + 2, a), true});
  EXPECT_EQ(m.rebuilds(), 20);
  EXPECT_EQ(m.grid().width(), w);
  EXPECT_EQ(m.grid().height(), h);
  const double extent_m = std::max(w, h) * m.grid().cell_m();
  EXPECT_LE(extent_m, 2 * range + 2 * GridSettings{}.grow_margin_m + 2 * 64 * 0.05);
}

// What the map model keeps: returns only (the model), the no-returns' floor crossings as void
// cells, and a volumetric map only when asked for one.
TEST(MapModel, KeepsTheReturnsAndAVolumeOnlyWhenAsked) {
  Images im;
  const Iso3 T_bs = im.sc.settings().T_base_sensor();
  const PointCloud img = im.at({10.0, 1.0, 0.0}, 4);  // along the corridor: no-returns
  ASSERT_LT(img.count_returns(), img.size());
  MapModel plain(GridSettings{}, T_bs);
  const MapUpdate up = plain.add(img, {10.0, 1.0, 0.0});
  EXPECT_EQ(plain.volume(), nullptr);
  EXPECT_EQ(plain.last_points().size(), img.count_returns());
  EXPECT_EQ(plain.world_clouds().front().size(), img.count_returns());
  EXPECT_EQ(up.cells_newly_explored, plain.grid().count_explored());
  EXPECT_EQ(plain.images(), 1u);
  MapModel with_volume(GridSettings{}, T_bs, VolumetricMapSettings{});
  with_volume.add(img, {10.0, 1.0, 0.0});
  ASSERT_NE(with_volume.volume(), nullptr);
  EXPECT_GT(with_volume.volume()->leaf_count(), 0u);
  const auto rev = with_volume.revision();
  with_volume.mark_unseen(std::vector<Vec2>{{30.0, 30.0}});
  EXPECT_NE(with_volume.revision(), rev);  // a plan made before is stale
}

// The model is visited one image at a time, as world_clouds has it, and registration gets each
// image's returns back with their pixels, within the storage's quantisation.
TEST(MapModel, TheModelIsVisitedImageByImageAndImagesComeBack) {
  Images im;
  MapModel m(GridSettings{}, im.sc.settings().T_base_sensor());
  const PointCloud first = im.at({2.0, 1.2, 0.0}, 1);
  m.add(first, {2.0, 1.2, 0.0});
  m.add(im.at({4.0, 1.5, 0.5}, 2), {4.0, 1.5, 0.5});
  const auto copy = m.world_clouds();
  std::size_t k = 0;
  m.world_model()([&](const PointCloud& c) {
    ASSERT_LT(k, copy.size());
    ASSERT_EQ(c.size(), copy[k].size());
    EXPECT_EQ(c.points.back(), copy[k].points.back());
    ++k;
  });
  EXPECT_EQ(k, copy.size());
  const DepthImage back_img = m.sensor_image(0);
  const PointCloud& back = back_img.cloud;
  int lines = 0, beams = 0;
  for (std::size_t i = 0; i < first.size(); ++i)
    lines = std::max<int>(lines, first.line[i] + 1),
    beams = std::max<int>(beams, first.beam[i] + 1);
  EXPECT_EQ(back_img.lines, lines);  // the image's size, no-returns included
  EXPECT_EQ(back_img.beams, beams);
  ASSERT_EQ(back.size(), first.count_returns());
  ASSERT_TRUE(back.has_line() && back.has_beam() && back.has_range());
  std::size_t j = 0;
  for (std::size_t i = 0; i < first.size(); ++i) {
    if (!first.is_return(i)) continue;
    EXPECT_EQ(back.line[j], first.line[i]);
    EXPECT_LT((back.points[j] - first.points[i]).norm(), 0.001f);
    ++j;
  }
}

}  // namespace
}  // namespace gridnbv
