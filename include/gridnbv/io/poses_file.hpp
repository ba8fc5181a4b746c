#pragma once
#include <optional>
#include <string>
#include <vector>

#include "gridnbv/core/types.hpp"

namespace gridnbv {

// A poses file (docs/grid.md): one pose per cloud, in order, as comma-separated
// x,y,z,roll_deg,pitch_deg,yaw_deg (T_world_cloud, R = Rz(yaw) Ry(pitch) Rx(roll)). A first
// line whose fields start with letters is a header; '#' starts a comment. Error naming the
// file and line for anything else (a space-separated row, a NaN, a coordinate beyond 10 km).
// The comma-separated numbers of a line, or nullopt if a field is not one finite number.
std::optional<std::vector<double>> parse_csv_numbers(const std::string& line);

std::vector<Iso3> parse_poses_csv(const std::string& text, const std::string& name);
std::vector<Iso3> read_poses_csv(const std::string& path);

}  // namespace gridnbv
