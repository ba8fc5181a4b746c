#pragma once
#include <span>

#include "gridnbv/core/types.hpp"

namespace gridnbv {

// Absolute trajectory error of planar poses against the truth, pose by pose (the first
// min(|estimate|, |truth|) of them): RMS of the position and heading errors, and the largest
// position error.
struct TrajectoryError {
  double ate_m = 0.0;
  double ate_deg = 0.0;
  double max_error_m = 0.0;
  std::size_t poses = 0;
};
TrajectoryError trajectory_error(std::span<const Pose2> estimate, std::span<const Pose2> truth);

}  // namespace gridnbv
