#include "gridnbv/sim/simulated_robot.hpp"

#include <cmath>
#include <numbers>

#include "gridnbv/core/error.hpp"
#include "gridnbv/world/analysis.hpp"

namespace gridnbv {

void SimSettings::validate() const {
  auto bad = [](const std::string& m) { throw Error("sim", m); };
  if (!(speed_m_s > 0 && speed_m_s <= 1.5)) bad("speed_m_s must lie in (0, 1.5]");
  if (!(turn_rate_deg_s > 0 && turn_rate_deg_s <= 360)) bad("turn_rate_deg_s must lie in (0, 360]");
  if (!(robot_radius_m > 0 && robot_radius_m < 2)) bad("robot_radius_m must lie in (0, 2)");
  if (!(robot_height_m > 0.1)) bad("robot_height_m must exceed 0.1");
  if (!(step_tolerance_m > 0)) bad("step_tolerance_m must be > 0");
  for (double v : {odom_distance_sigma, odom_yaw_drift_deg_per_m, odom_yaw_sigma_per_rad})
    if (!(v >= 0 && std::isfinite(v))) bad("odometry errors must be >= 0 and finite");
}

SimulatedRobot::SimulatedRobot(const World& world, const RayCaster& caster,
                               const RosiScanner& scanner, const Pose2& start, const SimSettings& s)
    : world_(world),
      caster_(caster),
      scanner_(scanner),
      s_(s),
      truth_(start),
      odom_(start),
      rng_(mix_seed(s.seed, 0x51u)) {
  s_.validate();
}

DepthImage SimulatedRobot::take_depth_image() {
  const std::uint64_t seed = mix_seed(s_.seed, ++scans_);
  DepthImage img =
      scanner_.scan(caster_, scanner_.sensor_pose(truth_, world_.floor_z_m), seed, clock_);
  img.T_world_sensor = scanner_.sensor_pose(odom_, world_.floor_z_m);
  clock_ += scanner_.settings().scan_duration_s;
  return img;
}

SimulatedRobot::Contact SimulatedRobot::contact(const Vec2& p) const {
  const float z0 = static_cast<float>(world_.floor_z_m);
  for (const double h : {0.1, 0.4, 0.7, 0.95 * s_.robot_height_m}) {
    const Vec3f o(static_cast<float>(p.x()), static_cast<float>(p.y()), z0 + static_cast<float>(h));
    for (int k = 0; k < 16; ++k) {
      const double a = 2 * std::numbers::pi * k / 16;
      const Vec3f d(static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a)), 0.0f);
      if (caster_.cast_one(o, d, static_cast<float>(s_.robot_radius_m)) <= s_.robot_radius_m)
        return Contact::kObstacle;
    }
  }
  const Vec3f o(static_cast<float>(p.x()), static_cast<float>(p.y()), z0 + 0.3f);
  const float down = caster_.cast_one(o, Vec3f(0, 0, -1), 5.0f);
  if (!(std::abs(down - 0.3f) <= s_.step_tolerance_m)) return Contact::kNoFloor;
  return Contact::kNone;
}

bool SimulatedRobot::in_solid(const Vec2& p) const {
  return inside_solid(world_, caster_,
                      Vec3f(static_cast<float>(p.x()), static_cast<float>(p.y()),
                            static_cast<float>(world_.floor_z_m) + 0.3f));
}

bool SimulatedRobot::collides(const Vec2& p, std::string* why) const {
  const Contact c = contact(p);
  if (c != Contact::kNone && why) {
    const std::string at = "(" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ")";
    *why = c == Contact::kObstacle ? "hit an obstacle at " + at
                                   : "drove off the floor (a step or hole) at " + at;
  }
  return c != Contact::kNone;
}

// Motion is commanded in the robot's own (odometry) frame, as a real robot's base does: turn by
// the angle odometry asks for, drive the distance it asks for. The true motion differs by the
// odometry errors; odometry believes the command was carried out.
MoveResult SimulatedRobot::turn_to(double yaw) {
  MoveResult r;
  const double d = wrap_angle(yaw - odom_.yaw);
  odom_.yaw = wrap_angle(yaw);
  truth_.yaw = wrap_angle(truth_.yaw + d * (1.0 + s_.odom_yaw_sigma_per_rad * rng_.normal()));
  r.duration_s = std::abs(d) / deg2rad(s_.turn_rate_deg_s);
  clock_ += r.duration_s;
  return r;
}

MoveResult SimulatedRobot::drive_to(const Vec2& goal) {
  MoveResult r;
  const double len = (goal - Vec2(odom_.x, odom_.y)).norm();
  if (len < 1e-6) return r;
  r = turn_to(std::atan2(goal.y() - odom_.y, goal.x() - odom_.x));
  const double scale = 1.0 + s_.odom_distance_sigma * rng_.normal();
  const double drift_per_m = deg2rad(s_.odom_yaw_drift_deg_per_m) * rng_.normal();
  const int n = std::max(1, static_cast<int>(std::ceil(len / 0.05)));
  const double step = len / n;
  double driven = 0.0;
  for (int i = 1; i <= n; ++i) {
    Pose2 next = truth_;
    next.yaw = wrap_angle(truth_.yaw + drift_per_m * step);
    next.x += step * scale * std::cos(next.yaw);
    next.y += step * scale * std::sin(next.yaw);
    std::string why;
    if (collides({next.x, next.y}, &why)) {
      r.ok = false;
      r.collision = true;
      r.reason = why;
      break;
    }
    truth_ = next;
    driven += step;
    odom_.x += step * std::cos(odom_.yaw);
    odom_.y += step * std::sin(odom_.yaw);
  }
  r.distance_m += driven;
  const double t = driven / s_.speed_m_s;
  r.duration_s += t;
  clock_ += t;
  return r;
}

MoveResult SimulatedRobot::follow(const std::vector<Vec2>& waypoints, double final_yaw) {
  MoveResult total;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const MoveResult m = drive_to(waypoints[i]);
    total.distance_m += m.distance_m;
    total.duration_s += m.duration_s;
    if (!m.ok) {
      total.ok = false;
      total.collision = m.collision;
      total.reason = m.reason;
      return total;
    }
  }
  const MoveResult t = turn_to(final_yaw);
  total.duration_s += t.duration_s;
  return total;
}

}  // namespace gridnbv
