#include "gridnbv/exploration/explorer.hpp"

#include <gtest/gtest.h>

#include "gridnbv/config/config.hpp"
#include "gridnbv/core/error.hpp"
#include "gridnbv/eval/coverage.hpp"
#include "gridnbv/io/png.hpp"
#include "gridnbv/sim/simulated_robot.hpp"
#include "gridnbv/world/floorplan.hpp"
#include "gridnbv/world/load.hpp"
#include "gridnbv/world/world_spec.hpp"
#include "test_util.hpp"

namespace gridnbv {
namespace {

World two_rooms() { return build_world(parse_world_spec(test::kTwoRoomsYaml, "two_rooms.yaml")); }

struct Mission {
  World world;
  RayCaster rc;
  RosiScanner sc;
  Config c;
  explicit Mission(World w, Config cfg = {})
      : world(std::move(w)), rc(world.mesh), sc(cfg.scanner), c(cfg) {}
};

// Registration as the pose source, odometry 5 % of distance and 2 deg per metre (issue 6): the
// two rooms explored, the poses within centimetres, the rings closed.
TEST(Explorer, RegistrationKeepsThePosesOnNoisyOdometry) {
  Config c;
  c.explorer.pose_source = PoseSource::kRegistration;
  c.sim.odom_distance_sigma = 0.05;
  c.sim.odom_yaw_drift_deg_per_m = 2.0;
  follow_odometry(c.registration, c.sim);  // the localiser's model is the robot's
  Mission m(two_rooms(), c);
  SimulatedRobot robot(m.world, m.rc, m.sc, *m.world.start, m.c.sim);
  Explorer ex(robot, m.c.exploration());
  const ExplorationResult r = ex.run();
  EXPECT_TRUE(r.finished) << r.finish_reason;
  EXPECT_EQ(r.collisions, 0);
  ASSERT_EQ(r.final_poses.size(), r.truth.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < r.truth.size(); ++i)
    worst = std::max(
        worst, std::hypot(r.final_poses[i].x - r.truth[i].x, r.final_poses[i].y - r.truth[i].y));
  EXPECT_LT(worst, 0.05);
  EXPECT_GT(r.localization.loop_edges, 0);
  EXPECT_GT(r.localization.accepted, r.scans - 1);  // about one registration or more per image
}

// A view back (ExplorerSettings::look_back_drift_m): the image after each "localization" event is
// taken where the one before it was, turned around, and the poses along a bare corridor end up
// nearer the truth than without; with the setting at 0 there is none.
TEST(Explorer, LookBackImageIsTakenOnTheSpotTurnedAround) {
  std::vector<double> ate;  // with views back, without
  for (const double drift : {1e-6, 0.0}) {
    Config c;
    c.explorer.pose_source = PoseSource::kRegistration;
    c.explorer.look_back_drift_m =
        drift;  // 1e-6: after every image a registration did not fix whole
    c.sim.odom_distance_sigma = 0.05;
    c.sim.odom_yaw_drift_deg_per_m = 2.0;
    follow_odometry(c.registration, c.sim);
    // A bare corridor longer than twice the scanner's range: ahead, in its middle, only walls.
    Mission m(build_world(parse_world_spec(R"(gridnbv_world: 1
ceiling_height_m: 2.5
defaults: {wall_height_m: 2.5, wall_thickness_m: 0.15}
walls:
  - {points: [[0, 0], [18, 0], [18, 2], [0, 2]], closed: true}
start: {x: 1.5, y: 1.0, yaw_deg: 0}
)",
                                           "corridor.yaml")),
              c);
    SimulatedRobot robot(m.world, m.rc, m.sc, *m.world.start, m.c.sim);
    Explorer ex(robot, m.c.exploration());
    const ExplorationResult r = ex.run();
    EXPECT_TRUE(r.finished) << r.finish_reason;
    EXPECT_EQ(r.collisions, 0);
    int scans = 0, looks = 0;
    for (std::size_t e = 0; e < r.events.size(); ++e) {
      if (r.events[e].type == EventType::kScan) ++scans;
      if (r.events[e].type != EventType::kLocalization) continue;
      ++looks;
      ASSERT_GE(scans, 1);
      ASSERT_LT(static_cast<std::size_t>(scans), r.truth.size());
      const Pose2 a = r.truth[static_cast<std::size_t>(scans) - 1],
                  b = r.truth[static_cast<std::size_t>(scans)];
      EXPECT_LT(std::hypot(b.x - a.x, b.y - a.y), 1e-6) << r.events[e].detail;
      EXPECT_NEAR(std::abs(wrap_angle(b.yaw - a.yaw)), M_PI, deg2rad(15.0)) << r.events[e].detail;
    }
    double se = 0.0;
    for (std::size_t i = 0; i < r.truth.size(); ++i)
      se += std::pow(
          std::hypot(r.final_poses[i].x - r.truth[i].x, r.final_poses[i].y - r.truth[i].y), 2);
    ate.push_back(std::sqrt(se / static_cast<double>(r.truth.size())));
    if (drift > 0)
      EXPECT_GE(looks, 1);
    else
      EXPECT_EQ(looks, 0);
  }
  EXPECT_LT(ate[0], ate[1]);  // here 2.5 cm against 7.2 cm
}

TEST(Explorer, TwoRoomsEndToEnd) {
  Mission m(two_rooms());
  SimulatedRobot robot(m.world, m.rc, m.sc, *m.world.start, m.c.sim);
  CoverageReference cov(m.world, m.rc, *m.world.start);
  Explorer ex(robot, m.c.exploration());
  std::vector<std::string> modes;
  const ExplorationResult r = ex.run([&](const StepView& v) {
    if (modes.empty() || modes.back() != to_string(v.mode)) modes.push_back(to_string(v.mode));
  });
  EXPECT_TRUE(r.finished) << r.finish_reason;
  EXPECT_EQ(r.collisions, 0);
  ASSERT_GE(modes.size(), 5u);
  // Sec. IV, Fig. 5: the first scan, the ring, the room, a door, the next ring.
  EXPECT_EQ(modes[0], "MakeFirstScan");
  EXPECT_EQ(modes[1], "FastRoomScan");
  EXPECT_EQ(modes[2], "ExploreRoom");
  EXPECT_NE(std::find(modes.begin(), modes.end(), "FindNewRoom"), modes.end());
  EXPECT_EQ(r.modes.back().mode, "Finished");
  ASSERT_EQ(r.regions.size(), 2u);
  EXPECT_EQ(r.regions[0].type, RegionType::kRoom);
  EXPECT_EQ(r.regions[1].type, RegionType::kRoom);
  EXPECT_GT(r.regions[1].spot.x(), 4.0);  // the second ring is in the second room
  for (const auto& reg : r.regions) {     // 4 m x 4 m rooms less their walls
    EXPECT_GT(reg.area_m2, 10.0);
    EXPECT_LT(reg.area_m2, 16.5);
  }
  EXPECT_GE(cov.floor_coverage(ex.grid()), 0.9);
  EXPECT_EQ(r.scans, static_cast<int>(r.trajectory.size()));
  EXPECT_GT(r.mission_time_s, r.scans * m.c.scanner.scan_duration_s);  // scanning plus travel
  EXPECT_FALSE(r.leftovers.empty());                                   // every door is explained
}

TEST(Explorer, SameSeedSameMission) {
  Mission m(two_rooms());
  auto run = [&] {
    SimulatedRobot robot(m.world, m.rc, m.sc, *m.world.start, m.c.sim);
    Explorer ex(robot, m.c.exploration());
    return ex.run();
  };
  const ExplorationResult a = run(), b = run();
  EXPECT_EQ(a.scans, b.scans);
  EXPECT_EQ(a.path_length_m, b.path_length_m);
  EXPECT_EQ(a.finish_reason, b.finish_reason);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t i = 0; i < a.trajectory.size(); ++i)
    EXPECT_EQ(a.trajectory[i].x, b.trajectory[i].x);
}

TEST(Explorer, StepLimitEndsTheMission) {
  Config c;
  c.explorer.max_steps = 2;
  Mission m(two_rooms(), c);
  SimulatedRobot robot(m.world, m.rc, m.sc, *m.world.start, m.c.sim);
  const ExplorationResult r = Explorer(robot, m.c.exploration()).run();
  EXPECT_FALSE(r.finished);
  EXPECT_NE(r.finish_reason.find("step limit"), std::string::npos) << r.finish_reason;
}

// Views that add (by this setting) nothing: each region stalls at once, the door is crossed,
// and after the second room the mission ends on the stall rule though views still rate well.
TEST(Explorer, ViewsAddingLittleEverywhereEndTheMission) {
  Config c;
  c.explorer.min_gain_m2 = 1e6;
  c.explorer.stall_views = 1;
  c.explorer.finish_stall_views = 1;
  c.explorer.min_quality = 0.0;  // every reachable view is still worth it
  Mission m(two_rooms(), c);
  SimulatedRobot robot(m.world, m.rc, m.sc, *m.world.start, m.c.sim);
  const ExplorationResult r = Explorer(robot, m.c.exploration()).run();
  EXPECT_TRUE(r.finished) << r.finish_reason;
  EXPECT_NE(r.finish_reason.find("added little"), std::string::npos) << r.finish_reason;
  EXPECT_EQ(r.regions.size(), 2u);  // the door was still crossed
  c.explorer.finish_stall_views = 0;
  EXPECT_THROW(c.explorer.validate(), Error);
}

// A robot whose every drive ends in a collision.
class BumpingRobot : public SimulatedRobot {
 public:
  using SimulatedRobot::SimulatedRobot;
  MoveResult follow(const std::vector<Vec2>&, double) override {
    MoveResult r;
    r.ok = false;
    r.collision = true;
    r.reason = "bumped";
    return r;
  }
};

TEST(Explorer, ACollisionEndsTheMissionAsFailed) {
  Mission m(two_rooms());
  BumpingRobot robot(m.world, m.rc, m.sc, *m.world.start, m.c.sim);
  const ExplorationResult r = Explorer(robot, m.c.exploration()).run();
  EXPECT_FALSE(r.finished);
  EXPECT_EQ(r.collisions, 1);
  EXPECT_EQ(r.finish_reason, "collision: bumped");
}

// A real robot knows no ground truth: ground-truth poses are refused; registration (the
// default) and odometry work.
class RealishRobot : public SimulatedRobot {
 public:
  using SimulatedRobot::SimulatedRobot;
  std::optional<Pose2> ground_truth() const override { return std::nullopt; }
};

TEST(Explorer, ARobotWithoutGroundTruthRunsOnRegistrationOrOdometry) {
  Mission m(two_rooms());
  ASSERT_EQ(m.c.explorer.pose_source, PoseSource::kRegistration);  // the default
  Config c = m.c;
  c.explorer.max_steps = 6;
  {
    RealishRobot robot(m.world, m.rc, m.sc, *m.world.start, m.c.sim);
    const ExplorationResult r = Explorer(robot, c.exploration()).run();
    EXPECT_GT(r.scans, 4);
    EXPECT_GT(r.localization.accepted, 0);
    EXPECT_TRUE(r.truth.empty());
  }
  RealishRobot robot(m.world, m.rc, m.sc, *m.world.start, m.c.sim);
  c.explorer.pose_source = PoseSource::kGroundTruth;
  EXPECT_THROW(Explorer(robot, c.exploration()), Error);
  c.explorer.pose_source = PoseSource::kOdometry;
  const ExplorationResult r = Explorer(robot, c.exploration()).run();
  EXPECT_GT(r.scans, 4);
}

TEST(Explorer, BuiltinLabMeetsTheGoals) {
  Mission m(load_world("builtin:lab"));
  SimulatedRobot robot(m.world, m.rc, m.sc, *m.world.start, m.c.sim);
  CoverageReference cov(m.world, m.rc, *m.world.start);
  Explorer ex(robot, m.c.exploration());
  const ExplorationResult r =
      ex.run([&](const StepView& v) { cov.add_model_points(v.new_points); });
  EXPECT_TRUE(r.finished) << r.finish_reason;
  EXPECT_EQ(r.collisions, 0);
  EXPECT_GE(cov.floor_coverage(ex.grid()), 0.95);
  EXPECT_GE(cov.wall_coverage(), 0.90);
  int rooms = 0, floors = 0;
  for (const auto& reg : r.regions) (reg.type == RegionType::kFloor ? floors : rooms)++;
  EXPECT_EQ(rooms, 3);
  EXPECT_EQ(floors, 1);
}

TEST(Coverage, ReferenceOfTheLab) {
  const World w = load_world("builtin:lab");
  const RayCaster rc(w.mesh);
  const CoverageReference cov(w, rc, *w.start);
  // 170 m2 of rooms less walls, the obstacle, the table and the step: about 150 to 170 m2.
  EXPECT_GT(cov.reachable_floor_m2(), 140.0);
  EXPECT_LT(cov.reachable_floor_m2(), 170.0);
  EXPECT_TRUE(cov.reachable({10.0, 1.0}));
  EXPECT_FALSE(cov.reachable({3.5, 5.25}));  // under the obstacle
  EXPECT_FALSE(cov.reachable({19.0, 1.0}));  // below the step
  EXPECT_FALSE(cov.reachable({25.0, 1.0}));  // outside
  EXPECT_GT(cov.wall_samples(), 10000u);
}

// A plan drawn in outlines, 1 px (4.55 cm, thinner than a coverage cell) wide: a room with a
// hollow pillar. Neither the pillar's inside nor a wall line counts as reachable floor.
TEST(Coverage, ThinOutlineWallsAreNotFloor) {
  test::TempDir tmp;
  ImageRgb img(120, 80);
  auto rect = [&](int c0, int r0, int c1, int r1) {
    for (int c = c0; c <= c1; ++c) img.set(c, r0, {0, 0, 0}), img.set(c, r1, {0, 0, 0});
    for (int r = r0; r <= r1; ++r) img.set(c0, r, {0, 0, 0}), img.set(c1, r, {0, 0, 0});
  };
  rect(5, 5, 114, 74);   // the room
  rect(60, 30, 90, 50);  // a pillar of 1.4 m x 0.9 m, drawn hollow
  write_png(tmp.file("plan.png"), img);
  FloorPlanSettings s;
  s.meters_per_pixel = 0.0455;
  const World w = load_world(tmp.file("plan.png"), {s, {}, {}});
  const RayCaster rc(w.mesh);
  const double mpp = s.meters_per_pixel;
  auto at = [&](double col, double row) { return Vec2((col + 0.5) * mpp, (79 - row + 0.5) * mpp); };
  const CoverageReference cov(w, rc, Pose2{at(30, 40).x(), at(30, 40).y(), 0.0});
  EXPECT_TRUE(cov.reachable(at(30, 40)));
  EXPECT_TRUE(cov.reachable(at(55, 40)));   // beside the pillar
  EXPECT_FALSE(cov.reachable(at(75, 40)));  // inside it
  EXPECT_FALSE(cov.reachable(at(75, 33)));
  // The room's inside less its walls and the pillar: 108 x 68 px less 31 x 21 px, within 10 %.
  const double expected = (108.0 * 68.0 - 31.0 * 21.0) * mpp * mpp;
  EXPECT_NEAR(cov.reachable_floor_m2(), expected, 0.1 * expected);
}

// Two solids side by side behind a wall (a wall's box and a plan's solid unknown, or a mesh's
// wall of several boxes): the face between them lies inside the solid, farther behind the wall's
// face than the test for a covering surface reaches, and is no wall to see.
TEST(Coverage, FacesBetweenSolidsAreNoWallsToSee) {
  const auto world = [](bool second_box) {
    std::string yaml = R"(gridnbv_world: 1
ceiling_height_m: 2.6
defaults: {wall_height_m: 2.6, wall_thickness_m: 0.15}
walls:
  - {points: [[0, 0], [4, 0], [4, 4], [0, 4]], closed: true}
boxes:
  - {name: inside the room, min: [0.5, 3.0, 0], max: [3.5, 3.2, 2.0]}
)";
    if (second_box) yaml += "  - {name: behind it, min: [0.5, 3.2, 0], max: [3.5, 3.7, 2.0]}\n";
    yaml += "start: {x: 2, y: 1.5, yaw_deg: 0}\n";
    return build_world(parse_world_spec(yaml, "boxes.yaml"));
  };
  const World one = world(false), two = world(true);
  const RayCaster rc1(one.mesh), rc2(two.mesh);
  const CoverageReference a(one, rc1, *one.start), b(two, rc2, *two.start);
  // The second box adds its two ends (0.5 m x 2 m each, about 400 samples each side) and its
  // far face beyond reach; its near face, against the first box's far one, adds nothing.
  EXPECT_LT(b.wall_samples(), a.wall_samples() + 1000);
}

}  // namespace
}  // namespace gridnbv

namespace gridnbv {
namespace {

// Issue 8: the baselines share the robot, the scanner and the stop rules, and explore the rooms.
void baseline_explores_two_rooms(PlannerKind planner, const char* mode) {
  Config c;
  c.explorer.planner = planner;
  Mission m(two_rooms(), c);
  SimulatedRobot robot(m.world, m.rc, m.sc, *m.world.start, m.c.sim);
  CoverageReference cov(m.world, m.rc, *m.world.start);
  Explorer ex(robot, m.c.exploration());
  int scans_in_mode = 0;
  const ExplorationResult r =
      ex.run([&](const StepView& v) { scans_in_mode += std::string(v.mode_name) == mode; });
  EXPECT_TRUE(r.finished) << to_string(planner) << ": " << r.finish_reason;
  EXPECT_EQ(r.collisions, 0);
  EXPECT_EQ(r.modes.front().mode, "MakeFirstScan");
  EXPECT_EQ(scans_in_mode, r.scans - 1);  // every image after the first is the planner's
  EXPECT_GE(cov.floor_coverage(ex.grid()), 0.9) << to_string(planner);
  EXPECT_GT(r.decisions, 0);
  EXPECT_GT(r.planning_s, 0.0);
  bool crossed = false;  // the second room was visited
  for (const auto& p : r.trajectory) crossed = crossed || p.x > 4.2;
  EXPECT_TRUE(crossed) << to_string(planner);
}

TEST(Explorer, FrontierBaselineExploresTheTwoRooms) {
  baseline_explores_two_rooms(PlannerKind::kFrontier, "Frontier");
}
TEST(Explorer, VolumetricBaselineExploresTheTwoRooms) {
  baseline_explores_two_rooms(PlannerKind::kVolumetric, "Volumetric");
}

}  // namespace
}  // namespace gridnbv
