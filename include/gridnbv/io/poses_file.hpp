#pragma once
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "gridnbv/core/types.hpp"

namespace gridnbv {

// A poses file (docs/point-cloud-io.md, "Poses"): one pose T_world_cloud per cloud, in order.
// Three layouts are read, told apart by the first line that is not a comment ('#'):
// - gridnbv CSV: `x,y,z,roll_deg,pitch_deg,yaw_deg` rows, R = Rz(yaw) Ry(pitch) Rx(roll); a
//   header naming these six columns (in any order) is what write_poses_csv writes, and rows
//   without one are taken in this order;
// - TUM (evo, the TUM RGB-D tools): `t x y z qx qy qz qw`, whitespace-separated;
// - libpointmatcher's cloud list: a header `reading, gT00, ..., gT33` and rows of a file name and
//   a row-major 4x4.
// Error naming the file and line for anything else: a space-separated six-number row, a NaN, a
// coordinate beyond 10 km, a rotation that is not one.
// The comma-separated numbers of a line, or nullopt if a field is not one finite number.
std::optional<std::vector<double>> parse_csv_numbers(const std::string& line);

std::vector<Iso3> parse_poses_text(const std::string& text, const std::string& name);
std::vector<Iso3> read_poses_file(const std::string& path);

// The gridnbv CSV layout with its header, atomically.
void write_poses_csv(const std::string& path, const std::vector<Iso3>& poses);
// TUM: `t x y z qx qy qz qw` per pose (as many as both spans hold), after a '#' line saying
// what the poses are; atomically.
void write_poses_tum(const std::string& path, std::span<const double> t_s,
                     std::span<const Iso3> poses, const std::string& comment);

}  // namespace gridnbv
