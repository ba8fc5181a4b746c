// The CLI as a user meets it: real processes, exit codes, one-line errors.
#include <gtest/gtest.h>
#include <octomap/octomap.h>
#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "gridnbv/io/cloud_io.hpp"
#include "gridnbv/io/poses_file.hpp"
#include "gridnbv/version.hpp"
#include "test_util.hpp"

namespace gridnbv {
namespace {

struct CliRun {
  int code;
  std::string out;
};

CliRun run_cli(const std::string& args) {
  const std::string cmd = std::string(GRIDNBV_CLI_PATH) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (std::size_t n = fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

// One simulated depth image of the lab from `pose` (x,y,yaw_deg), in the sensor frame.
int scan_lab(const std::string& pose, const std::string& file) {
  return run_cli("scan --world builtin:lab --pose " + pose + " --frame sensor --out " + file).code;
}

TEST(Cli, PrintsItsVersion) {
  const CliRun r = run_cli("--version");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out, std::string("gridnbv ") + GRIDNBV_VERSION + "\n");
}

TEST(Cli, WorldInfoAsJson) {
  const CliRun r = run_cli("world --world builtin:lab --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["floor_area_m2"].get<double>(), 170.0, 1.0);
  EXPECT_EQ(j["doors"].size(), 3u);
  EXPECT_EQ(j["rooms"].size(), 4u);
}

TEST(Cli, ScanWritesACloudAndExportsTheWorld) {
  test::TempDir tmp;
  CliRun r = run_cli("scan --world builtin:lab --pose 1,1,0 --out " + tmp.file("s.pcd") +
                     " --top-view " + tmp.file("s.png"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(read_cloud(tmp.file("s.pcd")).cloud.size(), 64800u);
  EXPECT_TRUE(std::filesystem::exists(tmp.file("s.png")));
  r = run_cli("world --world builtin:clinic --out " + tmp.file("c.obj"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(std::filesystem::exists(tmp.file("c.obj")));
}

TEST(Cli, BadInputGivesOneLineAndNonZeroExit) {
  test::TempDir tmp;
  test::write_text(tmp.file("bad.yaml"), "scanner:\n  lines: -3\n");
  for (const std::string& args :
       {std::string("world --world nowhere.yaml"),
        std::string("scan --world builtin:lab --pose 1,x"),
        std::string("scan --world builtin:lab --out x.xyz"),
        "scan --config " + tmp.file("bad.yaml"), std::string("world --world builtin:moon"),
        std::string("scan --frame robot"), std::string("world --world builtin:lab --unknown maybe"),
        std::string("explore --cloud-topic /points --out ") + tmp.file("e"),
        "explore --replay " + tmp.file("none.bag") + " --cloud-topic /p --out " + tmp.file("r"),
        "explore --replay " + tmp.file("none.bag") + " --out " + tmp.file("r")}) {
    const CliRun r = run_cli(args);
    EXPECT_NE(r.code, 0) << args;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << args << ": " << r.out;
    EXPECT_EQ(r.out.rfind("gridnbv: error: ", 0), 0u) << r.out;
  }
  EXPECT_NE(run_cli("scan --no-such-flag").code, 0);
}

TEST(Cli, GridFromRecordedCloudsWithPoses) {
  test::TempDir tmp;
  ASSERT_EQ(scan_lab("10,1,0", tmp.file("a.ply")), 0);
  ASSERT_EQ(scan_lab("10,1,180", tmp.file("b.pcd")), 0);
  test::write_text(tmp.file("poses.csv"),
                   "x,y,z,roll_deg,pitch_deg,yaw_deg\n10,1,0.8,0,0,0\n10,1,0.8,0,0,180\n");
  const CliRun r = run_cli("grid --cloud " + tmp.file("a.ply") + " " + tmp.file("b.pcd") +
                           " --poses " + tmp.file("poses.csv") + " --out " + tmp.file("g"));
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* f : {"g/grid.gnbv", "g/grid.png", "g/map.pgm", "g/map.yaml", "g/grid.json"})
    EXPECT_TRUE(std::filesystem::exists(tmp.file(f))) << f;
  const auto j = nlohmann::json::parse(std::ifstream(tmp.file("g/grid.json")));
  EXPECT_EQ(j["region_type"], "corridor");  // looked along both ways
  // The map loads as a world again (ROS map_server format).
  EXPECT_EQ(run_cli("world --world " + tmp.file("g/map.yaml") + " --info").code, 0);
  // Bad pose files are errors naming the file.
  test::write_text(tmp.file("bad.csv"), "1,2,3\n");
  const CliRun bad = run_cli("grid --cloud " + tmp.file("a.ply") + " --poses " +
                             tmp.file("bad.csv") + " --out " + tmp.file("h"));
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.out.find("bad.csv"), std::string::npos) << bad.out;
}

TEST(Cli, GridWritesAnOctomapFromTheSensorsOrigins) {
  test::TempDir tmp;
  // World-frame scans: the sensor's origin is the PCD's VIEWPOINT.
  ASSERT_EQ(run_cli("scan --world builtin:lab --pose 1.5,4,0 --out " + tmp.file("a.pcd")).code, 0);
  const CliRun r = run_cli("grid --cloud " + tmp.file("a.pcd") + " --octomap " + tmp.file("a.bt") +
                           " --out " + tmp.file("g"));
  ASSERT_EQ(r.code, 0) << r.out;
  octomap::OcTree tree(tmp.file("a.bt"));
  ASSERT_GT(tree.getNumLeafNodes(), 1000u);
  const auto* at_sensor = tree.search(1.5, 4.0, 0.8);
  ASSERT_NE(at_sensor, nullptr);
  EXPECT_FALSE(tree.isNodeOccupied(at_sensor));  // the rays start here: free
  // A PLY without a viewpoint and without poses has no origin to cast from: refused.
  PointCloud c = read_cloud(tmp.file("a.pcd")).cloud;
  write_ply(tmp.file("b.ply"), c);
  const std::string text = [&] {
    std::ifstream in(tmp.file("b.ply"), std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  const auto k = text.find("comment viewpoint");
  ASSERT_NE(k, std::string::npos);
  std::string no_vp = text;
  no_vp.replace(k, text.find('\n', k) - k, "comment none");
  std::ofstream(tmp.file("c.ply"), std::ios::binary) << no_vp;
  const CliRun bad = run_cli("grid --cloud " + tmp.file("c.ply") + " --octomap " +
                             tmp.file("c.bt") + " --out " + tmp.file("h"));
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.out.find("sensor's origin"), std::string::npos) << bad.out;
}

TEST(Cli, PlanOnARecordedGrid) {
  test::TempDir tmp;
  test::write_text(tmp.file("short.yaml"), "explorer:\n  max_steps: 1\n");
  ASSERT_EQ(
      run_cli("explore --quiet --config " + tmp.file("short.yaml") + " --out " + tmp.file("d"))
          .code,
      2);  // the step limit: not finished
  CliRun r = run_cli("plan --grid " + tmp.file("d") + " --pose 1.5,4,0 --top 3 --png " +
                     tmp.file("p.png"));
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["views"].size(), 3u);
  EXPECT_TRUE(j["path"]["reachable"].get<bool>());
  EXPECT_TRUE(std::filesystem::exists(tmp.file("p.png")));
  // A robot outside the explored grid: no path, with the reason, still exit 0 (a valid answer).
  r = run_cli("plan --grid " + tmp.file("d") + " --pose 50,50,0");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_FALSE(nlohmann::json::parse(r.out)["path"]["reachable"].get<bool>());
  EXPECT_NE(run_cli("plan --grid " + tmp.file("nothing") + " --pose 1,1,0").code, 0);
  EXPECT_NE(run_cli("plan --grid " + tmp.file("d") + " --pose 1,1,0 --region-type attic").code, 0);
}

// PNG header: width, height, bit depth and colour type.
std::array<int, 4> png_header(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  unsigned char b[26] = {};
  f.read(reinterpret_cast<char*>(b), sizeof b);
  auto be32 = [&](int o) { return (b[o] << 24) | (b[o + 1] << 16) | (b[o + 2] << 8) | b[o + 3]; };
  return {be32(16), be32(20), b[24], b[25]};
}

TEST(Cli, SegmentAPlanAMapAndAGrid) {
  test::TempDir tmp;
  // A 10 x 5 m plan at 5 cm: two rooms, a door; as a PGM, white free, black walls.
  const int w = 204, h = 104;
  std::string pgm = "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const bool wall = r < 2 || c < 2 || r >= h - 2 || c >= w - 2 || (c >= 100 && c < 104);
      const bool door = c >= 100 && c < 104 && r >= 40 && r < 58;
      pgm += static_cast<char>(wall && !door ? 0 : 255);
    }
  test::write_text(tmp.file("plan.pgm"), pgm);
  CliRun r = run_cli("segment --map " + tmp.file("plan.pgm") + " --meters-per-pixel 0.05 --out " +
                     tmp.file("s"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("2 regions (2 rooms, 0 corridors, 0 halls), 1 doors"), std::string::npos)
      << r.out;
  EXPECT_EQ(png_header(tmp.file("s/segments.png")), (std::array<int, 4>{w, h, 16, 0}));
  EXPECT_EQ(png_header(tmp.file("s/segments_color.png"))[0], w);
  const auto j = nlohmann::json::parse(std::ifstream(tmp.file("s/segments.json")));
  ASSERT_EQ(j["regions"].size(), 2u);
  ASSERT_EQ(j["doors"].size(), 1u);
  EXPECT_NEAR(j["doors"][0]["width_m"].get<double>(), 0.9, 0.1);
  EXPECT_NEAR(j["doors"][0]["center_m"][1].get<double>(), 5.2 - 2.45, 0.15);  // image rows down
  for (const auto& reg : j["regions"]) {
    EXPECT_EQ(reg["type"], "room");
    EXPECT_NEAR(reg["area_m2"].get<double>(), 24.5, 0.6);
  }
  // A mission's grid, scored against the world's rooms.
  test::write_text(tmp.file("short.yaml"), "explorer:\n  max_steps: 2\n");
  ASSERT_EQ(run_cli("explore --quiet --no-images --config " + tmp.file("short.yaml") + " --out " +
                    tmp.file("e"))
                .code,
            2);  // the step limit: not finished
  for (const char* f : {"e/regions.png", "e/regions.json", "e/regions_color.png"})
    EXPECT_TRUE(std::filesystem::exists(tmp.file(f))) << f;
  r = run_cli("segment --map " + tmp.file("e/grid.gnbv") + " --gt builtin:lab --out " +
              tmp.file("g"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("against builtin:lab: recall"), std::string::npos) << r.out;
  EXPECT_TRUE(
      nlohmann::json::parse(std::ifstream(tmp.file("g/segments.json"))).contains("evaluation"));
  // The map_server map of the same mission.
  EXPECT_EQ(run_cli("segment --map " + tmp.file("e/map.yaml") + " --out " + tmp.file("m")).code, 0);
  // Bad input: one line naming it, non-zero exit.
  test::write_text(tmp.file("broken.png"), "not a png");
  test::write_text(tmp.file("small.pgm"), "P5\n2 2\n255\n" + std::string(4, '\xff'));
  test::write_text(tmp.file("bad.yaml"), "segmentation:\n  door_max_width_share: 2\n");
  for (const std::string& args :
       {"segment --map " + tmp.file("plan.pgm") + " --out " + tmp.file("x"),
        "segment --map " + tmp.file("none.png") + " --meters-per-pixel 0.05 --out " + tmp.file("x"),
        "segment --map " + tmp.file("broken.png") + " --meters-per-pixel 0.05 --out " +
            tmp.file("x"),
        "segment --map " + tmp.file("plan.pgm") + " --meters-per-pixel 0.05 --gt " +
            tmp.file("small.pgm") + " --out " + tmp.file("x"),
        "segment --map " + tmp.file("plan.pgm") + " --meters-per-pixel 0.05 --config " +
            tmp.file("bad.yaml") + " --out " + tmp.file("x")}) {
    const CliRun b = run_cli(args);
    EXPECT_NE(b.code, 0) << args;
    EXPECT_EQ(std::count(b.out.begin(), b.out.end(), '\n'), 1) << args << ": " << b.out;
  }
}

TEST(Cli, ExploreWritesEveryProduct) {
  test::TempDir tmp;
  test::write_text(tmp.file("short.yaml"), "explorer:\n  max_steps: 3\n");
  const CliRun r = run_cli("explore --world builtin:lab --config " + tmp.file("short.yaml") +
                           " --octomap --save-images --no-returns nan --out " + tmp.file("e"));
  ASSERT_EQ(r.code, 2) << r.out;                      // the step limit: not finished
  EXPECT_NE(r.out.find("step "), std::string::npos);  // progress lines
  for (const char* f :
       {"e/summary.json", "e/model.ply", "e/map.pgm", "e/map.yaml", "e/trajectory.csv",
        "e/events.jsonl", "e/explore.gif", "e/grid.gnbv", "e/coverage.png", "e/steps/001.png"})
    EXPECT_TRUE(std::filesystem::exists(tmp.file(f))) << f;
  const auto s = nlohmann::json::parse(std::ifstream(tmp.file("e/summary.json")));
  for (const char* k :
       {"world", "planner", "seed", "finished", "finish_reason", "modes", "scans", "path_length_m",
        "mission_time_s", "compute_s", "coverage", "regions", "doors_found", "collisions",
        "coverage_curve", "model_error", "gridnbv_version", "config"})
    EXPECT_TRUE(s.contains(k)) << k;
  EXPECT_EQ(s["gridnbv_version"], GRIDNBV_VERSION);
  // The recorded config is the whole tree, and --config takes it back.
  test::write_text(tmp.file("again.yaml"), s["config"].get<std::string>());
  EXPECT_NE(s["config"].get<std::string>().find("max_steps: 3"), std::string::npos);
  EXPECT_EQ(run_cli("config --check " + tmp.file("again.yaml")).code, 0);
  for (const char* k : {"mean_m", "std_m", "p95_m"}) EXPECT_TRUE(s["model_error"].contains(k)) << k;
  EXPECT_LT(s["model_error"]["std_m"].get<double>(),
            0.05);  // ground-truth poses: the scanner's noise
  EXPECT_TRUE(std::filesystem::exists(tmp.file("e/model_error.png")));
  // Issue 23: one canvas size for every step picture, and every output readable by all, as the
  // umask allows (explore.gif was 0600).
  const auto png_size = [](const std::string& f) {
    std::ifstream in(f, std::ios::binary);
    unsigned char h[24] = {};
    in.read(reinterpret_cast<char*>(h), 24);
    return std::pair<int, int>((h[16] << 24) | (h[17] << 16) | (h[18] << 8) | h[19],
                               (h[20] << 24) | (h[21] << 16) | (h[22] << 8) | h[23]);
  };
  int steps = 0;
  for (const auto& e : std::filesystem::directory_iterator(tmp.file("e/steps"))) {
    EXPECT_EQ(png_size(e.path().string()), std::make_pair(1280, 800)) << e.path();
    ++steps;
  }
  EXPECT_GE(steps, 3);
  const mode_t mask = ::umask(0);
  ::umask(mask);
  const auto want = static_cast<std::filesystem::perms>(0666 & ~mask);
  for (const auto& e : std::filesystem::recursive_directory_iterator(tmp.file("e")))
    if (e.is_regular_file())
      EXPECT_EQ(e.status().permissions() & std::filesystem::perms::all, want) << e.path();
  // trajectory.csv: base_link in map with z and quaternion, for the estimate, final and truth.
  std::ifstream traj(tmp.file("e/trajectory.csv"));
  std::string header, row;
  std::getline(traj, header);
  std::getline(traj, row);
  EXPECT_EQ(header.rfind("scan,time_s,x,y,z,yaw_deg,qx,qy,qz,qw,final_x,", 0), 0u) << header;
  EXPECT_EQ(std::count(row.begin(), row.end(), ','), std::count(header.begin(), header.end(), ','));
  // images/: one PCD per depth image in the world frame, VIEWPOINT the sensor pose of
  // sensor_poses.tum, no-returns as NaN.
  const std::vector<Iso3> sensor_poses = read_poses_file(tmp.file("e/images/sensor_poses.tum"));
  ASSERT_EQ(sensor_poses.size(), s["scans"].get<std::size_t>());
  const CloudReadResult img = read_cloud(tmp.file("e/images/001.pcd"));
  ASSERT_TRUE(img.viewpoint);
  EXPECT_TRUE(img.viewpoint->isApprox(sensor_poses[0], 1e-6));
  EXPECT_GT(img.nan_points, 0u);
  EXPECT_EQ(img.cloud.size() + img.nan_points, 64800u);
  EXPECT_TRUE(std::filesystem::exists(tmp.file("e/images/003.pcd")));
  // octomap.bt loads with liboctomap: occupied where the model's points are, free around the
  // robot's first view.
  octomap::OcTree tree(tmp.file("e/octomap.bt"));
  ASSERT_GT(tree.getNumLeafNodes(), 1000u);
  const PointCloud model = read_cloud(tmp.file("e/model.ply")).cloud;
  std::size_t occupied = 0, n = 0;
  for (std::size_t i = 0; i < model.size(); i += 97, ++n) {
    const auto* node = tree.search(model.points[i].x(), model.points[i].y(), model.points[i].z());
    occupied += node && tree.isNodeOccupied(node);
  }
  EXPECT_GT(static_cast<double>(occupied), 0.9 * static_cast<double>(n)) << occupied << " of " << n;
  std::vector<double> first;
  std::stringstream cells(row);
  for (std::string cell; std::getline(cells, cell, ',');) first.push_back(std::atof(cell.c_str()));
  const double x0 = first.at(2), y0 = first.at(3);
  std::size_t free = 0;
  for (double dx : {-0.5, 0.0, 0.5})
    for (double dy : {-0.5, 0.0, 0.5})
      if (const auto* node = tree.search(x0 + dx, y0 + dy, 1.0); node && !tree.isNodeOccupied(node))
        ++free;
  EXPECT_EQ(free, 9u);

  // gridnbv evaluate on that model: Table I's experiment, sigma growing with the offset.
  const CliRun ev = run_cli("evaluate --model " + tmp.file("e/model.ply") +
                            " --world builtin:lab --offsets 0,0.03,0.09,0.15,0.21 --json --out " +
                            tmp.file("ev"));
  ASSERT_EQ(ev.code, 0) << ev.out;
  const auto j = nlohmann::json::parse(ev.out);
  // model.ply is the merged model the mission judged: evaluated again, the same figures.
  EXPECT_EQ(j["points"], s["model_error"]["points"]);
  for (const char* k : {"mean_m", "std_m", "p95_m"})
    EXPECT_NEAR(j[k].get<double>(), s["model_error"][k].get<double>(), 1e-4) << k;
  ASSERT_EQ(j["offsets"].size(), 5u);
  for (std::size_t i = 1; i < 5; ++i)
    EXPECT_GT(j["offsets"][i]["std_m"].get<double>(), j["offsets"][i - 1]["std_m"].get<double>())
        << i;
  EXPECT_NEAR(j["offsets"][0]["std_m"].get<double>(), j["std_m"].get<double>(), 1e-9);
  EXPECT_FALSE(j["regions"].empty());
  EXPECT_TRUE(std::filesystem::exists(tmp.file("ev/histogram.png")));
  EXPECT_TRUE(std::filesystem::exists(tmp.file("ev/error_top.png")));
  // Bad input: one line, non-zero exit, the input named. mm.ply: the model in millimetres.
  PointCloud mm = read_cloud(tmp.file("e/model.ply")).cloud;
  mm.points.resize(std::min<std::size_t>(mm.size(), 5000));
  for (auto& p : mm.points) p *= 1000.0f;
  write_cloud(tmp.file("mm.ply"), mm);
  for (const std::string& args :
       {"evaluate --model " + tmp.file("none.ply") + " --world builtin:lab",
        "evaluate --model " + tmp.file("e/model.ply") + " --world builtin:lab --offsets 0,x",
        "evaluate --model " + tmp.file("e/model.ply") + " --world builtin:lab --resolution -1",
        "evaluate --model " + tmp.file("mm.ply") + " --world builtin:lab"}) {
    const CliRun b = run_cli(args + " --out " + tmp.file("ev2"));
    EXPECT_NE(b.code, 0) << args;
    EXPECT_EQ(std::count(b.out.begin(), b.out.end(), '\n'), 1) << args << ": " << b.out;
  }
  EXPECT_FALSE(s["finished"].get<bool>());  // three steps are not enough: the step limit ended it
  EXPECT_EQ(s["coverage_curve"].size(), s["scans"].get<std::size_t>());
  for (const auto& reg : s["regions"])
    EXPECT_TRUE(reg.contains("type") && reg.contains("area_m2") && reg.contains("scans"));
  EXPECT_TRUE(s["coverage"].contains("floor") && s["coverage"].contains("walls"));
  // A start inside a wall is refused.
  const CliRun bad = run_cli("explore --world builtin:lab --start 0,0,0 --out " + tmp.file("f"));
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.out.find("--start"), std::string::npos) << bad.out;
}

TEST(Cli, RegisterTwoScans) {
  test::TempDir tmp;
  ASSERT_EQ(scan_lab("1.5,4,0", tmp.file("a.pcd")), 0);
  ASSERT_EQ(scan_lab("1.7,4.1,8", tmp.file("b.ply")), 0);
  const CliRun r =
      run_cli("register --source " + tmp.file("b.ply") + " --target " + tmp.file("a.pcd") +
              " --init 0.1,0,0,5 --poses-out " + tmp.file("poses.csv"));
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["accepted"].get<bool>()) << j["failure"];
  EXPECT_NEAR(j["translation_m"][0].get<double>(), 0.2, 0.01);
  EXPECT_NEAR(j["translation_m"][1].get<double>(), 0.1, 0.01);
  EXPECT_NEAR(j["roll_pitch_yaw_deg"][2].get<double>(), 8.0, 0.1);
  // The poses file holds the target at the origin and then the printed transform.
  const std::vector<Iso3> poses = read_poses_file(tmp.file("poses.csv"));
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_TRUE(poses[0].isApprox(Iso3::Identity()));
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(poses[1].translation()[k], j["translation_m"][k].get<double>(), 1e-6);
  EXPECT_NEAR(rad2deg(rpy_of(poses[1].linear())[2]), j["roll_pitch_yaw_deg"][2].get<double>(),
              1e-6);
  EXPECT_EQ(j["information"].size(), 6u);
  for (const std::string& args :
       {"register --source " + tmp.file("none.ply") + " --target " + tmp.file("a.pcd"),
        "register --source " + tmp.file("b.ply") + " --target " + tmp.file("a.pcd") + " --init 1,2",
        "register --source " + tmp.file("b.ply") + " --target " + tmp.file("a.pcd") +
            " --method magic"}) {
    const CliRun b = run_cli(args);
    EXPECT_NE(b.code, 0) << args;
    EXPECT_EQ(std::count(b.out.begin(), b.out.end(), '\n'), 1) << args << ": " << b.out;
  }
}

TEST(Cli, ConfigDumpIsLoadable) {
  test::TempDir tmp;
  const CliRun r = run_cli("config --dump");
  ASSERT_EQ(r.code, 0);
  test::write_text(tmp.file("c.yaml"), r.out);
  EXPECT_EQ(run_cli("config --check " + tmp.file("c.yaml")).code, 0);
}

}  // namespace
}  // namespace gridnbv

namespace gridnbv {
namespace {

// Issue 8: gridnbv benchmark on a tiny suite: a row for every run, failed ones with their reason,
// absent data skipped with a message, the tables and the curves written.
TEST(Cli, BenchmarkWritesARowForEveryRun) {
  test::TempDir tmp;
  test::write_text(tmp.file("rooms.yaml"), test::kTwoRoomsYaml);
  test::write_text(tmp.file("broken.yaml"), "gridnbv_world: 1\nwalls: [{points: [[0, 0]]}]\n");
  test::write_text(tmp.file("suite.yaml"),
                   "gridnbv_suite: 1\nname: tiny\nplanners: [frontier]\nseeds: 2\nworlds:\n  - "
                   "{name: rooms, world: " +
                       tmp.file("rooms.yaml") +
                       "}\n  - {name: broken, world: " + tmp.file("broken.yaml") +
                       "}\n  - {name: absent, world: 'data:nothing/here.png'}\n");
  const CliRun r = run_cli("benchmark --suite " + tmp.file("suite.yaml") +
                           " --jobs 2 --no-plots --out " + tmp.file("b"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("world absent skipped"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2/2 runs"), std::string::npos) << r.out;  // the progress line
  std::ifstream csv(tmp.file("b/results.csv"));
  std::vector<std::string> lines;
  for (std::string l; std::getline(csv, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 5u);  // header, rooms s1 s2, broken s1 s2
  EXPECT_EQ(lines[1].rfind("rooms,frontier,1,ok,", 0), 0u) << lines[1];
  EXPECT_EQ(lines[3].rfind("broken,frontier,1,failed,", 0), 0u) << lines[3];
  EXPECT_NE(lines[3].find("points"), std::string::npos) << lines[3];  // the world's own error
  EXPECT_TRUE(std::filesystem::exists(tmp.file("b/rooms.md")));
  EXPECT_TRUE(std::filesystem::exists(tmp.file("b/curves.csv")));
  EXPECT_TRUE(std::filesystem::exists(tmp.file("b/runs/rooms/frontier-s1/summary.json")));
  std::ifstream report(tmp.file("b/report.md"));
  const std::string rep((std::istreambuf_iterator<char>(report)), std::istreambuf_iterator<char>());
  EXPECT_NE(rep.find("| runs: ok / finished / all | 2 / 2 / 2 |"), std::string::npos) << rep;
  // Bad input: one line, non-zero exit.
  for (const std::string& args :
       {"benchmark --suite " + tmp.file("none.yaml") + " --out " + tmp.file("c"),
        "benchmark --suite " + tmp.file("suite.yaml") + " --planners frontier,astar --out " +
            tmp.file("c"),
        "explore --world builtin:lab --planner astar --out " + tmp.file("c")}) {
    const CliRun b = run_cli(args);
    EXPECT_NE(b.code, 0) << args;
    EXPECT_LE(std::count(b.out.begin(), b.out.end(), '\n'), 2) << args << ": " << b.out;
  }
}

}  // namespace
}  // namespace gridnbv
