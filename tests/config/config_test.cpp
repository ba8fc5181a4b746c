#include "gridnbv/config/config.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "gridnbv/core/error.hpp"

namespace gridnbv {
namespace {

TEST(Config, DumpParsesBackToTheSameTree) {
  Config c;
  c.scanner.max_range_m = 12.5;
  c.mesh.model_paths = {"/a", "/b"};
  c.floorplan.negate = true;
  const std::string text = dump_config(c);
  const Config back = parse_config(text, "dump.yaml");
  EXPECT_EQ(dump_config(back), text);
  EXPECT_DOUBLE_EQ(back.scanner.max_range_m, 12.5);
  EXPECT_EQ(back.mesh.model_paths.size(), 2u);
  // Every documented default is in the dump, with its comment.
  EXPECT_NE(text.find("range_noise_sigma_m: 0.01"), std::string::npos);
  EXPECT_NE(text.find("# standard deviation of Gaussian range noise"), std::string::npos);
  EXPECT_NE(text.find("lines: 180"), std::string::npos);
}

TEST(Config, PartialFilesKeepDefaults) {
  const Config c = parse_config("scanner:\n  lines: 90\n", "c.yaml");
  EXPECT_EQ(c.scanner.lines, 90);
  EXPECT_EQ(c.scanner.beams_per_line, 360);
  EXPECT_EQ(parse_config("", "empty.yaml").scanner.lines, 180);
}

// The localiser's odometry model is the simulated robot's unless a file sets it.
TEST(Config, OdometryModelFollowsTheSimulatedRobot) {
  const Config d;
  EXPECT_DOUBLE_EQ(d.registration.odom_sigma_share, d.sim.odom_distance_sigma);
  EXPECT_DOUBLE_EQ(d.registration.odom_yaw_sigma_deg_per_m, d.sim.odom_yaw_drift_deg_per_m);
  EXPECT_DOUBLE_EQ(d.registration.odom_yaw_sigma_share, d.sim.odom_yaw_sigma_per_rad);
  const Config c = parse_config(
      "sim: {odom_distance_sigma: 0.05, odom_yaw_drift_deg_per_m: 2, odom_yaw_sigma_per_rad: 0}\n"
      "registration: {odom_yaw_sigma_deg_per_m: 3}\n",
      "c.yaml");
  EXPECT_DOUBLE_EQ(c.registration.odom_sigma_share, 0.05);       // followed
  EXPECT_DOUBLE_EQ(c.registration.odom_yaw_sigma_deg_per_m, 3);  // set by the file
  EXPECT_DOUBLE_EQ(c.registration.odom_yaw_sigma_share,
                   1e-3);  // followed, at its floor (sim: perfect turns)
}

TEST(Config, UnknownKeysAndBadValuesAreErrors) {
  auto fails_with = [](const std::string& text, const std::string& needle) {
    try {
      parse_config(text, "c.yaml");
      ADD_FAILURE() << text;
    } catch (const Error& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind("c.yaml", 0), 0u) << m;
      EXPECT_NE(m.find(needle), std::string::npos) << m;
    }
  };
  fails_with("scanner:\n  max_rang_m: 3\n", "scanner.max_rang_m: unknown key");
  fails_with("scaner:\n  lines: 3\n", "scaner: unknown section");
  fails_with("scanner:\n  lines: many\n", "scanner.lines: expected an integer");
  fails_with("scanner:\n  max_range_m: -1\n", "max_range_m");
  fails_with("scanner:\n  max_range_m: .nan\n", "finite");
  fails_with("floorplan:\n  door_min_width_m: 2\n", "door_min_width_m");
  fails_with("mesh:\n  up_axis: w\n", "mesh.up_axis: must be z or y, got 'w'");
  fails_with("registration:\n  method: magic\n",
             "registration.method: must be point_to_plane or point_to_point");
  fails_with("registration:\n  association: telepathic\n",
             "registration.association: must be nearest, projective or refine_projective");
  fails_with("explorer:\n  pose_source: gps\n",
             "explorer.pose_source: must be registration, odometry or ground_truth, got 'gps'");
  fails_with("explorer:\n  planner: astar\n",
             "explorer.planner: must be strand, frontier or volumetric, got 'astar'");
  fails_with("scanner: [1, 2]\n", "expected a mapping");
  fails_with("scanner: {\n", "YAML syntax error");
}

}  // namespace
}  // namespace gridnbv

namespace gridnbv {
namespace {

TEST(Config, DocsHoldTheCurrentDump) {
  std::ifstream in(std::string(GRIDNBV_SOURCE_DIR) + "/docs/config.md");
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_NE(ss.str().find("```yaml\n" + dump_config(Config{}) + "```"), std::string::npos)
      << "docs/config.md is out of date: paste `gridnbv config --dump` into it";
}

}  // namespace
}  // namespace gridnbv
