#include "gridnbv/exploration/explorer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>

#include "gridnbv/core/error.hpp"
#include "gridnbv/core/random.hpp"
#include "gridnbv/grid/cell_groups.hpp"
#include "gridnbv/planning/frontier.hpp"

namespace gridnbv {

const char* to_string(Mode m) {
  switch (m) {
    case Mode::kMakeFirstScan:
      return "MakeFirstScan";
    case Mode::kFastRoomScan:
      return "FastRoomScan";
    case Mode::kExploreRoom:
      return "ExploreRoom";
    case Mode::kExploreFloor:
      return "ExploreFloor";
    case Mode::kFindNewRoom:
      return "FindNewRoom";
    case Mode::kFinished:
      return "Finished";
    case Mode::kFrontier:
      return "Frontier";
    case Mode::kVolumetric:
      return "Volumetric";
  }
  return "?";
}

void ExplorerSettings::validate() const {
  auto bad = [](const std::string& m) { throw Error("explorer", m); };
  if (fast_room_scan_images < 1 || fast_room_scan_images > 36)
    bad("fast_room_scan_images must lie in [1, 36]");
  if (!(intermediate_scan_m > 0)) bad("intermediate_scan_m must be > 0");
  if (max_steps < 1) bad("max_steps must be >= 1");
  if (stall_views < 1) bad("stall_views must be >= 1");
  if (finish_stall_views < stall_views) bad("finish_stall_views must be >= stall_views");
  if (!(min_gain_m2 >= 0) || !(min_quality >= 0)) bad("min_gain_m2 and min_quality must be >= 0");
  if (!(registration_scan_m > 0)) bad("registration_scan_m must be > 0");
  if (!(look_back_drift_m >= 0)) bad("look_back_drift_m must be >= 0");
  if (!(door_clearance_m > 0)) bad("door_clearance_m must be > 0");
  if (!(min_view_spacing_m >= 0 && min_view_spacing_m <= 10))
    bad("min_view_spacing_m must lie in [0, 10]");
}

namespace {

std::string fmt_xy(const Vec2& p) {
  std::ostringstream o;
  o.precision(3);
  o << "(" << p.x() << ", " << p.y() << ")";
  return o.str();
}

// The drivable cell nearest to p within r (spiral by rings), if any.
std::optional<Vec2> snap_drivable(const NavGrid& g, const Vec2& p, double r) {
  const auto c = g.cell_of(p);
  if (!c) return std::nullopt;
  const int rr = static_cast<int>(std::ceil(r / g.cell_m()));
  double best = 1e18;
  std::optional<Vec2> out;
  for (int dy = -rr; dy <= rr; ++dy)
    for (int dx = -rr; dx <= rr; ++dx) {
      if (!g.is_drivable(c->x() + dx, c->y() + dy)) continue;
      const double d = dx * dx + dy * dy;
      if (d < best && d <= rr * rr) best = d, out = g.cell_center(c->x() + dx, c->y() + dy);
    }
  return out;
}

bool near_any(const std::vector<Vec2>& list, const Vec2& p, double r) {
  return std::any_of(list.begin(), list.end(), [&](const Vec2& q) { return (q - p).norm() < r; });
}

// Adds the scope's wall-clock time to `acc` (the planning compute of a mission).
class Stopwatch {
 public:
  explicit Stopwatch(double& acc) : acc_(acc), t0_(std::chrono::steady_clock::now()) {}
  ~Stopwatch() {
    acc_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }
  Stopwatch(const Stopwatch&) = delete;
  Stopwatch& operator=(const Stopwatch&) = delete;

 private:
  double& acc_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace

Explorer::Explorer(Robot& robot, const Config& config)
    : robot_(robot), c_(config), s_(config.explorer), grid_(config.grid) {
  s_.validate();
  c_.validate();
  if (s_.pose_source == PoseSource::kGroundTruth && !robot_.ground_truth())
    throw Error("explorer",
                "pose_source ground_truth needs a simulated robot; use registration on a real one");
  if (s_.pose_source == PoseSource::kRegistration)
    localizer_ = std::make_unique<ScanLocalizer>(c_.registration, robot_.T_base_sensor());
  if (s_.planner == PlannerKind::kVolumetric)
    volume_ = std::make_unique<VolumetricMap>(c_.volumetric, c_.grid.floor_z_m,
                                              robot_.T_base_sensor().translation().z());
}

std::vector<PointCloud> Explorer::clouds() const {
  std::vector<PointCloud> out(sensor_clouds_.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = sensor_clouds_[i];
    out[i].transform(to_iso3(poses_[i], c_.grid.floor_z_m) * robot_.T_base_sensor());
  }
  return out;
}

// After a loop closure moved earlier images: the map again from every image at its new pose, so
// the grid stays consistent with the model (issue 6).
void Explorer::rebuild_grid() {
  const Vec2 lo = grid_.origin(), hi = lo + Vec2(grid_.width(), grid_.height()) * grid_.cell_m();
  grid_.clear();
  if (hi.x() > lo.x()) grid_.cover(lo, hi);  // one allocation, not one per image
  for (std::size_t i = 0; i < sensor_clouds_.size(); ++i) {
    PointCloud w = sensor_clouds_[i];
    w.transform(to_iso3(poses_[i], c_.grid.floor_z_m) * robot_.T_base_sensor());
    grid_.insert(w);
    std::vector<Vec2> cr;
    const Iso3 T = to_iso3(poses_[i]);
    for (const auto& b : crossings_base_[i]) cr.push_back((T * Vec3(b.x(), b.y(), 0.0)).head<2>());
    grid_.mark_void(cr);
  }
  grid_.mark_unseen(unseen_marks_);
  if (volume_) {
    volume_->clear();
    for (std::size_t i = 0; i < sensor_clouds_.size(); ++i) {
      const Iso3 T = to_iso3(poses_[i], c_.grid.floor_z_m) * robot_.T_base_sensor();
      volume_->insert(sensor_clouds_[i], T);
      if (i < sensor_misses_.size()) volume_->insert(sensor_misses_[i], T);
    }
  }
  ++r_.map_rebuilds;
}

Pose2 Explorer::estimate() const {
  return s_.pose_source == PoseSource::kGroundTruth ? *robot_.ground_truth() : robot_.odometry();
}

void Explorer::event(Mode mode, const std::string& type, const std::string& detail) {
  r_.events.push_back({step_, robot_.clock_s(), to_string(mode), type, detail});
}

double Explorer::scan(Mode mode, const NbvDecision* d,
                      const std::function<void(const StepView&)>& cb) {
  DepthImage img = robot_.take_depth_image();
  if (robot_.ground_truth()) r_.truth.push_back(*robot_.ground_truth());
  LocalizeResult loc;
  if (localizer_) {
    // Sec. I: the image registered against the earlier ones it overlaps; the robot's frame follows.
    loc = localizer_->add(img.cloud, robot_.odometry());
    robot_.set_pose_estimate(loc.pose);
    localizer_->odometry_reset(loc.pose);  // the next increment starts from the corrected pose
    if (!loc.detail.empty()) event(mode, "registration", loc.detail);
    if (loc.registrations == 0 && r_.scans > 0)
      event(mode, "registration",
            "no registration accepted (" +
                (loc.failure.empty() ? std::string("no overlapping image") : loc.failure) +
                "): odometry only");
  }
  const Pose2 est = estimate();
  img.T_world_sensor = to_iso3(est, c_.grid.floor_z_m) * robot_.T_base_sensor();
  if (volume_) {
    volume_->insert(img.cloud, img.T_world_sensor);
    if (localizer_) {  // kept for rebuilds after loop closures
      PointCloud misses;
      misses.returned.clear();
      for (std::size_t i = 0; i < img.cloud.size(); ++i)
        if (!img.cloud.is_return(i)) misses.points.push_back(img.cloud.points[i]);
      misses.returned.assign(misses.points.size(), 0);
      sensor_misses_.push_back(std::move(misses));
    }
  }
  // Keep the returns only: they are the model; the no-return share is read before.
  PointCloud world;
  world.points.reserve(img.cloud.count_returns());
  const Eigen::Isometry3f T = img.T_world_sensor.cast<float>();
  // A no-return (kept at max range along its beam) that went below the floor level crossed it
  // where no floor was: that cell was looked at and holds nothing to see.
  std::vector<Vec2> crossings;
  const Vec3f origin = T.translation();
  const float floor_z = static_cast<float>(c_.grid.floor_z_m) - 0.05f;
  for (std::size_t i = 0; i < img.cloud.size(); ++i) {
    const Vec3f p = T * img.cloud.points[i];
    if (img.cloud.is_return(i)) {
      world.points.push_back(p);
    } else if (p.z() < floor_z && origin.z() > floor_z) {
      const float t = (floor_z - origin.z()) / (p.z() - origin.z());
      crossings.push_back((origin + t * (p - origin)).head<2>().cast<double>());
    }
  }
  // Kept for rebuilding the map: the returns in the sensor frame, the crossings in the base frame.
  {
    PointCloud own;
    own.points.reserve(world.size());
    for (std::size_t i = 0; i < img.cloud.size(); ++i)
      if (img.cloud.is_return(i)) own.points.push_back(img.cloud.points[i]);
    sensor_clouds_.push_back(std::move(own));
    std::vector<Vec2> base;
    const Iso3 Tinv = to_iso3(est).inverse();
    for (const auto& c : crossings) base.push_back((Tinv * Vec3(c.x(), c.y(), 0.0)).head<2>());
    crossings_base_.push_back(std::move(base));
    poses_.push_back(est);
  }
  std::size_t newly = 0;
  if (localizer_ && loc.rebuild) {
    const std::size_t before = grid_.count_explored();
    poses_ = localizer_->poses();
    rebuild_grid();
    newly = grid_.count_explored() > before ? grid_.count_explored() - before : 0;
    std::ostringstream m;
    m << "loop closed: earlier poses moved up to " << loc.max_change_m << " m, map rebuilt from "
      << poses_.size() << " images";
    event(mode, "loop", m.str());
  } else {
    if (localizer_) poses_ = localizer_->poses();
    newly = grid_.insert(world).cells_newly_explored;
    grid_.mark_void(crossings);
  }
  ++r_.scans;
  if (r_.modes.empty() || r_.modes.back().mode != to_string(mode))
    r_.modes.push_back({to_string(mode), 0});
  ++r_.modes.back().scans;
  if (!r_.regions.empty()) ++r_.regions.back().scans;
  r_.trajectory.push_back(est);
  r_.trajectory_t.push_back(robot_.clock_s());
  since_scan_m_ = 0.0;
  std::ostringstream o;
  o << "depth image " << r_.scans << " at " << fmt_xy({est.x, est.y}) << " heading "
    << rad2deg(est.yaw) << " deg, "
    << (1.0 - static_cast<double>(img.cloud.count_returns()) /
                  std::max<std::size_t>(1, img.cloud.size())) *
           100
    << "% no-returns";
  const double gain_m2 = static_cast<double>(newly) * grid_.cell_m() * grid_.cell_m();
  o << ", +" << gain_m2 << " m2 explored";
  if (!looking_back_)
    stall_all_ = gain_m2 < s_.min_gain_m2 ? stall_all_ + 1 : 0;  // a view back is for the pose
  event(mode, "scan", o.str());
  last_no_return_.push_back(img.no_return_share());
  last_world_ = std::move(world);
  if (cb) cb({step_, mode, grid_, last_world_, d, r_, est});
  // Beyond the paper: RoSi sees the half-space ahead, and in a corridor that holds little along
  // it (a door jamb's face); the view back holds the doors and the end wall passed, seen before.
  // The turn on the spot keeps the two positions one (the odometry edge between them is tight).
  if (localizer_ && s_.look_back_drift_m > 0 && loc.drift_m > s_.look_back_drift_m &&
      !looking_back_ && mode != Mode::kFastRoomScan) {
    std::ostringstream why;
    why.precision(3);
    why << "position rests on odometry (drift " << loc.drift_m << " m): one image turned around";
    event(mode, "localization", why.str());
    const MoveResult turned = robot_.turn_to(wrap_angle(est.yaw + std::numbers::pi));
    if (!turned.ok) {  // a robot that cannot turn here goes on without the view back
      if (turned.collision) ++r_.collisions;
      event(mode, turned.collision ? "collision" : "localization",
            "no view back: " + turned.reason);
      return gain_m2;
    }
    looking_back_ = true;  // the image back neither looks back again nor counts as a stalled view
    const double back = scan(mode, nullptr, cb);
    looking_back_ = false;
    return gain_m2 + back;
  }
  return gain_m2;
}

bool Explorer::drive(const std::vector<Vec2>& waypoints, double heading, Mode mode,
                     const std::function<void(const StepView&)>& cb) {
  const Vec2 here(estimate().x, estimate().y);
  // A path planned from elsewhere would be driven blind from here to its start.
  if (!waypoints.empty() && (waypoints.front() - here).norm() > 2.0 * grid_.cell_m())
    throw Error("explorer", "internal: a path starts " +
                                std::to_string((waypoints.front() - here).norm()) +
                                " m from the robot (planned from a stale pose)");
  std::vector<Vec2> leg = {waypoints.empty() ? here : waypoints.front()};
  const bool localised = s_.pose_source == PoseSource::kGroundTruth;
  auto follow = [&](const std::vector<Vec2>& pts, double yaw) {
    const MoveResult m = robot_.follow(pts, yaw);
    r_.path_length_m += m.distance_m;
    since_scan_m_ += m.distance_m;
    if (localised) robot_.set_pose_estimate(*robot_.ground_truth());
    if (m.collision) {
      ++r_.collisions;
      event(mode, "collision", m.reason);
    }
    return m.ok;
  };
  // With a localisation (ground truth in simulation) the robot knows where it is while driving:
  // legs are cut into pieces of at most a metre, each started from the corrected pose, so the
  // drift of one piece stays small. On odometry alone the legs are driven whole.
  auto go = [&](const std::vector<Vec2>& pts, double yaw) {
    if (!localised) return follow(pts, yaw);
    for (std::size_t i = 1; i < pts.size(); ++i) {
      const Vec2 a = pts[i - 1], b = pts[i];
      const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 1.0)));
      const double leg_yaw = std::atan2(b.y() - a.y(), b.x() - a.x());
      for (int k = 1; k <= n; ++k) {
        const Pose2 at = estimate();
        if (!follow({Vec2(at.x, at.y), a + (b - a) * (static_cast<double>(k) / n)}, leg_yaw))
          return false;
      }
    }
    robot_.turn_to(yaw);
    robot_.set_pose_estimate(*robot_.ground_truth());
    return true;
  };
  // With registration the pose is corrected at scans only: drives are cut more often.
  const double every_m = localizer_ ? std::min(s_.intermediate_scan_m, s_.registration_scan_m)
                                    : s_.intermediate_scan_m;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    Vec2 from = leg.back();
    const Vec2 to = waypoints[i];
    // A long drive is cut by an intermediate scan (relocalisation, Sec. V-C).
    while (since_scan_m_ + (to - from).norm() > every_m) {
      const double rest = every_m - since_scan_m_;
      const Vec2 cut = from + (to - from).normalized() * rest;
      const double yaw = std::atan2(to.y() - from.y(), to.x() - from.x());
      leg.push_back(cut);
      if (!go(leg, yaw)) return false;
      event(mode, "intermediate", "scan on the way after " + std::to_string(every_m) + " m");
      scan(mode, nullptr, cb);
      from = cut;
      leg = {cut};
    }
    leg.push_back(to);
  }
  return go(leg, heading);
}

void Explorer::fast_room_scan(bool first_taken, const std::function<void(const StepView&)>& cb) {
  const int n = s_.fast_room_scan_images;
  const double yaw0 = estimate().yaw;
  if (!first_taken) last_no_return_.clear();
  r_.regions.push_back({RegionType::kRoom, {estimate().x, estimate().y}, 0.0, first_taken ? 1 : 0});
  for (int k = first_taken ? 1 : 0; k < n; ++k) {
    if (k > 0) {
      robot_.turn_to(wrap_angle(yaw0 + 2 * std::numbers::pi * k / n));
      if (s_.pose_source == PoseSource::kGroundTruth)
        robot_.set_pose_estimate(*robot_.ground_truth());
    }
    scan(Mode::kFastRoomScan, nullptr, cb);
  }
  // Room or floor from the ring's no-return share (Sec. IV).
  double share = 0.0;
  const std::size_t m = std::min<std::size_t>(last_no_return_.size(), static_cast<std::size_t>(n));
  for (std::size_t i = last_no_return_.size() - m; i < last_no_return_.size(); ++i)
    share += last_no_return_[i];
  share /= std::max<std::size_t>(1, m);
  region_ = share > c_.regions.floor_no_return_share ? RegionType::kFloor : RegionType::kRoom;
  r_.regions.back().type = region_;
  r_.regions.back().no_return_share = share;
  event(
      Mode::kFastRoomScan, "region",
      std::string("a ") + to_string(region_) + ": " + std::to_string(share * 100) + "% no-returns");
  last_no_return_.clear();
}

bool Explorer::find_new_room(const std::function<void(const StepView&)>& cb) {
  std::optional<Stopwatch> deciding(std::in_place, r_.planning_s);
  const auto doors = find_doors(grid_, c_.doors);
  r_.doors_found = std::max<int>(r_.doors_found, static_cast<int>(doors.size()));
  const Pose2 est = estimate();
  const PathField field(grid_, {est.x, est.y});
  struct Option {
    Vec2 approach, cross;
    double facing, cost;
    Vec2 center;
  };
  std::vector<Option> options;
  // A door leads to a new room when the region on one side holds a spot the robot scanned from
  // and the region on the other side holds none (or is still unknown): rooms are entered once.
  const RegionMap regions = segment_regions(grid_, doors);
  auto label_beyond = [&](const GridDoor& d, double side) {
    for (double off = 0.5 * d.depth_m + 2 * grid_.cell_m(); off <= s_.door_clearance_m + 0.5;
         off += grid_.cell_m()) {
      const auto c = grid_.cell_of(d.center + d.normal * side * off);
      if (c && regions.at(c->x(), c->y()) >= 0) return regions.at(c->x(), c->y());
    }
    return -1;
  };
  auto visited = [&](int label) {
    if (label < 0) return false;
    for (const auto& p : r_.trajectory) {
      const auto c = grid_.cell_of({p.x, p.y});
      if (c && regions.at(c->x(), c->y()) == label) return true;
    }
    return false;
  };
  for (const auto& d : doors) {
    if (near_any(crossed_doors_, d.center, 0.4) || near_any(failed_doors_, d.center, 0.4)) continue;
    const bool va = visited(label_beyond(d, -1.0)), vb = visited(label_beyond(d, 1.0));
    if (va == vb) continue;
    const double side = va ? -1.0 : 1.0;  // the visited side: approach from there
    const Vec2 a = d.center + d.normal * side * s_.door_clearance_m;
    const auto snapped = snap_drivable(grid_, a, 0.4);
    if (!snapped) continue;
    const auto cell = grid_.cell_of(*snapped);
    const double cost = field.distance(cell->x(), cell->y());
    if (!std::isfinite(cost)) continue;
    const Vec2 n = -d.normal * side;
    options.push_back(
        {*snapped, d.center + n * s_.door_clearance_m, std::atan2(n.y(), n.x()), cost, d.center});
  }
  std::sort(options.begin(), options.end(),
            [](const Option& a, const Option& b) { return a.cost < b.cost; });
  deciding.reset();
  for (const Option& o : options) {
    ++step_;
    event(Mode::kFindNewRoom, "door", "approaching the open door at " + fmt_xy(o.center));
    // From where the robot is now (an earlier attempt may have moved it).
    const Pose2 now = estimate();
    const PathResult to_door = plan_path(grid_, PathField(grid_, {now.x, now.y}), o.approach);
    if (!to_door.reachable || !drive(to_door.waypoints, o.facing, Mode::kFindNewRoom, cb)) {
      if (r_.collisions > 0) return false;
      failed_doors_.push_back(o.center);
      continue;
    }
    scan(Mode::kFindNewRoom, nullptr, cb);  // look through the door
    const Pose2 at = estimate();
    const PathField from_door(grid_, {at.x, at.y});
    const auto beyond = snap_drivable(grid_, o.cross, 0.4);
    const PathResult cross = beyond ? plan_path(grid_, from_door, *beyond) : PathResult{};
    if (!cross.reachable) {
      event(Mode::kFindNewRoom, "door",
            "cannot cross the door at " + fmt_xy(o.center) + ": the far side is not drivable");
      failed_doors_.push_back(o.center);
      continue;
    }
    if (!drive(cross.waypoints, o.facing, Mode::kFindNewRoom, cb)) return false;
    crossed_doors_.push_back(o.center);
    event(Mode::kFindNewRoom, "door", "crossed the door at " + fmt_xy(o.center));
    fast_room_scan(false, cb);
    return true;
  }
  return false;
}

void Explorer::explain_leftovers() {
  const auto doors = find_doors(grid_, c_.doors);
  for (const auto& d : doors) {
    std::string reason = near_any(crossed_doors_, d.center, 0.4)
                             ? "crossed, the room beyond explored"
                         : near_any(failed_doors_, d.center, 0.4)
                             ? "the far side is not drivable (step, obstacle or too narrow)"
                         : !d.open() ? "both sides explored"
                                     : "unreachable from the robot";
    r_.leftovers.push_back(
        {"door at " + fmt_xy(d.center) + (d.has_lintel ? "" : " (no lintel)"), reason});
  }
  // Frontiers (is_frontier_cell: explored ground next to unknown floor), grouped.
  const Pose2 est = estimate();
  const PathField field(grid_, {est.x, est.y});
  // (The grid's border row stays out: its neighbours are off the grid.)
  auto frontier = [&](int x, int y) {
    return x >= 1 && y >= 1 && x + 1 < grid_.width() && y + 1 < grid_.height() &&
           is_frontier_cell(grid_, x, y);
  };
  struct Cluster {
    std::size_t cells = 0;
    Vec2 sum = Vec2::Zero();
    bool reachable = false, step = false;
  };
  std::vector<Cluster> clusters;
  for (const CellGroup& g : cell_groups(grid_, frontier)) {
    if (g.size() < 20) continue;
    Cluster c;
    c.cells = g.size();
    for (const auto& p : g) {
      c.sum += grid_.cell_center(p.x(), p.y());
      for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
          c.reachable = c.reachable || field.reachable(p.x() + dx, p.y() + dy);
          c.step = c.step || grid_.is_step(p.x() + dx, p.y() + dy);
        }
    }
    clusters.push_back(c);
  }
  std::sort(clusters.begin(), clusters.end(),
            [](const Cluster& a, const Cluster& b) { return a.cells > b.cells; });
  const double cell2 = grid_.cell_m() * grid_.cell_m();
  for (std::size_t i = 0; i < clusters.size() && i < 20; ++i) {
    const auto& c = clusters[i];
    std::ostringstream o;
    o.precision(3);
    o << "frontier at " << fmt_xy(c.sum / static_cast<double>(c.cells)) << ", " << c.cells * cell2
      << " m2";
    const char* why_left =
        s_.planner == PlannerKind::kFrontier
            ? "reachable, but blacklisted (its images added little) or below min_frontier_size_m"
        : s_.planner == PlannerKind::kVolumetric
            ? "reachable, but no sampled view saw min_gain_voxels unknown voxels"
            : "reachable, but no view from there rates above min_quality";
    r_.leftovers.push_back({o.str(), c.reachable ? why_left
                                     : c.step    ? "behind a step (not drivable)"
                                                 : "unreachable (no drivable path)"});
  }
  if (clusters.size() > 20)
    r_.leftovers.push_back(
        {std::to_string(clusters.size() - 20) + " smaller frontiers", "not listed"});
}

void Explorer::run_strand(const std::function<void(const StepView&)>& cb) {
  fast_room_scan(true, cb);
  int stall = 0;  // low-gain views in a row in this region
  bool ended = false;
  while (step_ < s_.max_steps) {
    ++step_;
    const Mode mode = region_ == RegionType::kFloor ? Mode::kExploreFloor : Mode::kExploreRoom;
    Pose2 est = estimate();
    ++r_.decisions;
    std::optional<Stopwatch> deciding(std::in_place, r_.planning_s);
    // Explore the region the robot is in (Sec. IV: room by room), bounded by walls and doors.
    const auto doors = find_doors(grid_, c_.doors);
    const RegionMap regions = segment_regions(grid_, doors);
    int here = -1;
    // Stopped at the edge of a doorway, the robot stands on the door's barrier: its region is
    // then the side it is on (without a region, the views of every region would be open to it,
    // and a room would be explored as a part of the corridor, its door never taken as one).
    if (const auto cell = grid_.cell_of({est.x, est.y}))
      here = region_near(regions, cell->x(), cell->y(),
                         static_cast<int>(std::ceil(0.5 / grid_.cell_m())));
    // No view twice from the same spot: a view whose unknown cells stay unknown (hidden in 3D)
    // would otherwise be taken again and again.
    const auto fresh = [&](const Eigen::Vector2i& c) {
      const Vec2 p = grid_.cell_center(c.x(), c.y());
      return std::none_of(r_.trajectory.begin(), r_.trajectory.end(), [&](const Pose2& q) {
        return (Vec2(q.x, q.y) - p).norm() < s_.min_view_spacing_m;
      });
    };
    const auto in_region = [&](const Eigen::Vector2i& c) {
      return fresh(c) && (here < 0 || regions.at(c.x(), c.y()) == here);
    };
    NbvDecision d = decide_next_view(grid_, est, region_, c_.planner, in_region);
    bool good = d.path.reachable && d.rating.ranked.front().quality >= s_.min_quality &&
                stall < s_.stall_views;
    deciding.reset();
    if (!good) {
      event(mode, "decision",
            !d.path.reachable         ? "region done: " + d.path.reason
            : stall >= s_.stall_views ? "region done: the last views added little"
                                      : "region done: the best view rates below min_quality");
      stall = 0;
      if (find_new_room(cb)) continue;
      if (r_.collisions > 0) {
        r_.finish_reason = "collision: " + r_.events.back().detail;
        ended = true;
        break;
      }
      est = estimate();  // the door attempts may have moved the robot
      if (stall_all_ >= s_.finish_stall_views) {
        r_.finished = true;
        r_.finish_reason = "no open door left and the last " + std::to_string(stall_all_) +
                           " depth images added little";
        ended = true;
        break;
      }
      // No new room: back to an unfinished region, if a view anywhere is still worth it; in a
      // hall wider than the scanner's range no view sees enough walls, so, beyond the paper, the
      // overlap is then left to the floor and the minimum of wall hits dropped.
      {
        const Stopwatch sw(r_.planning_s);
        d = decide_next_view(grid_, est, region_, c_.planner, fresh);
        good = d.path.reachable && d.rating.ranked.front().quality >= s_.min_quality;
        if (!good) {
          NbvSettings open_hall = c_.planner;
          open_hall.min_wall_hits = 0;
          d = decide_next_view(grid_, est, region_, open_hall, fresh);
          good = d.path.reachable && d.rating.ranked.front().quality >= s_.min_quality;
        }
      }
      if (!good) {
        r_.finished = true;
        r_.finish_reason = "no open door left and no worthwhile view in any region";
        ended = true;
        break;
      }
      // That region's type is the one its FastRoomScan found.
      if (const auto t = grid_.cell_of(d.rating.ranked.front().position);
          t && regions.at(t->x(), t->y()) >= 0)
        for (const auto& rec : r_.regions)
          if (const auto sc = grid_.cell_of(rec.spot);
              sc && regions.at(sc->x(), sc->y()) == regions.at(t->x(), t->y()))
            region_ = rec.type;
      event(mode, "decision", "back to an unfinished region");
    }
    const ViewCandidate& v = d.rating.ranked.front();
    std::ostringstream o;
    o.precision(3);
    o << "next view " << fmt_xy(v.position) << " heading " << rad2deg(v.heading) << " deg, quality "
      << v.quality << ", path " << d.path.length_m << " m";
    event(mode, "decision", o.str());
    if (!drive(d.path.waypoints, v.heading, mode, cb)) {
      r_.finish_reason = "collision: " + r_.events.back().detail;
      ended = true;
      break;
    }
    // The unexplored cells this view aims at (its beams' ends, as rated) ...
    std::vector<Vec2> aimed;
    for (const auto& b : simulate_view(grid_, v.position, v.heading, c_.planner))
      if (b.kind == SimulatedBeam::kUnexplored)
        aimed.push_back(v.position + (b.range_m + 0.5 * grid_.cell_m()) *
                                         Vec2(std::cos(b.angle), std::sin(b.angle)));
    const double gain = scan(mode, &d, cb);
    // ... and did not see are hidden in 3D: no view aims at them again (without this, views creep
    // by a lattice step towards the same hidden cells). mark_unseen leaves explored cells alone.
    grid_.mark_unseen(aimed);
    unseen_marks_.insert(unseen_marks_.end(), aimed.begin(), aimed.end());
    stall = gain < s_.min_gain_m2 ? stall + 1 : 0;
  }
  if (!ended) r_.finish_reason = "step limit reached (" + std::to_string(s_.max_steps) + " steps)";
}

// Baseline (issue 8): explore_lite's loop. The cheapest frontier is driven to and looked at with
// one depth image; a goal that cannot be reached, or whose image adds less than min_gain_m2 (no
// progress), is blacklisted. Done when no frontier is left.
void Explorer::run_frontier(const std::function<void(const StepView&)>& cb) {
  std::vector<Vec2> blacklist;
  while (step_ < s_.max_steps) {
    ++step_;
    const Pose2 est = estimate();
    ++r_.decisions;
    std::optional<PathField> field;
    FrontierResult fr;
    {
      const Stopwatch sw(r_.planning_s);
      field.emplace(grid_, Vec2(est.x, est.y));
      fr = find_frontiers(grid_, *field, c_.frontier, blacklist);
    }
    const Frontier* f = fr.best();
    if (!f) {
      r_.finished = true;
      std::ostringstream o;
      o << "no frontier left (" << fr.candidates << " frontiers: " << fr.candidates - fr.reachable
        << " unreachable, " << fr.blacklisted << " blacklisted)";
      r_.finish_reason = o.str();
      return;
    }
    PathResult path;
    {
      const Stopwatch sw(r_.planning_s);
      path = plan_path(grid_, *field, f->goal);
    }
    if (!path.reachable) {
      event(Mode::kFrontier, "decision",
            "frontier goal " + fmt_xy(f->goal) + " blacklisted: " + path.reason);
      blacklist.push_back(f->goal);
      continue;
    }
    std::ostringstream o;
    o.precision(3);
    o << "frontier at " << fmt_xy(f->centroid) << ", " << f->size_m << " m: goal "
      << fmt_xy(f->goal) << " heading " << rad2deg(f->heading) << " deg, path " << f->path_m
      << " m, cost " << f->cost << " (" << fr.reachable << " reachable frontiers)";
    event(Mode::kFrontier, "decision", o.str());
    const Vec2 goal = f->goal;
    if (!drive(path.waypoints, f->heading, Mode::kFrontier, cb)) {
      r_.finish_reason = "collision: " + r_.events.back().detail;
      return;
    }
    if (scan(Mode::kFrontier, nullptr, cb) < s_.min_gain_m2) {
      blacklist.push_back(goal);
      event(Mode::kFrontier, "decision",
            "frontier goal " + fmt_xy(goal) + " blacklisted: its image added little");
    }
  }
  r_.finish_reason = "step limit reached (" + std::to_string(s_.max_steps) + " steps)";
}

// Baseline (issue 8): nbvplanner's idea on our robot: views sampled over the reachable floor,
// rated by the unknown voxels of the OctoMap they would see, discounted by the path to them.
void Explorer::run_volumetric(const std::function<void(const StepView&)>& cb) {
  Rng rng(c_.volumetric.seed);
  while (step_ < s_.max_steps) {
    ++step_;
    const Pose2 est = estimate();
    ++r_.decisions;
    VolumetricDecision d;
    {
      const Stopwatch sw(r_.planning_s);
      d = volume_->decide(grid_, est, rng);
    }
    const VolumetricCandidate* v = d.best();
    if (!v) {
      r_.finished = true;
      r_.finish_reason = "no worthwhile view: " + d.path.reason;
      return;
    }
    std::ostringstream o;
    o.precision(4);
    o << "next view " << fmt_xy(v->position) << " heading " << rad2deg(v->heading) << " deg, "
      << v->gain_voxels << " unknown voxels, path " << d.path.length_m << " m, score " << v->score
      << " (" << d.sampled << " sampled)";
    event(Mode::kVolumetric, "decision", o.str());
    if (!drive(d.path.waypoints, v->heading, Mode::kVolumetric, cb)) {
      r_.finish_reason = "collision: " + r_.events.back().detail;
      return;
    }
    scan(Mode::kVolumetric, nullptr, cb);
  }
  r_.finish_reason = "step limit reached (" + std::to_string(s_.max_steps) + " steps)";
}

MissionResult Explorer::run(const std::function<void(const StepView&)>& cb) {
  const auto t0 = std::chrono::steady_clock::now();
  scan(Mode::kMakeFirstScan, nullptr, cb);
  if (s_.planner == PlannerKind::kFrontier)
    run_frontier(cb);
  else if (s_.planner == PlannerKind::kVolumetric)
    run_volumetric(cb);
  else
    run_strand(cb);
  r_.modes.push_back({to_string(Mode::kFinished), 0});
  event(Mode::kFinished, "finish", r_.finish_reason);
  explain_leftovers();
  r_.final_poses = poses_;
  if (localizer_) r_.localization = localizer_->stats();
  {
    const RegionMap regions = segment_regions(grid_, find_doors(grid_, c_.doors));
    for (auto& rec : r_.regions)
      if (const auto c = grid_.cell_of(rec.spot); c && regions.at(c->x(), c->y()) >= 0)
        rec.area_m2 = regions.regions[regions.at(c->x(), c->y())].area_m2;
  }
  r_.mission_time_s = robot_.clock_s();
  r_.compute_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r_;
}

}  // namespace gridnbv
