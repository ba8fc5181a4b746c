// explore --replay's mission: a recorded simulated mission (noisy odometry) replayed through
// run_replay_mission, and what it writes.
#include "gridnbv/mission/replay_mission.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "exploration/test_robots.hpp"
#include "gridnbv/core/error.hpp"
#include "gridnbv/sim/simulated_robot.hpp"
#include "gridnbv/world/floorplan.hpp"
#include "gridnbv/world/world_spec.hpp"
#include "test_util.hpp"

namespace gridnbv {
namespace {

struct Recorded {
  ExplorationResult result;
  std::vector<LoggedImage> log;
  Iso3 mount;
};

// The two rooms with 5 % odometry noise, recorded as a robot's log would hold it.
Recorded record_two_rooms(const Config& c) {
  const World w = build_world(parse_world_spec(test::kTwoRoomsYaml, "two_rooms.yaml"));
  const RayCaster rc(w.mesh);
  const RosiScanner sc(c.scanner);
  SimulatedRobot sim(w, rc, sc, *w.start, c.sim);
  test::Recorder rec(sim);
  Explorer ex(rec, c.exploration());
  Recorded r{ex.run(), std::move(rec.log), sim.T_base_sensor()};
  return r;
}

Config noisy() {
  Config c;
  c.sim.odom_distance_sigma = 0.05;
  c.sim.odom_yaw_drift_deg_per_m = 2.0;
  return c;
}

TEST(ReplayMission, AReplayRetakesTheMissionAndWritesItsFiles) {
  const Config c = noisy();
  const Recorded m = record_two_rooms(c);
  ASSERT_TRUE(m.result.finished) << m.result.finish_reason;
  test::TempDir tmp;
  LogRobot robot(test::play(m.log, m.log.size()), m.mount, "two_rooms.bag");
  ReplayOptions o;
  o.source = "two_rooms.bag", o.recorded = m.log.size();
  o.out_dir = tmp.file("replay"), o.images = true, o.octomap = true;
  int steps = 0;
  const ReplayReport r = run_replay_mission(robot, o, c, [&](const StepView&) { ++steps; });
  EXPECT_TRUE(r.exploration.finished) << r.exploration.finish_reason;
  EXPECT_EQ(r.exploration.scans, m.result.scans);
  EXPECT_EQ(steps, m.result.scans);
  ASSERT_FALSE(r.view_offsets.empty());
  for (const ViewOffset& v : r.view_offsets) EXPECT_LT(v.distance_m, 0.05) << "image " << v.scan;
  for (const char* f : {"summary.json", "model.ply", "map.yaml", "map.pgm", "grid.gnbv",
                        "regions.json", "trajectory.csv", "trajectory.tum", "events.jsonl",
                        "octomap.bt", "explore.gif", "steps/001.png"})
    EXPECT_TRUE(std::filesystem::exists(tmp.file("replay/") + f)) << f;
  EXPECT_FALSE(std::filesystem::exists(tmp.file("replay/trajectory_truth.tum")));
  const auto s = nlohmann::json::parse(std::ifstream(tmp.file("replay/summary.json")));
  EXPECT_EQ(s["replay"]["source"], "two_rooms.bag");
  EXPECT_EQ(s["replay"]["recorded_images"], m.log.size());
  EXPECT_EQ(s["replay"]["replayed_images"], m.result.scans);
  EXPECT_EQ(s["replay"]["left_images"], 0);
  EXPECT_EQ(s["replay"]["view_offsets"]["views"], r.view_offsets.size());
  EXPECT_DOUBLE_EQ(s["replay"]["view_offsets"]["within_0_5_m"].get<double>(), 1.0);
  EXPECT_GT(s["explored_m2"].get<double>(), 25.0);  // of the two 16 m2 rooms
  // No ground truth: no coverage, model error or ATE is claimed.
  EXPECT_FALSE(s.contains("coverage"));
  EXPECT_FALSE(s.contains("model_error"));
  EXPECT_FALSE(s["localization"].contains("ate_m"));
  EXPECT_EQ(s["localization"]["pose_source"], "registration");
}

// A recording of nothing (no return at all) is an error naming it, not a crash or a picture of an
// empty grid.
TEST(ReplayMission, ARecordingWithoutReturnsIsRefusedByName) {
  std::vector<LoggedImage> log(2);
  log[1].image.stamp_s = 1.0;
  LogRobot robot(test::play(log, 2), Iso3::Identity(), "empty.bag");
  test::TempDir tmp;
  ReplayOptions o;
  o.source = "empty.bag", o.out_dir = tmp.file("out");
  try {
    run_replay_mission(robot, o, Config{});
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("empty.bag: none of its 2 depth images has a return"),
              std::string::npos)
        << e.what();
  }
}

TEST(ReplayMission, GroundTruthPosesAreRefusedForARecording) {
  Config c;
  c.explorer.pose_source = PoseSource::kGroundTruth;
  const std::vector<LoggedImage> log(1);
  LogRobot robot(test::play(log, 1), Iso3::Identity(), "x.bag");
  test::TempDir tmp;
  ReplayOptions o;
  o.source = "x.bag", o.out_dir = tmp.file("out");
  try {
    run_replay_mission(robot, o, c);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("x.bag: a recording has no ground truth"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace gridnbv
