// Registration (Sec. I): ICP on simulated and real pairs, silhouettes, failure detection, the
// pose graph's loop closing.
#include <gtest/gtest.h>

#include <fstream>

#include "../../bench/icp_pair.hpp"
#include "gridnbv/core/compact_cloud.hpp"
#include "gridnbv/core/error.hpp"
#include "gridnbv/io/cloud_io.hpp"
#include "gridnbv/registration/localizer.hpp"
#include "test_util.hpp"

namespace gridnbv {
namespace {

TEST(Icp, RecoversKnownTransformsOfSimulatedPairs) {
  for (const IcpAssociation association :
       {IcpAssociation::kProjective, IcpAssociation::kNearest, IcpAssociation::kRefineProjective})
    for (auto [dist, yaw] : {std::pair{0.3, 10.0}, std::pair{0.5, -5.0}, std::pair{0.1, 20.0}}) {
      const bench::IcpPair p = bench::make_lab_pair(dist, yaw);
      IcpSettings s;
      s.association = association;
      const ScanFeatures src(p.source, s), dst(p.target, s);
      ASSERT_TRUE(dst.projective());  // a simulated RoSi image: its geometry is recovered
      const IcpResult r = register_scans(src, dst, Iso3::Identity(), s);
      ASSERT_TRUE(r.accepted) << to_string(association) << ", " << dist << " m, " << yaw
                              << " deg: " << r.failure;
      const auto [t, a] = bench::pose_error(r.T_target_source, p.T_target_source);
      EXPECT_LT(t, 0.005) << to_string(association) << ", " << dist << " m, " << yaw << " deg";
      EXPECT_LT(a, 0.1) << to_string(association) << ", " << dist << " m, " << yaw << " deg";
      EXPECT_GT(r.overlap, 0.5);
      EXPECT_GT(r.information.trace(), 0.0);
    }
}

TEST(Icp, ACoarserSampleWhileFarKeepsTheAccuracyAndTheFinalFigures) {
  // The coarse phase on every 4th sample point, the fine one on all of them: the same pose as the
  // whole sample throughout, and the overlap and inliers counted over the whole sample.
  const bench::IcpPair p = bench::make_lab_pair(0.3, 10.0);
  IcpSettings all, coarse;
  all.coarse_sample_stride = 1;
  coarse.coarse_sample_stride = 4;
  const ScanFeatures src(p.source, all), dst(p.target, all);
  const IcpResult a = register_scans(src, dst, Iso3::Identity(), all),
                  c = register_scans(src, dst, Iso3::Identity(), coarse);
  ASSERT_TRUE(a.accepted) << a.failure;
  ASSERT_TRUE(c.accepted) << c.failure;
  const auto [t, r] = bench::pose_error(c.T_target_source, a.T_target_source);
  EXPECT_LT(t, 0.0005);
  EXPECT_LT(r, 0.01);
  EXPECT_NEAR(c.overlap, a.overlap, 0.01);
  EXPECT_NEAR(static_cast<double>(c.inliers), static_cast<double>(a.inliers),
              0.01 * static_cast<double>(a.inliers));
  EXPECT_GT(c.overlap, 0.5);
}

TEST(Icp, ProjectiveLookupFindsThePixelsPoint) {
  const bench::IcpPair p = bench::make_lab_pair(0.3, 10.0);
  const IcpSettings s;
  const ScanFeatures f(p.target, s, ScanFeatures::Role::kTarget);
  ASSERT_TRUE(f.projective());
  // Every return projects onto its own pixel, whose thinned point lies within a cube's diagonal.
  std::size_t found = 0, returns = 0;
  for (std::size_t i = 0; i < p.target.size(); i += 7) {
    if (!p.target.is_return(i)) continue;
    ++returns;
    float d2 = 0;
    const int k = f.projected(p.target.points[i], 1.0f, &d2);
    if (k < 0) continue;
    ++found;
    EXPECT_LE(std::sqrt(d2), 0.18f);
    EXPECT_NEAR((f.points()[static_cast<std::size_t>(k)] - p.target.points[i]).norm(),
                std::sqrt(d2), 1e-5);
  }
  EXPECT_EQ(found, returns);
  EXPECT_EQ(f.projected(Vec3f(-3.0f, 0.0f, 0.0f), 1.0f), -1);  // behind the scanner: no pixel
  // An image whose line numbers do not follow the RoSi geometry: the k-d tree is used instead.
  PointCloud shuffled = p.target;
  for (auto& l : shuffled.line) l = static_cast<std::uint16_t>((l * 7) % 180);
  const ScanFeatures g(shuffled, s, ScanFeatures::Role::kTarget);
  EXPECT_FALSE(g.projective());
  const ScanFeatures src(p.source, s, ScanFeatures::Role::kSource);
  EXPECT_TRUE(register_scans(src, g, Iso3::Identity(), s).accepted);
}

TEST(Icp, SilhouettesOfAConstructedDepthImage) {
  // 20 lines x 20 beams: background at 5 m, a square of lines/beams 5..9 at 2 m in front, and
  // beams 15..19 of line 0 without return.
  PointCloud c;
  for (int l = 0; l < 20; ++l)
    for (int b = 0; b < 20; ++b) {
      const bool front = l >= 5 && l <= 9 && b >= 5 && b <= 9;
      const bool none = l == 0 && b >= 15;
      const float r = front ? 2.0f : 5.0f;
      c.points.emplace_back(r, 0.05f * b, 0.05f * l);
      c.line.push_back(static_cast<std::uint16_t>(l));
      c.beam.push_back(static_cast<std::uint16_t>(b));
      c.range_m.push_back(none ? 8.0f : r);
      c.returned.push_back(none ? 0 : 1);
    }
  std::set<std::pair<int, int>> got;
  for (std::size_t i : find_silhouettes(c, 0.3)) got.insert({c.line[i], c.beam[i]});
  std::set<std::pair<int, int>> want;
  for (int k = 5; k <= 9; ++k)
    want.insert({5, k}), want.insert({9, k}), want.insert({k, 5}), want.insert({k, 9});
  // The returns beside the no-returns are edges too (line 0, beam 14; line 1, beams 15..19).
  want.insert({0, 14});
  for (int b = 15; b < 20; ++b) want.insert({1, b});
  EXPECT_EQ(got, want);
  // Without the image structure there are none.
  PointCloud bare;
  bare.points = c.points;
  EXPECT_TRUE(find_silhouettes(bare, 0.3).empty());
}

TEST(Icp, ThinningGrowsItsTableAndMapsEveryPoint) {
  // 20,000 points in 10,000 distinct cubes (two per cube, far apart in the input): the table
  // starts at a quarter of the points and must grow twice.
  std::vector<Vec3f> pts;
  for (int pass = 0; pass < 2; ++pass)
    for (int i = 0; i < 10000; ++i)
      pts.emplace_back(0.1f * (i % 100) + 0.01f + 0.05f * pass, 0.1f * (i / 100) + 0.05f, -0.05f);
  std::vector<Vec3f> centroids;
  std::vector<std::uint32_t> cube_of;
  const auto kept = thin_to_resolution(pts, 0.1, &centroids, &cube_of);
  ASSERT_EQ(kept.size(), 10000u);
  ASSERT_EQ(cube_of.size(), pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    ASSERT_LT(cube_of[i], kept.size());
    EXPECT_EQ(cube_of[i], cube_of[i % 10000]);  // both points of a cube
    EXPECT_LT((centroids[cube_of[i]] - pts[i]).norm(), 0.03f);
  }
  EXPECT_NEAR(centroids[0].x(), 0.035f, 1e-5);  // the mean of 0.01 and 0.06
}

TEST(Icp, ThinningGivesOnePointPerCube) {
  std::vector<Vec3f> pts;
  for (int i = 0; i < 1000; ++i)
    pts.emplace_back(0.001f * i, 0.0f, 0.0f);  // 1 m of points 1 mm apart
  std::vector<Vec3f> centroids;
  const auto kept = thin_to_resolution(pts, 0.1, &centroids);
  EXPECT_EQ(kept.size(), 10u);
  ASSERT_EQ(centroids.size(), 10u);
  EXPECT_NEAR(centroids[3].x(), 0.3495, 1e-4);
}

TEST(Icp, NonOverlappingPairIsRefused) {
  // Room A's west end against the far end of the corridor: nothing in common.
  const World w = load_world("builtin:lab");
  const RayCaster rc(w.mesh);
  const RosiScanner sc;
  const auto a = sc.scan(rc, sc.sensor_pose({1.5, 4.0, 0.0}), 1).cloud;
  const auto b = sc.scan(rc, sc.sensor_pose({18.0, 1.0, 0.0}), 2).cloud;
  const IcpSettings s;
  const ScanFeatures fa(a, s), fb(b, s);
  const IcpResult r = register_scans(fa, fb, Iso3::Identity(), s);
  EXPECT_FALSE(r.accepted);
  EXPECT_FALSE(r.failure.empty());
}

TEST(Icp, FeaturelessCorridorKeepsTheGuessAlongIt) {
  // A 40 m corridor, 2 m wide, 2.5 m high: nothing fixes the motion along x.
  World w;
  w.mesh.add_aabb({-20, -1.2, -0.1}, {20, 1.2, 0.0});  // floor
  w.mesh.add_aabb({-20, -1.2, 2.5}, {20, 1.2, 2.6});   // ceiling
  w.mesh.add_aabb({-20, -1.2, 0.0}, {20, -1.0, 2.5});  // walls
  w.mesh.add_aabb({-20, 1.0, 0.0}, {20, 1.2, 2.5});
  const RayCaster rc(w.mesh);
  const RosiScanner sc;
  const Iso3 Ta = sc.sensor_pose({0, 0, 0}), Tb = sc.sensor_pose({0.3, 0.05, 0.02});
  const auto a = sc.scan(rc, Ta, 1).cloud, b = sc.scan(rc, Tb, 2).cloud;
  IcpSettings s;
  const ScanFeatures fa(a, s), fb(b, s);
  Iso3 guess = Iso3::Identity();
  guess.translation().x() = 0.2;  // odometry says 0.2 m, the truth is 0.3 m
  const IcpResult r = register_scans(fb, fa, guess, s);
  EXPECT_GE(r.weak_directions, 1);
  EXPECT_NEAR(r.T_target_source.translation().x(), 0.2, 0.01);   // along the corridor: the guess
  EXPECT_NEAR(r.T_target_source.translation().y(), 0.05, 0.01);  // across it: the data
  EXPECT_LT(r.information(0, 0), 1e-4 * r.information(1, 1)) << r.information;
}

TEST(Icp, TheTwoFacesOfAThinWallAreNotMatched) {
  // Two corridor images facing each other 8 m apart: the eastern one sees room C's west wall
  // through door C, the western one room B's east wall through door B, the two faces of one
  // 15 cm wall (x = 12.925 and 13.075). Matched, they pulled the pair 14.8 cm apart along the
  // corridor, with a constraint (0.32) that looked sound.
  const World w = load_world("builtin:lab");
  const RayCaster rc(w.mesh);
  const RosiScanner sc;
  const Iso3 Ta = sc.sensor_pose({9.26, 1.02, 0.0}),
             Tb = sc.sensor_pose({17.32, 1.29, deg2rad(179.0)});
  const IcpSettings s;
  const ScanFeatures fa(sc.scan(rc, Ta, 7).cloud, s), fb(sc.scan(rc, Tb, 8).cloud, s);
  const Iso3 truth = Ta.inverse() * Tb;
  const IcpResult r = register_scans(fb, fa, truth, s);
  ASSERT_TRUE(r.accepted) << r.failure;
  EXPECT_LT((Ta * r.T_target_source).translation().x() - Tb.translation().x(), 0.01);
  EXPECT_GT((Ta * r.T_target_source).translation().x() - Tb.translation().x(), -0.01);
  EXPECT_GE(r.weak_directions, 1);  // nothing else fixes the pair along the corridor
  IcpSettings off = s;
  off.back_face_margin = 1.0;  // a view at most 90 deg behind a plane: no test
  const IcpResult wrong = register_scans(fb, fa, truth, off);
  EXPECT_LT((Ta * wrong.T_target_source).translation().x() - Tb.translation().x(), -0.1);
}

TEST(Icp, RealPairWithReferenceTransform) {
  GRIDNBV_REQUIRE_DATA(src_path, "scans/small-gicp-pair/source.ply");
  GRIDNBV_REQUIRE_DATA(dst_path, "scans/small-gicp-pair/target.ply");
  GRIDNBV_REQUIRE_DATA(ref_path, "scans/small-gicp-pair/T_target_source.txt");
  std::ifstream in(ref_path);
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) in >> M(r, c);
  ASSERT_TRUE(in) << ref_path;
  const IcpSettings s;
  const ScanFeatures src(read_cloud(src_path).cloud, s, ScanFeatures::Role::kSource);
  const ScanFeatures dst(read_cloud(dst_path).cloud, s, ScanFeatures::Role::kTarget);
  const IcpResult r = register_scans(src, dst, Iso3::Identity(), s);
  ASSERT_TRUE(r.accepted) << r.failure;
  const auto [t, a] = bench::pose_error(r.T_target_source, Iso3(M));
  EXPECT_LT(t, 0.02);
  EXPECT_LT(a, 0.2);
}

TEST(PoseGraph, RingClosureCutsTheEndToStartError) {
  // A FastRoomScan ring of 4 images at one spot, 90 deg apart; odometry overturns each turn by
  // 2 deg and slips 2 cm. The closing edge (last image to the first, by registration) is exact.
  PoseGraph g;
  const Pose2 truth[4] = {
      {0, 0, 0}, {0, 0, deg2rad(90)}, {0, 0, deg2rad(180)}, {0, 0, deg2rad(-90)}};
  Pose2 odo = truth[0];
  g.add_node(odo);
  for (int k = 1; k < 4; ++k) {
    const Pose2 inc{0.02, 0.0, deg2rad(92)};
    odo = compose(odo, inc);
    g.add_node(odo);
    g.add_edge({k - 1, k, inc, Eigen::Vector3d(100, 100, 1 / std::pow(deg2rad(3), 2)).asDiagonal(),
                false});
  }
  const auto err = [&](int k) {
    return std::abs(wrap_angle(g.node(k).yaw - truth[k].yaw)) +
           std::hypot(g.node(k).x - truth[k].x, g.node(k).y - truth[k].y);
  };
  const double before = err(3);
  g.add_edge(
      {3, 0, relative_pose(truth[3], truth[0]), Eigen::Vector3d(1e4, 1e4, 1e5).asDiagonal(), true});
  const PoseGraphResult r = g.optimize();
  EXPECT_TRUE(r.converged);
  EXPECT_LT(err(3), 0.1 * before);
  EXPECT_NEAR(g.node(0).x, 0.0, 1e-12);  // the first node holds the map frame
}

TEST(Localizer, RingOfSimulatedImagesIsClosed) {
  // The ring at the lab's start with odometry 3 deg off per turn: registered, the poses come back.
  const World w = load_world("builtin:lab");
  const RayCaster rc(w.mesh);
  const RosiScanner sc;
  ScanLocalizer loc(LocalizerSettings{}, sc.settings().T_base_sensor());
  const Pose2 start = *w.start;
  double worst_odo = 0.0;
  LocalizeResult last;
  std::string details;
  for (int k = 0; k < 4; ++k) {
    const Pose2 truth{start.x, start.y, wrap_angle(start.yaw + deg2rad(90.0 * k))};
    const Pose2 odo{start.x, start.y, wrap_angle(start.yaw + deg2rad(93.0 * k))};
    worst_odo = std::max(worst_odo, std::abs(wrap_angle(odo.yaw - truth.yaw)));
    last = loc.add(sc.scan(rc, sc.sensor_pose(truth), 10 + k).cloud, odo);
    details += last.detail + "\n";
  }
  EXPECT_GE(loc.stats().accepted, 3) << details;
  EXPECT_GT(loc.stats().loop_edges, 0);  // the ring's closing pair
  for (int k = 0; k < 4; ++k) {
    const Pose2 truth{start.x, start.y, wrap_angle(start.yaw + deg2rad(90.0 * k))};
    EXPECT_LT(std::abs(wrap_angle(loc.poses()[k].yaw - truth.yaw)), deg2rad(0.2)) << k;
    EXPECT_LT(std::hypot(loc.poses()[k].x - truth.x, loc.poses()[k].y - truth.y), 0.01) << k;
  }
  EXPECT_GT(worst_odo, deg2rad(8));
}

// With an image source, a few images keep their features and the others are rebuilt when they
// serve as references again: the poses are those of a localizer that keeps them all, within the
// stored returns' quantisation.
TEST(Localizer, FeaturesDroppedFromTheCacheComeBackFromTheImageSource) {
  const World w = load_world("builtin:lab");
  const RayCaster rc(w.mesh);
  const RosiScanner sc;
  LocalizerSettings small;
  small.cached_images = 4;
  ScanLocalizer all(LocalizerSettings{}, sc.settings().T_base_sensor());
  ScanLocalizer few(small, sc.settings().T_base_sensor());
  std::vector<CompactCloud> stored;
  few.set_image_source([&](std::size_t i) {
    DepthImage img;
    img.lines = stored.at(i).image_lines();
    img.beams = stored.at(i).image_beams();
    img.cloud = stored.at(i).decode();
    return img;
  });
  // Along the corridor and back: the way back registers against images long out of the cache.
  std::vector<Pose2> way;
  for (int k = 0; k < 8; ++k) way.push_back({2.0 + 1.0 * k, 1.2, 0.0});
  for (int k = 7; k >= 0; --k) way.push_back({2.3 + 1.0 * k, 1.3, 3.1});
  for (std::size_t k = 0; k < way.size(); ++k) {
    const PointCloud img = sc.scan(rc, sc.sensor_pose(way[k]), 40 + k).cloud;
    all.add(img, way[k]);
    few.add(img, way[k]);
    stored.emplace_back(img);
  }
  EXPECT_GT(few.stats().feature_rebuilds, 0);
  EXPECT_EQ(all.stats().feature_rebuilds, 0);
  EXPECT_EQ(few.stats().accepted, all.stats().accepted);
  for (std::size_t k = 0; k < way.size(); ++k) {
    EXPECT_LT(std::hypot(few.poses()[k].x - all.poses()[k].x, few.poses()[k].y - all.poses()[k].y),
              0.005)
        << k;
    EXPECT_LT(std::abs(wrap_angle(few.poses()[k].yaw - all.poses()[k].yaw)), deg2rad(0.1)) << k;
  }
  few.release_images();
  EXPECT_THROW(few.add(sc.scan(rc, sc.sensor_pose(way[0]), 1).cloud, way[0]), Error);
}

TEST(Localizer, AHeadingBeyondTheBasinIsFoundFromTurnedGuesses) {
  // The lab's start ring, then an image a metre on after a half turn that odometry gets 28 deg
  // wrong (within its 3-sigma gate for such a turn, beyond ICP's rotational basin).
  const World w = load_world("builtin:lab");
  const RayCaster rc(w.mesh);
  const RosiScanner sc;
  for (const double retry_deg : {0.0, 10.0}) {
    LocalizerSettings ls;
    ls.yaw_retry_deg = retry_deg;
    ScanLocalizer loc(ls, sc.settings().T_base_sensor());
    const Pose2 s0 = *w.start;
    for (int k = 0; k < 4; ++k) {
      const Pose2 p{s0.x, s0.y, wrap_angle(s0.yaw + deg2rad(90.0 * k))};
      loc.add(sc.scan(rc, sc.sensor_pose(p), 20 + k).cloud, p);
    }
    const Pose2 truth{s0.x + 1.0, s0.y, wrap_angle(s0.yaw + deg2rad(90.0))};
    const Pose2 odo{truth.x, truth.y, wrap_angle(truth.yaw + deg2rad(28.0))};
    const LocalizeResult r = loc.add(sc.scan(rc, sc.sensor_pose(truth), 30).cloud, odo);
    const double err_deg = rad2deg(std::abs(wrap_angle(r.pose.yaw - truth.yaw)));
    if (retry_deg == 0.0) {
      EXPECT_EQ(r.registrations, 0) << r.detail;  // beyond the basin: odometry only
      EXPECT_GT(err_deg, 20.0);
    } else {
      EXPECT_GE(r.registrations, 1) << r.detail;
      EXPECT_LT(err_deg, 0.3) << r.detail;
      EXPECT_LT(std::hypot(r.pose.x - truth.x, r.pose.y - truth.y), 0.02) << r.detail;
      EXPECT_NE(r.detail.find("guess turned"), std::string::npos);
    }
  }
}

TEST(Localizer, RegistrationsVoteOnTheNewImagesPose) {
  const Pose2 pred{5.0, 1.0, 0.0};
  const double kSm = 0.05, kSr = deg2rad(2.0);  // the prediction's uncertainty
  auto kept = [](const VoteOutcome& o) {
    std::string s;
    for (bool k : o.kept) s += k ? '1' : '0';
    return s;
  };
  // Two well-registered references agree, a third 20 cm off is outvoted.
  VoteOutcome o = vote_registrations({{{5.01, 1.0, 0.0}}, {{5.02, 1.0, 0.0}}, {{5.2, 1.0, 0.0}}},
                                     pred, false, kSm, kSr);
  EXPECT_EQ(kept(o), "110");
  EXPECT_TRUE(o.refused_all.empty());
  // A tie between two lone ones: the one nearer the prediction.
  EXPECT_EQ(kept(vote_registrations({{{5.3, 1.0, 0.0}}, {{5.1, 1.0, 0.0}}}, pred, false, kSm, kSr)),
            "01");
  // ... in heading too, each in units of the prediction's uncertainty: 6.4 deg off loses to
  // 3.7 deg off though it is 14 mm nearer (seed 58 of the lab at 5 %).
  EXPECT_EQ(kept(vote_registrations({{{5.006, 1.0, deg2rad(6.4)}}, {{5.02, 1.0, deg2rad(3.7)}}},
                                    pred, false, kSm, kSr)),
            "01");
  EXPECT_THROW(vote_registrations({}, pred, false, 0.0, kSr), Error);
  // A reference on odometry alone, 20 cm off but within its drift (3 sigma 25 cm), agrees with a
  // well-registered one and is kept (its edge then corrects it).
  o = vote_registrations({{{5.0, 1.0, 0.0}}, {{5.2, 1.0, 0.0}, 0.25, 0.1}}, pred, false, kSm, kSr);
  EXPECT_EQ(kept(o), "11");
  // Beyond its drift it contradicts the lone well-registered one: neither can be told right, and
  // both are refused (odometry only for this image).
  o = vote_registrations({{{5.54, 1.0, 0.0}}, {{5.0, 1.0, 0.0}, 0.1, 0.1}}, pred, false, kSm, kSr);
  EXPECT_EQ(kept(o), "00");
  EXPECT_FALSE(o.refused_all.empty());
  // Two well-registered ones agreeing outvote it.
  EXPECT_EQ(
      kept(vote_registrations({{{5.54, 1.0, 0.0}}, {{5.55, 1.0, 0.0}}, {{5.0, 1.0, 0.0}, 0.1, 0.1}},
                              pred, false, kSm, kSr)),
      "110");
  // Only odometry-only references: they vote among themselves.
  EXPECT_EQ(kept(vote_registrations({{{5.0, 1.0, 0.0}, 0.01, 0.01},
                                     {{5.5, 1.0, 0.0}, 0.01, 0.01},
                                     {{5.51, 1.0, 0.0}, 0.01, 0.01}},
                                    pred, false, kSm, kSr)),
            "011");
  // From a turned guess one registration alone is not enough, two agreeing are.
  o = vote_registrations({{{5.0, 1.0, 0.2}}}, pred, true, kSm, kSr);
  EXPECT_EQ(kept(o), "0");
  EXPECT_FALSE(o.refused_all.empty());
  EXPECT_EQ(kept(vote_registrations({{{5.0, 1.0, 0.2}}, {{5.01, 1.0, 0.2}}}, pred, true, kSm, kSr)),
            "11");
  // Headings count too: 2 deg apart do not agree.
  EXPECT_EQ(kept(vote_registrations(
                {{{5.0, 1.0, 0.0}}, {{5.0, 1.0, deg2rad(2.0)}}, {{5.0, 1.0, deg2rad(0.5)}}}, pred,
                false, kSm, kSr)),
            "101");
  EXPECT_TRUE(vote_registrations({}, pred, true, kSm, kSr).kept.empty());
}

TEST(Icp, BadSettingsAreErrors) {
  IcpSettings s;
  s.min_correspondence_m = 2.0;
  EXPECT_THROW(s.validate(), Error);
  s = {};
  s.back_face_margin = -0.1;
  EXPECT_THROW(s.validate(), Error);
  s = {};
  s.back_face_below_m = 0.0;
  EXPECT_THROW(s.validate(), Error);
  s = {};
  s.coarse_sample_stride = 0;
  EXPECT_THROW(s.validate(), Error);
  s = {};
  s.normal_planarity = 0.0;
  EXPECT_THROW(s.validate(), Error);
  s.normal_planarity = std::nan("");
  EXPECT_THROW(s.validate(), Error);
  const bench::IcpPair p = bench::make_lab_pair(0.3, 10.0);
  const ScanFeatures src(p.source, {}, ScanFeatures::Role::kSource);
  Iso3 bad = Iso3::Identity();
  bad(0, 3) = std::nan("");
  EXPECT_THROW(register_scans(src, src, Iso3::Identity(), {}), Error);  // a source-only target
  const ScanFeatures dst(p.target, {});
  EXPECT_THROW(register_scans(src, dst, bad, {}), Error);
}

}  // namespace
}  // namespace gridnbv
