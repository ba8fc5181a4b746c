#include "gridnbv/planning/volumetric.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "gridnbv/core/error.hpp"
#include "gridnbv/core/format.hpp"
#include "gridnbv/core/threads.hpp"

namespace gridnbv {

void VolumetricSettings::validate() const {
  map.validate();
  auto bad = [](const std::string& m) { throw Error("volumetric", m); };
  if (candidates < 1 || max_candidates < candidates) bad("need 1 <= candidates <= max_candidates");
  if (max_candidates > 100000) bad("max_candidates must be <= 100000");
  if (!(lambda_per_m >= 0)) bad("lambda_per_m must be >= 0");
  if (!(min_gain_voxels >= 0)) bad("min_gain_voxels must be >= 0");
  if (threads < 0) bad("threads must be >= 0");
}

VolumetricDecision decide_volumetric_view(const VolumetricMap& map, const NavGrid& grid,
                                          const Pose2& robot, Rng& rng,
                                          const VolumetricSettings& s) {
  s.validate();
  VolumetricDecision out;
  const PathField field(grid, {robot.x, robot.y});
  std::vector<Eigen::Vector2i> floor;
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x)
      if (grid.is_drivable(x, y) && field.reachable(x, y)) floor.emplace_back(x, y);
  if (floor.empty()) {
    out.path.reason = "no reachable drivable cell to sample views from";
    return out;
  }
  const int threads = worker_threads(s.threads);
  bool worth = false;
  while (!worth && out.sampled < static_cast<std::size_t>(s.max_candidates)) {
    std::vector<VolumetricCandidate> batch(static_cast<std::size_t>(s.candidates));
    for (auto& c : batch) {
      // A view whose footprint is not all seen may touch a wall found on arrival: drawn again
      // (a few times; the last draw stands).
      for (int tries = 0; tries < 20; ++tries) {
        c.cell = floor[static_cast<std::size_t>(rng.uniform() * static_cast<double>(floor.size())) %
                       floor.size()];
        if (footprint_known(grid, c.cell.x(), c.cell.y(), grid.settings().robot_radius_m)) break;
      }
      c.position = grid.cell_center(c.cell.x(), c.cell.y());
      c.path_m = field.distance(c.cell.x(), c.cell.y());
    }
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (std::size_t i = 0; i < batch.size(); ++i) {
      auto& c = batch[i];
      c.gain_voxels = map.gain(Vec3(c.position.x(), c.position.y(), map.sensor_z_m()), &c.heading);
      c.score = c.gain_voxels * std::exp(-s.lambda_per_m * c.path_m);
    }
    out.sampled += batch.size();
    for (const auto& c : batch) worth = worth || c.gain_voxels >= s.min_gain_voxels;
    out.rated.insert(out.rated.end(), batch.begin(), batch.end());
  }
  // Views below the minimum gain never win, however near.
  std::stable_sort(out.rated.begin(), out.rated.end(),
                   [&](const VolumetricCandidate& a, const VolumetricCandidate& b) {
                     const bool wa = a.gain_voxels >= s.min_gain_voxels,
                                wb = b.gain_voxels >= s.min_gain_voxels;
                     if (wa != wb) return wa;
                     return a.score > b.score;
                   });
  if (!worth) {
    out.path.reason = "no sampled view sees " +
                      std::to_string(static_cast<int>(s.min_gain_voxels)) + " unknown voxels (" +
                      std::to_string(out.sampled) + " rated)";
    return out;
  }
  out.path = plan_path(grid, field, out.rated.front().position);
  return out;
}

VolumetricPlanner::VolumetricPlanner(const VolumetricSettings& s) : s_(s), rng_(s.seed) {
  s_.validate();
}

ViewPlan VolumetricPlanner::decide(const MapModel& map, const ViewRequest& request) {
  if (!map.volume()) throw Error("volumetric", "the map model keeps no volumetric map");
  VolumetricDecision d = decide_volumetric_view(*map.volume(), map.grid(), request.robot, rng_, s_);
  const VolumetricCandidate* best = d.best();  // before the path moves out
  ViewPlan v;
  v.path = std::move(d.path);
  if (!best) {
    v.note = "no worthwhile view: " + v.path.reason;
    return v;
  }
  v.outcome = ViewPlan::Outcome::kView;
  v.position = best->position;
  v.heading = best->heading;
  v.quality = best->score;
  std::ostringstream o;
  o.precision(4);
  o << "next view " << fmt_xy(best->position) << " heading " << rad2deg(best->heading) << " deg, "
    << best->gain_voxels << " unknown voxels, path " << v.path.length_m << " m, score "
    << best->score << " (" << d.sampled << " sampled)";
  v.note = o.str();
  return v;
}

}  // namespace gridnbv
