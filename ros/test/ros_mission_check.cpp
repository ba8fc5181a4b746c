// gridnbv_ros_check (make test-ros, docs/ros.md): the lab explored through ROS 1 alone. Starts its
// own rosmaster on a free loopback port, gridnbv_sim_node (the simulated robot behind PointCloud2,
// TF and a move_base action server) and gridnbv_node; records the depth images and TF into a bag;
// checks the floor explored (against the world's ground truth, from the node's explored layer),
// the map, markers, path and model topics, no collision; then `gridnbv grid --bag` on the bag.
// Exit 0 when every check holds; each failed check is one line on stderr.
#include <arpa/inet.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <netinet/in.h>
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <sensor_msgs/PointCloud2.h>
#include <signal.h>
#include <std_msgs/String.h>
#include <std_srvs/Trigger.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <topic_tools/shape_shifter.h>
#include <unistd.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "gridnbv/config/config.hpp"
#include "gridnbv/eval/coverage.hpp"
#include "gridnbv/sim/start_poses.hpp"
#include "gridnbv/world/load.hpp"
#include "gridnbv/world/ray_caster.hpp"

namespace {

namespace fs = std::filesystem;
int g_failures = 0;

void check(bool ok, const std::string& what) {
  std::fprintf(ok ? stdout : stderr, "%s: %s\n", ok ? "ok" : "FAILED", what.c_str());
  g_failures += ok ? 0 : 1;
}

int free_port() {
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t n = sizeof a;
  if (s < 0 || bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      getsockname(s, reinterpret_cast<sockaddr*>(&a), &n) != 0)
    throw std::runtime_error("no free loopback port");
  close(s);
  return ntohs(a.sin_port);
}

// A child process, its output into `log`; stopped with SIGINT (then SIGKILL) when it goes.
struct Child {
  pid_t pid = -1;
  std::string name;
  Child(const std::string& n, std::vector<std::string> argv, const std::string& log) : name(n) {
    pid = fork();
    if (pid == 0) {
      setpgid(0, 0);
      std::FILE* f = std::fopen(log.c_str(), "w");
      if (f) dup2(fileno(f), 1), dup2(fileno(f), 2);
      std::vector<char*> a;
      for (auto& s : argv) a.push_back(s.data());
      a.push_back(nullptr);
      execvp(a[0], a.data());
      std::perror(a[0]);
      _exit(127);
    }
  }
  bool running() {
    int st = 0;
    return pid > 0 && waitpid(pid, &st, WNOHANG) == 0;
  }
  int stop() {
    if (pid <= 0) return -1;
    int st = 0;
    kill(-pid, SIGINT);
    for (int i = 0; i < 100; ++i) {
      if (waitpid(pid, &st, WNOHANG) == pid) return pid = -1, st;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    kill(-pid, SIGKILL);
    waitpid(pid, &st, 0);
    pid = -1;
    return st;
  }
  ~Child() { stop(); }
};

// What the checker hears, and the bag of the robot's side.
struct Heard {
  std::mutex m;
  nlohmann::json status = nlohmann::json::object(), sim_status = nlohmann::json::object();
  nav_msgs::OccupancyGrid::ConstPtr explored, map;
  nav_msgs::Path::ConstPtr path;
  sensor_msgs::PointCloud2::ConstPtr model;
  std::set<std::string> marker_ns;
  std::size_t doors = 0, regions = 0, frontier_points = 0, clouds = 0;
  rosbag::Bag bag;
  bool recording = true;
  std::vector<double> cloud_s, goal_s;  // receipt times (wall clock) in the recorded mission
  double pause_from_s = 0.0, pause_to_s = 0.0;  // ~pause to ~start
};

// The last message of a topic, into `into`.
template <typename Msg>
void keep_latest(ros::NodeHandle& nh, std::vector<ros::Subscriber>& subs, Heard& h,
                 const std::string& topic, boost::shared_ptr<const Msg>& into) {
  subs.push_back(nh.subscribe<Msg>(topic, 1, [&h, &into](const boost::shared_ptr<const Msg>& m) {
    std::lock_guard<std::mutex> lock(h.m);
    into = m;
  }));
}

void record(Heard& h, const std::string& topic,
            const ros::MessageEvent<topic_tools::ShapeShifter const>& e) {
  std::lock_guard<std::mutex> lock(h.m);
  if (!h.recording) return;
  h.bag.write(topic, e.getReceiptTime(), e.getMessage(), e.getConnectionHeaderPtr());
  if (topic == "/rosi/points") ++h.clouds, h.cloud_s.push_back(e.getReceiptTime().toSec());
}

// From each depth image heard to the next goal the node sent before the next image (the
// explorer's registration, mapping and decision; images after which no goal came are left out).
// The images heard from 1 s before ~pause to ~start are left out too (their goal waits for it).
std::vector<double> image_to_goal_s(const Heard& h) {
  const std::vector<double>&clouds = h.cloud_s, &goals = h.goal_s;
  std::vector<double> out;
  for (std::size_t i = 0; i < clouds.size(); ++i) {
    if (clouds[i] > h.pause_from_s - 1.0 && clouds[i] < h.pause_to_s) continue;
    const auto g = std::upper_bound(goals.begin(), goals.end(), clouds[i]);
    if (g == goals.end() || (i + 1 < clouds.size() && *g > clouds[i + 1])) continue;
    out.push_back(*g - clouds[i]);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The positions of a TUM file, one per line.
std::vector<std::pair<double, double>> tum_xy(const std::string& path) {
  std::vector<std::pair<double, double>> out;
  std::ifstream f(path);
  for (std::string l; std::getline(f, l);) {
    if (l.empty() || l[0] == '#') continue;
    double t = 0, x = 0, y = 0;
    if (std::sscanf(l.c_str(), "%lf %lf %lf", &t, &x, &y) == 3) out.emplace_back(x, y);
  }
  return out;
}

// The same mission from the bag: `gridnbv explore --replay`, against what the node did.
void replay_check(const std::string& out, int scans, double node_m2) {
  const std::string cmd = std::string(GRIDNBV_CLI_PATH) + " explore --replay " + out +
                          "/mission.bag --cloud-topic /rosi/points --no-images --quiet --out " +
                          out + "/replay > " + out + "/replay.log 2>&1";
  check(std::system(cmd.c_str()) == 0, "gridnbv explore --replay (" + out + "/replay.log)");
  std::ifstream f(out + "/replay/summary.json");
  const nlohmann::json s = f ? nlohmann::json::parse(f) : nlohmann::json::object();
  const nlohmann::json off = s.contains("replay") ? s["replay"]["view_offsets"] : nlohmann::json();
  char line[200];
  std::snprintf(line, sizeof line,
                "replay: %d of %d images, %s, %.1f m2 explored (the node %.1f m2), %d views "
                "median %.3f m from where the robot went",
                s.value("scans", 0), scans,
                s.value("finished", false) ? "finished" : "NOT finished",
                s.value("explored_m2", 0.0), node_m2, off.is_null() ? 0 : off.value("views", 0),
                off.is_null() ? -1.0 : off.value("median_m", -1.0));
  check(s.value("scans", 0) == scans && s.value("finished", false) &&
            std::abs(s.value("explored_m2", 0.0) - node_m2) < 0.02 * node_m2 && !off.is_null() &&
            off.value("views", 0) > 0 && off.value("median_m", 1.0) < 0.1,
        line);
  // The final poses: the node's trajectory.tum and the replay's.
  const auto node = tum_xy(out + "/node/trajectory.tum"),
             again = tum_xy(out + "/replay/trajectory.tum");
  double worst = node.size() == again.size() && !node.empty() ? 0.0 : 1e9;
  for (std::size_t i = 0; i < std::min(node.size(), again.size()); ++i)
    worst = std::max(worst,
                     std::hypot(node[i].first - again[i].first, node[i].second - again[i].second));
  std::snprintf(line, sizeof line, "replay: final poses at most %.4f m from the node's (%zu, %zu)",
                worst, node.size(), again.size());
  check(worst < 0.01, line);
}

// The share of the world's reachable floor (CoverageReference) in explored cells of the layer.
double floor_coverage(const nav_msgs::OccupancyGrid& layer, const gridnbv::CoverageReference& ref) {
  std::size_t reach = 0, seen = 0;
  const double res = layer.info.resolution;
  for (int y = 0; y < ref.height(); ++y)
    for (int x = 0; x < ref.width(); ++x) {
      if (!ref.reachable_cell(x, y)) continue;
      ++reach;
      const gridnbv::Vec2 p = ref.cell_center(x, y);
      const long ix = static_cast<long>(std::floor((p.x() - layer.info.origin.position.x) / res));
      const long iy = static_cast<long>(std::floor((p.y() - layer.info.origin.position.y) / res));
      if (ix < 0 || iy < 0 || ix >= static_cast<long>(layer.info.width) ||
          iy >= static_cast<long>(layer.info.height))
        continue;
      seen += layer.data[static_cast<std::size_t>(iy) * layer.info.width + ix] == 100;
    }
  return reach ? static_cast<double>(seen) / static_cast<double>(reach) : 0.0;
}

bool trigger(const std::string& service) {
  std_srvs::Trigger t;
  return ros::service::call(service, t) && t.response.success;
}

// After ~pause the simulated robot takes no image and drives nowhere for 3 s (the command under
// way may end first); after ~start it goes on.
bool pause_holds(Heard& h) {
  const auto moves = [&] {
    std::lock_guard<std::mutex> lock(h.m);
    return std::pair<int, double>(h.sim_status.value("images", 0),
                                  h.sim_status.value("distance_m", 0.0));
  };
  const auto now = [&h](double& into) {
    std::lock_guard<std::mutex> lock(h.m);
    into = ros::Time::now().toSec();
  };
  now(h.pause_from_s);
  if (!trigger("/gridnbv/pause")) return false;
  std::this_thread::sleep_for(std::chrono::seconds(1));
  const auto held = moves();
  std::this_thread::sleep_for(std::chrono::seconds(3));
  if (moves() != held) return false;
  if (!trigger("/gridnbv/start")) return false;
  now(h.pause_to_s);
  for (int i = 0; i < 100 && moves() == held; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  return moves() != held;
}

// A second mission, stopped by ~stop after five images: it ends "stopped", and the node exits 3.
// kFreeRunning: the scanner sends an image every 0.3 s unasked and odometry comes as
// nav_msgs/Odometry (~scan_service "", ~odom_topic); kTopicGoals: no move_base, goals as
// geometry_msgs/PoseStamped on ~goal_topic only (~move_base_action "").
enum class Variant { kStop, kFreeRunning, kTopicGoals };

void stop_run(Heard& h, const std::string& out, const std::string& world, Variant v) {
  {
    std::lock_guard<std::mutex> lock(h.m);
    h.status = nlohmann::json::object(), h.sim_status = nlohmann::json::object();
  }
  const std::string tag = v == Variant::kFreeRunning  ? "free_"
                          : v == Variant::kTopicGoals ? "topic_"
                                                      : "stop_";
  std::vector<std::string> sim_args = {GRIDNBV_SIM_NODE_PATH, "__name:=gridnbv_sim",
                                       "_world:=" + world},
                           node_args = {GRIDNBV_NODE_PATH, "__name:=gridnbv",
                                        "_out:=" + out + "/" + tag + "out"};
  std::string how;
  if (v == Variant::kFreeRunning) {
    sim_args.push_back("_scan_period_s:=0.3");
    node_args.insert(node_args.end(), {"_scan_service:=", "_odom_topic:=odom"});
    how = " (free-running scanner, nav_msgs/Odometry)";
  } else if (v == Variant::kTopicGoals) {  // the parameters of the runs before stay on the master
    sim_args.insert(sim_args.end(), {"_scan_period_s:=0", "_goal_topic:=/gridnbv/goal"});
    node_args.insert(node_args.end(),
                     {"_scan_service:=rosi/scan", "_odom_topic:=", "_move_base_action:="});
    how = " (goals on a topic, no move_base)";
  }
  Child sim("gridnbv_sim_node", sim_args, out + "/" + tag + "sim_node.log");
  Child node("gridnbv_node", node_args, out + "/" + tag + "node.log");
  const auto field = [&](const char* k) {  // the node's status
    std::lock_guard<std::mutex> lock(h.m);
    return std::string(k) == "state" ? h.status.value("state", "")
                                     : std::to_string(h.status.value("scans", 0));
  };
  for (int i = 0; i < 600 && std::stoi(field("scans")) < 5 && node.running(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  check(trigger("/gridnbv/stop"), "~stop answers");
  for (int i = 0; i < 600 && field("state") != "stopped" && node.running(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const std::string images = field("scans");
  check(field("state") == "stopped",
        "~stop ends the mission as stopped, after " + images + " images" + how);
  const int st = node.stop();
  check(WIFEXITED(st) && WEXITSTATUS(st) == 3, "gridnbv_node exits 3 when stopped" + how);
  check(fs::exists(out + "/" + tag + "out/trajectory.tum"),
        "a stopped mission writes its files" + how);
  std::lock_guard<std::mutex> lock(h.m);
  check(h.sim_status.value("collisions", -1) == 0, "no collision" + how);
  char drove[96];
  std::snprintf(drove, sizeof drove, "the robot drove %.1f m",
                h.sim_status.value("distance_m", 0.0));
  check(h.sim_status.value("distance_m", 0.0) > 0.5, drove + how);
}

int run(int argc, char** argv) {
  std::string out = "ros-check", world = "builtin:lab";
  double min_floor = 0.90, timeout_s = 1200.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--out")
      out = v;
    else if (k == "--world")
      world = v;
    else if (k == "--min-floor")
      min_floor = std::stod(v);
    else if (k == "--timeout-s")
      timeout_s = std::stod(v);
    else
      throw std::runtime_error("unknown option " + k);
  }
  fs::remove_all(out);
  fs::create_directories(out);
  out = fs::absolute(out).string();
  const int port = free_port();
  const std::string master = "http://127.0.0.1:" + std::to_string(port);
  setenv("ROS_MASTER_URI", master.c_str(), 1);
  setenv("ROS_IP", "127.0.0.1", 1);
  setenv("ROS_HOME", (out + "/ros_home").c_str(), 1);
  setenv("ROS_LOG_DIR", (out + "/ros_log").c_str(), 1);
  std::printf("rosmaster at %s, output in %s\n", master.c_str(), out.c_str());

  Child core("rosmaster", {"rosmaster", "--core", "-p", std::to_string(port)},
             out + "/rosmaster.log");
  int ac = 1;
  char name[] = "gridnbv_ros_check";
  char* av[] = {name, nullptr};
  ros::init(ac, av, "gridnbv_ros_check", ros::init_options::NoSigintHandler);
  for (int i = 0; i < 100 && !ros::master::check(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  if (!ros::master::check())
    throw std::runtime_error("rosmaster did not start: " + out + "/rosmaster.log");

  Heard h;
  h.bag.open(out + "/mission.bag", rosbag::bagmode::Write);
  ros::NodeHandle nh;
  std::vector<ros::Subscriber> subs;
  for (const std::string t : {"/rosi/points", "/tf", "/tf_static"})
    subs.push_back(nh.subscribe<topic_tools::ShapeShifter>(
        t, 100,
        [&h, t](const ros::MessageEvent<topic_tools::ShapeShifter const>& e) { record(h, t, e); }));
  subs.push_back(nh.subscribe<topic_tools::ShapeShifter>(
      "/gridnbv/goal", 100, [&h](const ros::MessageEvent<topic_tools::ShapeShifter const>& e) {
        std::lock_guard<std::mutex> lock(h.m);
        if (h.recording) h.goal_s.push_back(e.getReceiptTime().toSec());
      }));
  const auto json_of = [&](const std::string& topic, nlohmann::json& into) {
    subs.push_back(
        nh.subscribe<std_msgs::String>(topic, 10, [&](const std_msgs::String::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(h.m);
          into = nlohmann::json::parse(m->data);
        }));
  };
  json_of("/gridnbv/status", h.status);
  json_of("/gridnbv_sim/status", h.sim_status);
  keep_latest(nh, subs, h, "/gridnbv/layers/explored", h.explored);
  keep_latest(nh, subs, h, "/gridnbv/map", h.map);
  keep_latest(nh, subs, h, "/gridnbv/path", h.path);
  keep_latest(nh, subs, h, "/gridnbv/model", h.model);
  subs.push_back(nh.subscribe<visualization_msgs::MarkerArray>(
      "/gridnbv/markers", 1, [&](const visualization_msgs::MarkerArray::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(h.m);
        std::size_t doors = 0, regions = 0;
        for (const auto& k : m->markers) {
          if (k.action != visualization_msgs::Marker::ADD) continue;
          h.marker_ns.insert(k.ns);
          doors += k.ns == "doors", regions += k.ns == "regions";
          if (k.ns == "frontiers") h.frontier_points = std::max(h.frontier_points, k.points.size());
        }
        h.doors = doors, h.regions = regions;  // the last message: the end of the mission
      }));
  ros::AsyncSpinner spinner(2);
  spinner.start();

  Child sim("gridnbv_sim_node",
            {GRIDNBV_SIM_NODE_PATH, "__name:=gridnbv_sim", "_world:=" + world, "_seed:=1"},
            out + "/gridnbv_sim_node.log");
  // The recorder hears the sim before the first image is asked for (subs[0]: the clouds).
  for (int i = 0; i < 300 && subs[0].getNumPublishers() == 0 && sim.running(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  Child node("gridnbv_node", {GRIDNBV_NODE_PATH, "__name:=gridnbv", "_out:=" + out + "/node"},
             out + "/gridnbv_node.log");
  const auto t0 = std::chrono::steady_clock::now();
  std::string state;
  bool paused = false;
  while (true) {
    int scans = 0;
    {
      std::lock_guard<std::mutex> lock(h.m);
      state = h.status.value("state", "");
      scans = h.sim_status.value("images", 0);
    }
    if (!paused && scans >= 10) {  // ~pause holds the robot; ~start lets it go on
      paused = true;
      check(pause_holds(h), "~pause holds the robot, ~start resumes");
    }
    if (state == "finished" || state == "ended" || state == "stopped" || state == "failed") break;
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (el > timeout_s || !sim.running() || !node.running()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  // The final messages (published before the status, on other connections): up to 10 s.
  for (int i = 0; i < 100; ++i) {
    {
      std::lock_guard<std::mutex> lock(h.m);
      const int n = h.status.value("scans", -1);
      if (h.path && static_cast<int>(h.path->poses.size()) == n && h.model && h.explored &&
          static_cast<int>(h.clouds) == n && h.sim_status.value("images", -1) == n)
        break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  const double mission_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::unique_lock<std::mutex> lock(h.m);
  std::printf("status: %s\nsim: %s\n%.0f s through ROS\n", h.status.dump().c_str(),
              h.sim_status.dump().c_str(), mission_s);
  check(state == "finished", "the mission finished (state '" + state + "', reason '" +
                                 h.status.value("reason", "") + "')");
  const gridnbv::Config c;
  const gridnbv::World w = gridnbv::load_world(world, c.world_load());
  const gridnbv::RayCaster rc(w.mesh);
  const gridnbv::CoverageReference ref(w, rc, *gridnbv::interior_start(w, rc), c.coverage());
  const double floor = h.explored ? floor_coverage(*h.explored, ref) : 0.0;
  char line[160];
  std::snprintf(line, sizeof line, "floor explored %.1f %% of %.1f m2 (at least %.0f %%)",
                100 * floor, ref.reachable_floor_m2(), 100 * min_floor);
  check(floor >= min_floor, line);
  std::size_t free = 0, occupied = 0;
  if (h.map)
    for (const auto v : h.map->data) free += v == 0, occupied += v == 100;
  check(h.map && h.map->header.frame_id == "map" && free > 0 && occupied > 0,
        "map: " + std::to_string(free) + " free and " + std::to_string(occupied) +
            " occupied cells in frame map");
  const int scans = h.status.value("scans", 0);
  check(h.path && static_cast<int>(h.path->poses.size()) == scans,
        "path: " + std::to_string(h.path ? h.path->poses.size() : 0) + " poses for " +
            std::to_string(scans) + " images");
  const std::size_t model = h.model ? std::size_t{h.model->width} * h.model->height : 0;
  check(model >= 10000, "model: " + std::to_string(model) + " points");
  for (const char* ns : {"robot", "next_view", "doors", "regions", "frontiers"})
    check(h.marker_ns.count(ns) > 0, std::string("markers: namespace ") + ns);
  check(h.doors >= 1 && h.regions >= 1, "markers: " + std::to_string(h.doors) + " doors, " +
                                            std::to_string(h.regions) + " region labels");
  check(h.sim_status.value("collisions", -1) == 0,
        "no collision (" + std::to_string(h.sim_status.value("collisions", -1)) + ")");
  check(static_cast<int>(h.clouds) == scans,
        "bag: " + std::to_string(h.clouds) + " depth images recorded");
  for (const char* f : {"map.yaml", "map.pgm", "trajectory.tum", "model.ply"})
    check(fs::exists(out + "/node/" + f), std::string("node output ") + f);
  h.recording = false;
  h.bag.close();
  const std::vector<double> lat = image_to_goal_s(h);
  if (!lat.empty())
    std::snprintf(line, sizeof line,
                  "latency, PointCloud2 in to goal out: median %.3f s, 95th percentile %.3f s, "
                  "max %.3f s over %zu images",
                  lat[lat.size() / 2], lat[std::min(lat.size() - 1, lat.size() * 95 / 100)],
                  lat.back(), lat.size());
  check(lat.size() + 1 >= static_cast<std::size_t>(scans) / 2,
        lat.empty() ? std::string("latency: no goal after any image") : std::string(line));
  const double node_m2 = h.status.value("explored_m2", 0.0);
  lock.unlock();
  const int node_exit = node.stop();
  sim.stop();
  check(WIFEXITED(node_exit) && WEXITSTATUS(node_exit) == 0,
        "gridnbv_node exits 0 after a finished mission");

  // The bag as a real robot's log: the grid from its clouds and TF.
  const std::string cmd = std::string(GRIDNBV_CLI_PATH) + " grid --bag " + out +
                          "/mission.bag --cloud-topic /rosi/points --tf --out " + out +
                          "/bag_grid > " + out + "/bag_grid.log 2>&1";
  check(std::system(cmd.c_str()) == 0, "gridnbv grid --bag (" + out + "/bag_grid.log)");
  std::ifstream gj(out + "/bag_grid/grid.json");
  const double bag_m2 = gj ? nlohmann::json::parse(gj).value("explored_m2", 0.0) : 0.0;
  std::snprintf(line, sizeof line, "grid --bag explored %.1f m2, the node %.1f m2", bag_m2,
                node_m2);
  check(bag_m2 > 0.9 * node_m2 && bag_m2 < 1.1 * node_m2, line);
  replay_check(out, scans, node_m2);
  stop_run(h, out, world, Variant::kStop);
  stop_run(h, out, world, Variant::kFreeRunning);
  stop_run(h, out, world, Variant::kTopicGoals);
  ros::shutdown();
  return g_failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gridnbv_ros_check: %s\n", e.what());
    return 1;
  }
}
