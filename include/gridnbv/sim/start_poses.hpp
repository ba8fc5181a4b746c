#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "gridnbv/world/ray_caster.hpp"
#include "gridnbv/world/world.hpp"

namespace gridnbv {

// Start poses for simulated missions (issue 8: each benchmark seed starts elsewhere).
struct StartPoseSettings {
  double lattice_m = 0.1;  // candidate spacing
  double probe_height_m = 0.5;
  double clearance_m = 1.0;  // nothing within this, horizontally, at 0.1 to 0.95 m above the floor
                             // (the robot starts in the open, not wedged into a corner or a closet)
};

// The world's start, or else the inside probe farthest from any surface (a probe is inside when
// the floor lies right below it and all 16 horizontal rays meet a surface within 30 m; ties go to
// the lowest y, then x). Nothing when no probe is inside.
std::optional<Pose2> interior_start(const World& world, const RayCaster& caster,
                                    const StartPoseSettings& s = {});

// `count` poses drawn from the lattice cells for which `allowed` holds (e.g. reachable floor from
// the anchor) and which have clearance_m all round: pose k is a function of (seed, k) only, so
// runs are reproducible. Yaw uniform in whole degrees. Empty when no cell qualifies.
std::vector<Pose2> draw_start_poses(const World& world, const RayCaster& caster, int count,
                                    std::uint64_t seed,
                                    const std::function<bool(const Vec2&)>& allowed,
                                    const StartPoseSettings& s = {});

}  // namespace gridnbv
