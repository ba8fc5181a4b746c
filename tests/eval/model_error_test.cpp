// Model evaluation (Sec. V-A): signed distances with known answers, statistics, merging, bad input.
#include "gridnbv/eval/model_error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "gridnbv/core/error.hpp"
#include "gridnbv/render/error_images.hpp"
#include "gridnbv/render/top_view.hpp"
#include "gridnbv/world/load.hpp"

namespace gridnbv {
namespace {

World box_world() {
  World w;
  w.name = "box";
  w.mesh.add_aabb({-1, -1, -1}, {1, 1, 1});
  return w;
}

TEST(SurfaceDistance, KnownSignedDistancesOfABox) {
  const World w = box_world();
  const SurfaceDistance sd(w.mesh);
  struct Case {
    Vec3f p;
    double d;
  };
  const double s2 = std::sqrt(2.0), s3 = std::sqrt(3.0);
  for (const Case& c :
       {Case{{2, 0, 0}, 1.0}, Case{{0, 0, 1.3f}, 0.3}, Case{{0, -1.25f, 0.2f}, 0.25},
        Case{{0.5f, 0, 0}, -0.5}, Case{{0, 0, 0}, -1.0}, Case{{0.9f, 0.9f, 0}, -0.1},
        Case{{0.2f, -0.3f, -0.95f}, -0.05},
        Case{{2, 2, 0}, s2},  // beyond an edge: both faces agree it is outside
        Case{{2, 2, 2}, s3},  // beyond a corner
        Case{{1, 0.3f, 0.1f}, 0.0}})
    EXPECT_NEAR(sd.signed_distance(c.p), c.d, 1e-5) << c.p.transpose();
  // The batch gives the same as one by one.
  const std::vector<Vec3f> pts = {{2, 0, 0}, {0.5f, 0, 0}, {2, 2, 2}};
  const auto d = sd.signed_distances(pts, 2);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_NEAR(d[0], 1.0, 1e-5);
  EXPECT_NEAR(d[1], -0.5, 1e-5);
  EXPECT_NEAR(d[2], s3, 1e-5);
}

TEST(SurfaceDistance, DegenerateTrianglesGiveFiniteDistances) {
  // Real meshes hold triangles of zero area (three points on a line, or all three equal): the
  // distance to them is the distance to their edges, never NaN (it was, for the small house).
  TriangleMesh m;
  m.add_triangle({0, 0, 0}, {1, 0, 0}, {2, 0, 0});  // a line
  m.add_triangle({5, 5, 5}, {5, 5, 5}, {5, 5, 5});  // a point
  const SurfaceDistance sd(m);
  for (const Vec3f& p : {Vec3f(1, 1, 0), Vec3f(0.5f, 0, 0.5f), Vec3f(5, 5, 6), Vec3f(1, 0, 0)}) {
    const double d = sd.signed_distance(p);
    EXPECT_TRUE(std::isfinite(d)) << p.transpose();
  }
  EXPECT_NEAR(std::abs(sd.signed_distance({1, 1, 0})), 1.0, 1e-5);
  EXPECT_NEAR(std::abs(sd.signed_distance({5, 5, 6})), 1.0, 1e-5);
}

TEST(SurfaceDistance, InsideARoomIsPositive) {
  // A room is the inside of walls: its walls' faces point into it, so points in the room are in
  // front.
  const World lab = load_world("builtin:lab");
  const SurfaceDistance sd(lab.mesh);
  EXPECT_GT(sd.signed_distance(Vec3f(2.0f, 4.0f, 1.0f)), 0.5);
}

TEST(ModelError, StatisticsUseTheCorrectedSigma) {
  // mu = 1, delta^2 = 3, sigma = sqrt(delta^2 - mu^2) = sqrt(2) (the paper's delta^2 - mu agrees
  // only because mu = 1 here; with mu = 2 the two differ, checked below).
  ErrorStats s = error_stats({-1.0f, 1.0f, 1.0f, 3.0f}, 0.05);
  EXPECT_NEAR(s.mean_m, 1.0, 1e-9);
  EXPECT_NEAR(s.rms_m, std::sqrt(3.0), 1e-6);
  EXPECT_NEAR(s.std_m, std::sqrt(2.0), 1e-6);
  s = error_stats({1.0f, 3.0f}, 0.05);
  EXPECT_NEAR(s.std_m, 1.0, 1e-6);  // sqrt(5 - 4); the paper's formula would give sqrt(5 - 2)
  s = error_stats({0.01f, -0.02f, 0.2f, 0.04f, -0.3f}, 0.05);
  EXPECT_NEAR(s.median_m, 0.01, 1e-7);
  EXPECT_NEAR(s.within_share, 0.6, 1e-9);
  EXPECT_NEAR(s.max_abs_m, 0.3, 1e-6);
  EXPECT_EQ(error_stats({}, 0.05).points, 0u);
  EXPECT_THROW(error_stats({0.01f, std::nanf("")}, 0.05), Error);
}

// Beyond kExactValues the median and p95 come from 0.05 mm bins: within 0.05 mm of the exact
// figures, the rest exact, values beyond the bins (+-2 m) included.
TEST(ModelError, ManyDistancesKeepTheirStatistics) {
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0.004f, 0.02f);
  std::vector<float> d(ErrorAccumulator::kExactValues * 2 + 12345);
  for (auto& v : d) v = noise(rng);
  for (std::size_t i = 0; i < 3000; ++i)
    d[i * (d.size() / 3000)] = (i % 2 ? 1.0f : -1.0f) * (2.5f + 0.01f * i);
  ErrorAccumulator a(0.05);
  for (const float v : d) a.add(v);
  const ErrorStats got = a.stats();
  // The exact figures, computed here directly.
  std::vector<float> sd = d, absd(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) absd[i] = std::abs(d[i]);
  std::sort(sd.begin(), sd.end());
  std::sort(absd.begin(), absd.end());
  double sum = 0;
  for (const float v : d) sum += v;
  EXPECT_EQ(got.points, d.size());
  EXPECT_NEAR(got.mean_m, sum / d.size(), 1e-9);
  EXPECT_NEAR(got.median_m, sd[d.size() / 2], 5e-5);
  EXPECT_NEAR(got.p95_m, absd[static_cast<std::size_t>(0.95 * d.size())], 5e-5);
  EXPECT_FLOAT_EQ(got.max_abs_m, absd.back());
  // A share beyond the bins moves the p95 into the exact values beyond.
  ErrorAccumulator far(0.05);
  for (std::size_t i = 0; i < ErrorAccumulator::kExactValues + 10; ++i)
    far.add(i % 10 == 0 ? 3.0f + 1e-6f * i : 0.001f);
  EXPECT_GT(far.stats().p95_m, 3.0);
  EXPECT_NEAR(far.stats().median_m, 0.001, 5e-5);
}

// A model evaluated a slab at a time gives the figures of the whole.
TEST(ModelError, SlabsGiveTheWholeModelsFigures) {
  World w = box_world();
  w.rooms.push_back({"east", RegionType::kRoom, {{0.5, -2}, {3, -2}, {3, 2}, {0.5, 2}}});
  PointCloud raw;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-0.9f, 0.9f), off(-0.01f, 0.03f);
  for (int i = 0; i < 20000; ++i) {
    raw.points.emplace_back(1.0f + off(rng), u(rng), u(rng));   // +x face
    raw.points.emplace_back(u(rng), -1.0f - off(rng), u(rng));  // -y face
  }
  const SurfaceDistance sd(w.mesh);
  const EvalSettings s;
  const PointCloud merged = merge_model({raw}, s.merge_resolution_m);
  const ModelErrorResult whole = evaluate_model(merged, w, sd, s);
  ModelEvaluator ev(w, sd, s);
  std::size_t slabs = 0, points = 0;
  merge_model_slabs(visit_each({raw}), s.merge_resolution_m, [&](const PointCloud& slab) {
    ev.add(slab.points);
    ++slabs, points += slab.size();
  });
  EXPECT_EQ(points, merged.size());
  const ModelErrorResult parts = ev.finish();
  EXPECT_EQ(parts.all.points, whole.all.points);
  EXPECT_NEAR(parts.all.mean_m, whole.all.mean_m, 1e-9);
  EXPECT_NEAR(parts.all.median_m, whole.all.median_m, 1e-9);
  EXPECT_NEAR(parts.all.p95_m, whole.all.p95_m, 1e-9);
  ASSERT_EQ(parts.regions.size(), whole.regions.size());
  EXPECT_EQ(parts.regions[0].stats.points, whole.regions[0].stats.points);
  EXPECT_TRUE(parts.distances.empty());
  EXPECT_THROW(ModelEvaluator(w, sd, s).finish(), Error);  // nothing added: no model
}

// Points on the +x face of the box, shifted along x by `shift`.
PointCloud face_points(float shift) {
  PointCloud c;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j)
      c.points.emplace_back(1.0f + shift, -0.8f + 0.055f * i, -0.8f + 0.055f * j);
  return c;
}

TEST(ModelError, AShiftedModelMovesMuByTheShift) {
  const World w = box_world();
  const SurfaceDistance sd(w.mesh);
  const EvalSettings s;
  for (float shift : {0.0f, 0.03f, 0.09f, -0.05f}) {
    const ModelErrorResult r = evaluate_model(face_points(shift), w, sd, s);
    EXPECT_NEAR(r.all.mean_m, shift, 1e-5) << shift;
    EXPECT_NEAR(r.all.std_m, 0.0, 1e-3) << shift;
    EXPECT_EQ(r.all.points, 900u);
  }
}

TEST(ModelError, MergedSetHasThePromisedResolution) {
  // 200,000 noisy returns on a 2 m x 2 m patch of floor, plus no-returns that must not count.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 2.0f);
  PointCloud a, b;
  for (int i = 0; i < 100000; ++i) a.points.emplace_back(u(rng), u(rng), 0.005f);
  for (int i = 0; i < 100000; ++i) b.points.emplace_back(u(rng), u(rng), 0.005f);
  b.returned.assign(b.size(), 1);
  for (int i = 0; i < 1000; ++i) {
    b.points.emplace_back(50.0f, 50.0f, 50.0f);
    b.returned.push_back(0);
  }
  const double res = 0.02;
  const PointCloud m = merge_model({a, b}, res);
  EXPECT_EQ(m.size(), 100u * 100u);  // every 2 cm cube of the patch, once
  std::set<std::tuple<int, int, int>> cubes;
  for (const auto& p : m.points) {
    EXPECT_LT(p.x(), 2.0f);
    cubes.insert({static_cast<int>(std::floor(p.x() / res)),
                  static_cast<int>(std::floor(p.y() / res)),
                  static_cast<int>(std::floor(p.z() / res))});
  }
  EXPECT_EQ(cubes.size(), m.size());  // one point per cube
  // The order of the images does not matter.
  const PointCloud m2 = merge_model({b, a}, res);
  ASSERT_EQ(m2.size(), m.size());
  for (std::size_t i = 0; i < m.size(); ++i) EXPECT_LT((m.points[i] - m2.points[i]).norm(), 1e-5f);
  EXPECT_THROW(merge_model({a}, 0.0), Error);
}

TEST(ModelError, EachMergedPointKnowsTheFirstImageThatSawIt) {
  // Cloud 0 and cloud 2 see x in [0, 1); cloud 1 alone sees [1, 2); cloud 2 alone [2, 3). An
  // empty cloud between them keeps the numbering.
  PointCloud c0, c1, c2, empty;
  for (int i = 0; i < 100; ++i) {
    const float y = 0.013f * i;
    c0.points.emplace_back(0.5f, y, 1.0f);
    c1.points.emplace_back(1.5f, y, 1.0f);
    c2.points.emplace_back(0.5f, y, 1.0f);
    c2.points.emplace_back(2.5f, y, 1.0f);
  }
  std::size_t n = 0;
  merge_model_slabs(visit_each({c0, empty, c1, c2}), 0.02,
                    [&](const PointCloud& slab, std::span<const std::uint32_t> first) {
                      ASSERT_EQ(first.size(), slab.size());
                      for (std::size_t i = 0; i < slab.size(); ++i) {
                        const float x = slab.points[i].x();
                        EXPECT_EQ(first[i], x < 1.0f ? 0u : x < 2.0f ? 2u : 3u) << x;
                      }
                      n += slab.size();
                    });
  EXPECT_EQ(n, 3u * 65u);  // 100 points 1.3 cm apart: 65 cubes of 2 cm in each column
}

TEST(ModelError, LargeModelsMergeSlabBySlab) {
  // 2.4 M points: more than one slab of the merge; every 2 cm cube once, in key order.
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> ux(-3.0f, 3.0f), uy(0.0f, 2.0f);
  PointCloud c;
  for (int i = 0; i < 2'400'000; ++i) c.points.emplace_back(ux(rng), uy(rng), 1.001f);
  const PointCloud m = merge_model({c}, 0.02);
  EXPECT_EQ(m.size(), 300u * 100u);
  for (std::size_t i = 1; i < m.size(); ++i) {
    const bool ordered =
        std::floor(m.points[i - 1].x() / 0.02f) < std::floor(m.points[i].x() / 0.02f) ||
        (std::floor(m.points[i - 1].x() / 0.02f) == std::floor(m.points[i].x() / 0.02f) &&
         m.points[i - 1].y() < m.points[i].y());
    ASSERT_TRUE(ordered) << i;
  }
}

TEST(ModelError, PerRegionFigures) {
  World w = box_world();
  w.rooms.push_back({"east", RegionType::kRoom, {{0.5, -2}, {3, -2}, {3, 2}, {0.5, 2}}});
  PointCloud c = face_points(0.02f);
  c.points.emplace_back(-1.1f, 0.0f, 0.0f);  // west of the box: outside every room
  const SurfaceDistance sd(w.mesh);
  const ModelErrorResult r = evaluate_model(c, w, sd, {});
  ASSERT_EQ(r.regions.size(), 2u);
  EXPECT_EQ(r.regions[0].name, "east");
  EXPECT_EQ(r.regions[0].stats.points, 900u);
  EXPECT_NEAR(r.regions[0].stats.mean_m, 0.02, 1e-5);
  EXPECT_EQ(r.regions[1].name, "outside rooms");
  EXPECT_NEAR(r.regions[1].stats.mean_m, 0.1, 1e-5);
}

TEST(ModelError, BadInputsGiveClearErrors) {
  const World w = box_world();
  const SurfaceDistance sd(w.mesh);
  auto message = [&](const PointCloud& c) {
    try {
      evaluate_model(c, w, sd, {}, "m.ply");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(PointCloud{}).find("m.ply: the model has no points"), std::string::npos);
  PointCloud mm = face_points(0.0f);
  for (auto& p : mm.points) p *= 1000.0f;  // millimetres against a world in metres
  EXPECT_NE(message(mm).find("mismatched units"), std::string::npos) << message(mm);
  PointCloud nan = face_points(0.0f);
  nan.points[3].x() = std::nanf("");
  EXPECT_NE(message(nan).find("m.ply"), std::string::npos);
  EXPECT_THROW(SurfaceDistance(TriangleMesh{}), Error);
  EvalSettings bad;
  bad.merge_resolution_m = 0;
  EXPECT_THROW(bad.validate(), Error);
}

TEST(ModelError, ImagesHaveContent) {
  const World w = box_world();
  const SurfaceDistance sd(w.mesh);
  const PointCloud c = face_points(0.03f);
  const EvalSettings s;
  const ModelErrorResult r = evaluate_model(c, w, sd, s);
  const ImageRgb h = render_error_histogram(r.distances, r.all, s);
  EXPECT_GT(h.width, s.histogram_bins);
  const ImageRgb t = render_error_top_view(c, r.distances, w, s);
  EXPECT_GT(t.width, 40);
  // The face's column is drawn in red (the points are 3 cm in front of the surface).
  int x = 0, y = 0;
  TopView tv(w.bounds(), s.top_view_m_per_px, 0.5);
  ASSERT_TRUE(tv.to_px({1.03, 0.0}, x, y));
  const int caption = t.height - tv.img.height - 44;  // the text band above, the scale below
  ASSERT_GT(caption, 0);
  const Rgb px = t.get(x, caption + y);
  EXPECT_EQ(px[0], 255);
  EXPECT_LT(px[1], 200);
}

}  // namespace
}  // namespace gridnbv
