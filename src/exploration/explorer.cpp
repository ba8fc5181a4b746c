#include "gridnbv/exploration/explorer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>

#include "gridnbv/core/error.hpp"
#include "gridnbv/core/format.hpp"
#include "gridnbv/exploration/leftovers.hpp"
#include "gridnbv/grid/regions.hpp"
#include "gridnbv/planning/planners.hpp"
#include "stopwatch.hpp"

namespace gridnbv {

namespace {
// Unwinds Sec. IV's nested loops from the image after which a stop was asked for.
struct StopRequested {};
// ... and from the image a log player no longer has.
struct RecordingEnded {};

const ExplorationSettings& validated(const ExplorationSettings& s) {
  s.validate();
  return s;
}
std::optional<VolumetricMapSettings> volume_for(const Planner& p, const ExplorationSettings& s) {
  if (!p.needs_volume()) return std::nullopt;
  return s.planners.volumetric.map;
}
}  // namespace

Explorer::Explorer(Robot& robot, const ExplorationSettings& settings)
    : robot_(robot),
      s_(validated(settings)),
      planner_(make_planner(s_.explorer.planner, s_.planners)),
      pose_(robot, s_.explorer.pose_source, s_.registration),
      map_(s_.grid, robot.T_base_sensor(), volume_for(*planner_, s_)) {
  // The map stores every image's returns; registration keeps features for a few and takes the
  // others back from there.
  pose_.set_image_source([this](std::size_t i) { return map_.sensor_image(i); });
}

Explorer::~Explorer() = default;

const char* Explorer::label(Mode mode) const {
  return mode == Mode::kPlanner ? planner_->mode_name() : to_string(mode);
}

void Explorer::event(Mode mode, EventType type, const std::string& detail) {
  r_.events.push_back({step_, robot_.clock_s(), label(mode), type, detail});
}

void Explorer::end_by_failed_move() { r_.finish_reason = failed_move_; }

ExplorationResult Explorer::run(const StepCallback& on_scan) {
  const auto t0 = std::chrono::steady_clock::now();
  on_scan_ = on_scan;
  try {
    scan(Mode::kMakeFirstScan);
    if (planner_->explores_by_region())
      run_rooms();
    else
      run_views();
  } catch (const StopRequested&) {
    r_.finished = false;
    r_.interrupted = true;
    r_.finish_reason = "interrupted";
  } catch (const RecordingEnded&) {
    r_.finished = false;
    r_.recording_ended = true;
    r_.finish_reason = "the recording ended (" + std::to_string(r_.scans) +
                       " depth images) before the mission did";
  }
  conclude();
  pose_.release_images();  // the model's peak memory comes after, in the caller's outputs
  r_.compute_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r_;
}

// What is left and why, the final poses, and the regions' explored areas.
void Explorer::conclude() {
  r_.modes.push_back({to_string(Mode::kFinished), 0});
  event(Mode::kFinished, EventType::kFinish, r_.finish_reason);
  const std::vector<GridDoor> doors = find_doors(grid(), s_.doors);
  r_.leftovers = explain_leftovers(grid(), doors, pose_.estimate(), rooms_.crossed_doors,
                                   rooms_.failed_doors, planner_->why_frontier_left(),
                                   s_.safety.footprint_radius_m + s_.safety.margin_m);
  r_.final_poses = map_.poses();
  r_.localization = pose_.stats();
  const RegionMap regions = segment_regions(grid(), doors);
  for (auto& rec : r_.regions)
    if (const int id = regions.at_point(rec.spot); id >= 0)
      rec.area_m2 = regions.regions[id].area_m2;
  r_.map_rebuilds = map_.rebuilds();
  r_.mission_time_s = robot_.clock_s();
}

double Explorer::scan(Mode mode, const ViewPlan* plan) {
  if (robot_.exhausted()) throw RecordingEnded{};  // after its last decision, not its last image
  DepthImage img = robot_.take_depth_image();
  if (robot_.ground_truth()) r_.truth.push_back(*robot_.ground_truth());
  const std::optional<LocalizeResult> loc = pose_.localize(img);
  if (loc) {
    if (!loc->detail.empty()) event(mode, EventType::kRegistration, loc->detail);
    if (loc->registrations == 0 && r_.scans > 0)
      event(mode, EventType::kRegistration,
            "no registration accepted (" +
                (loc->failure.empty() ? std::string("no overlapping image") : loc->failure) +
                "): odometry only");
  }
  const Pose2 est = pose_.estimate();
  if (s_.safety.enabled) keep_safety_returns(img.cloud, est);
  std::optional<PoseUpdate> update;
  if (loc) update = PoseUpdate{pose_.graph_poses(), loc->rebuild};
  const MapUpdate added = map_.add(img.cloud, est, std::move(update));
  if (added.rebuilt) {
    std::ostringstream m;
    m << "loop closed: earlier poses moved up to " << loc->max_change_m << " m, map rebuilt from "
      << map_.images() << " images";
    event(mode, EventType::kLoop, m.str());
  }
  const double gain_m2 =
      static_cast<double>(added.cells_newly_explored) * grid().cell_m() * grid().cell_m();
  log_scan(mode, img, est, gain_m2);
  if (on_scan_) on_scan_({step_, mode, label(mode), map_, map_.last_points(), plan, r_, est});
  if (stop_ && stop_->load()) throw StopRequested{};
  // Beyond the paper: RoSi sees the half-space ahead, and in a corridor that holds little along
  // it (a door jamb's face); the view back holds the doors and the end wall passed, seen before.
  const double look_back_m = s_.explorer.look_back_drift_m;
  if (loc && look_back_m > 0 && loc->drift_m > look_back_m && !looking_back_ &&
      mode != Mode::kFastRoomScan)
    return gain_m2 + look_back(mode, loc->drift_m, est);
  return gain_m2;
}

void Explorer::log_scan(Mode mode, const DepthImage& img, const Pose2& est, double gain_m2) {
  ++r_.scans;
  if (r_.modes.empty() || r_.modes.back().mode != label(mode)) r_.modes.push_back({label(mode), 0});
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
  o << ", +" << gain_m2 << " m2 explored";
  if (!looking_back_ && !on_the_way_)  // a view back or a scan on the way is for the pose
    stall_all_ = gain_m2 < s_.explorer.min_gain_m2 ? stall_all_ + 1 : 0;
  event(mode, EventType::kScan, o.str());
  rooms_.no_return_shares.push_back(img.no_return_share());
}

// The turn on the spot keeps the two positions one (the odometry edge between them is tight).
double Explorer::look_back(Mode mode, double drift_m, const Pose2& est) {
  std::ostringstream why;
  why.precision(3);
  why << "position rests on odometry (drift " << drift_m << " m): one image turned around";
  event(mode, EventType::kLocalization, why.str());
  const MoveResult turned = robot_.turn_to(wrap_angle(est.yaw + std::numbers::pi));
  if (!turned.ok) {  // a robot that cannot turn here goes on without the view back
    if (turned.collision) ++r_.collisions;
    event(mode, turned.collision ? EventType::kCollision : EventType::kLocalization,
          "no view back: " + turned.reason);
    return 0.0;
  }
  looking_back_ = true;  // the image back neither looks back again nor counts as a stalled view
  const double back = scan(mode);
  looking_back_ = false;
  return back;
}

bool Explorer::follow(const std::vector<Vec2>& pts, double yaw, Mode mode) {
  const MoveResult m = robot_.follow(pts, yaw);
  r_.path_length_m += m.distance_m;
  since_scan_m_ += m.distance_m;
  pose_.sync();
  if (m.ok) return true;
  // A move cut short by a stop request (Explorer::stop_when) ends the mission as interrupted.
  if (stop_ && stop_->load()) throw StopRequested{};
  if (m.collision) ++r_.collisions;
  event(mode, m.collision ? EventType::kCollision : EventType::kMove, m.reason);
  failed_move_ = (m.collision ? "collision: " : "the robot could not move: ") + m.reason;
  return false;
}

// With a localisation (ground truth in simulation) the robot knows where it is while driving:
// legs are cut into pieces of at most a metre, each started from the corrected pose, so the
// drift of one piece stays small. On odometry alone the legs are driven whole.
bool Explorer::go(const std::vector<Vec2>& pts, double yaw, Mode mode) {
  if (!pose_.knows_pose_while_driving()) return follow(pts, yaw, mode);
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const Vec2 a = pts[i - 1], b = pts[i];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 1.0)));
    const double leg_yaw = std::atan2(b.y() - a.y(), b.x() - a.x());
    for (int k = 1; k <= n; ++k) {
      const Pose2 at = pose_.estimate();
      if (!follow({Vec2(at.x, at.y), a + (b - a) * (static_cast<double>(k) / n)}, leg_yaw, mode))
        return false;
    }
  }
  robot_.turn_to(yaw);
  pose_.sync();
  return true;
}

namespace {
Vec2 to_base(const Pose2& at, const Vec2& p) {
  const double c = std::cos(at.yaw), s = std::sin(at.yaw);
  const Vec2 d = p - Vec2(at.x, at.y);
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}
Vec2 from_base(const Pose2& at, const Vec2& p) {
  const double c = std::cos(at.yaw), s = std::sin(at.yaw);
  return {c * p.x() - s * p.y() + at.x, s * p.x() + c * p.y() + at.y};
}
}  // namespace

// The new image's obstacle returns, and the earlier ones that fall in its blind half (behind
// it: RoSi sees ahead of its heading only), so that a leg turning away from the heading is
// checked too. Ahead, the newest image is what counts (what moved away is gone).
void Explorer::keep_safety_returns(const PointCloud& sensor_cloud, const Pose2& est) {
  std::vector<Vec2> earlier = std::move(safety_.behind);
  if (safety_.valid)
    for (const Vec2& p : safety_.obstacles) earlier.push_back(from_base(safety_.at, p));
  safety_.behind = returns_behind(earlier, est, Safety::kBehindKeep_m);
  safety_.obstacles = obstacle_returns(sensor_cloud, robot_.T_base_sensor(), s_.grid, s_.safety);
  safety_.at = est, safety_.valid = true;
}

// The safety stop (safety.hpp): the leg against the latest depth image (and behind it, the
// earlier ones), in the robot's frame at that image. Blocked: the leg is cut short of the
// obstacle and driven, and a new image taken.
std::optional<Explorer::Drive> Explorer::leg_blocked(const std::vector<Vec2>& leg, Mode mode) {
  if (!s_.safety.enabled || !safety_.valid || leg.size() < 2) return std::nullopt;
  const Pose2& at = safety_.at;
  std::vector<Vec2> local;  // the leg in the base frame at the image
  for (const Vec2& p : leg) local.push_back(to_base(at, p));
  std::vector<Vec2> obstacles = safety_.obstacles;
  for (const Vec2& p : safety_.behind) obstacles.push_back(to_base(at, p));
  const SweptCheck k = check_swept_path(obstacles, local, s_.safety);
  if (!k.blocked) return std::nullopt;
  // The leg up to stop_short_m before the first block.
  const double go_m = k.free_m - s_.safety.stop_short_m;
  std::vector<Vec2> cut = {leg.front()};
  double done = 0.0;
  for (std::size_t i = 1; i < leg.size() && done < go_m; ++i) {
    const double len = (leg[i] - leg[i - 1]).norm();
    if (done + len <= go_m) {
      cut.push_back(leg[i]);
    } else {
      cut.push_back(leg[i - 1] + (leg[i] - leg[i - 1]) * ((go_m - done) / len));
    }
    done += len;
  }
  safety_.last = std::to_string(k.returns) + " returns of " +
                 (k.at.x() < 0 ? "earlier depth images, behind the latest one's view,"
                               : "the latest depth image") +
                 " at " + fmt_xy(from_base(at, k.at)) + " in the path, " + fmt_g(k.free_m, 3) +
                 " m ahead";
  event(mode, EventType::kSafety, "safety stop: " + safety_.last);
  ++r_.safety_stops;
  if (cut.size() >= 2 && go_m > 0.05) {
    const Vec2 d = cut.back() - cut[cut.size() - 2];
    if (!go(cut, std::atan2(d.y(), d.x()), mode)) return Drive::kFailed;
  }
  on_the_way_ =
      true;  // an image for the map (the obstacle), not a view: no stall if it adds little
  scan(mode);
  on_the_way_ = false;
  return Drive::kBlocked;
}

// Safety stops in a row on the way to one view (the map holds no way past what the image
// sees): the view is given up, no later view is planned within min_view_spacing_m of it, and the
// planner is told it added nothing (a baseline blacklists it).
void Explorer::give_up_blocked(const ViewPlan& view, Mode mode) {
  if (++safety_.blocked_in_a_row < s_.safety.max_stops) return;
  safety_.blocked_in_a_row = 0;
  rooms_.blocked_views.push_back(view.position);
  planner_->viewed(view, false);
  event(mode, EventType::kSafety,
        "view " + fmt_xy(view.position) + " given up after " + std::to_string(s_.safety.max_stops) +
            " safety stops (last: " + safety_.last + ")");
}

Explorer::Drive Explorer::drive(const std::vector<Vec2>& waypoints, double heading, Mode mode) {
  const Pose2 start = pose_.estimate();
  const Vec2 here(start.x, start.y);
  // A path planned from elsewhere would be driven blind from here to its start.
  if (!waypoints.empty() && (waypoints.front() - here).norm() > 2.0 * grid().cell_m())
    throw Error("explorer", "internal: a path starts " +
                                std::to_string((waypoints.front() - here).norm()) +
                                " m from the robot (planned from a stale pose)");
  std::vector<Vec2> leg = {waypoints.empty() ? here : waypoints.front()};
  const auto leg_to = [&](double yaw) {
    if (const auto blocked = leg_blocked(leg, mode)) return *blocked;
    return go(leg, yaw, mode) ? Drive::kArrived : Drive::kFailed;
  };
  // With registration the pose is corrected at scans only: drives are cut more often.
  const ExplorerSettings& e = s_.explorer;
  const double every_m = pose_.registers() ? std::min(e.intermediate_scan_m, e.registration_scan_m)
                                           : e.intermediate_scan_m;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    Vec2 from = leg.back();
    const Vec2 to = waypoints[i];
    // A long drive is cut by an intermediate scan (relocalisation, Sec. V-C).
    while (since_scan_m_ + (to - from).norm() > every_m) {
      const Vec2 cut = from + (to - from).normalized() * (every_m - since_scan_m_);
      leg.push_back(cut);
      if (const Drive d = leg_to(std::atan2(to.y() - from.y(), to.x() - from.x()));
          d != Drive::kArrived)
        return d;
      event(mode, EventType::kIntermediate,
            "scan on the way after " + std::to_string(every_m) + " m");
      on_the_way_ = true;  // for the pose: over known ground it adds little, and that is no stall
      scan(mode);
      on_the_way_ = false;
      from = cut;
      leg = {cut};
    }
    leg.push_back(to);
  }
  const Drive d = leg_to(heading);
  if (d == Drive::kArrived) safety_.blocked_in_a_row = 0;
  return d;
}

// The planner's own loop (the baselines, issue 8): decide, drive, look, until it has nothing left.
void Explorer::run_views() {
  while (step_ < s_.explorer.max_steps) {
    ++step_;
    ++r_.decisions;
    ViewRequest request;
    request.robot = pose_.estimate();
    ViewPlan d;
    {
      const Stopwatch sw(r_.planning_s);
      d = planner_->decide(map_, request);
    }
    if (d.outcome == ViewPlan::Outcome::kDone) {
      r_.finished = true;
      r_.finish_reason = d.note;
      return;
    }
    event(Mode::kPlanner, EventType::kDecision, d.note);
    if (d.outcome == ViewPlan::Outcome::kRetry) continue;
    if (const Drive dr = drive(d.path.waypoints, d.heading, Mode::kPlanner);
        dr != Drive::kArrived) {
      if (dr == Drive::kFailed) return end_by_failed_move();
      give_up_blocked(d, Mode::kPlanner);
      continue;  // blocked: plan again on the map with the new image
    }
    const double gain = scan(Mode::kPlanner, &d);
    const std::string note = planner_->viewed(d, gain >= s_.explorer.min_gain_m2);
    if (!note.empty()) event(Mode::kPlanner, EventType::kDecision, note);
  }
  r_.finish_reason = "step limit reached (" + std::to_string(s_.explorer.max_steps) + " steps)";
}

}  // namespace gridnbv
