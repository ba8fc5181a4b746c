#include "gridnbv/exploration/exploration_settings.hpp"

#include "gridnbv/core/error.hpp"
#include "gridnbv/core/format.hpp"

namespace gridnbv {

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

void ExplorationSettings::validate() const {
  explorer.validate();
  grid.validate();
  doors.validate();
  planners.validate();
  registration.validate();
  segmentation.validate();
  safety.validate();
  if (safety.footprint_radius_m > grid.passage_radius_m)
    throw Error("safety", "footprint_radius_m (" + fmt_g(safety.footprint_radius_m) +
                              ") must not exceed grid.passage_radius_m (" +
                              fmt_g(grid.passage_radius_m) +
                              "), the closest a path passes an obstacle");
  if (!(regions.floor_no_return_share >= 0 && regions.floor_no_return_share <= 1))
    throw Error("regions", "floor_no_return_share must lie in [0, 1]");
}

}  // namespace gridnbv
