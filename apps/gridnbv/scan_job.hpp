#pragma once
// One depth image of a world, written as a cloud and a top view (used by `scan` and `demo`).
#include <optional>
#include <string>

#include "gridnbv/config/config.hpp"
#include "gridnbv/core/depth_image.hpp"
#include "gridnbv/io/cloud_io.hpp"

namespace gridnbv::cli {

struct ScanJob {
  std::string world = "builtin:lab";
  std::optional<Pose2> pose;  // default: the world's start
  std::uint64_t seed = 1;
  std::string out;                        // .ply or .pcd; empty: none
  std::optional<CloudEncoding> encoding;  // none: the format's default (see write_cloud)
  NoReturns no_returns = NoReturns::kFlag;
  bool world_frame = true;  // the points in the world frame, else the sensor's
  std::string top_view;     // .png; empty: none
};

// Runs the job and prints one summary line; throws Error on bad input.
DepthImage run_scan_job(const ScanJob& job, const Config& c);

}  // namespace gridnbv::cli
