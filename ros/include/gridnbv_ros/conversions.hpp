#pragma once
// gridnbv's plain values to and from ROS 1 messages (REP-103: x forward, y left, z up; metres).
#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Transform.h>
#include <nav_msgs/OccupancyGrid.h>
#include <sensor_msgs/PointCloud2.h>

#include <string>

#include "gridnbv/core/point_cloud.hpp"
#include "gridnbv/core/types.hpp"
#include "gridnbv/grid/nav_grid.hpp"

namespace gridnbv::ros1 {

// A cloud as PointCloud2: x, y, z (float32) and each field the cloud has (line, beam: uint16;
// range: float32; returned: uint8; intensity: float32). With `lines` > 0 the cloud is written
// organised (height lines, width size / lines). No-returns become NaN points when
// nan_no_returns (the ROS convention for an organised cloud), their range and returned kept.
sensor_msgs::PointCloud2 to_cloud_msg(const PointCloud& c, const std_msgs::Header& header,
                                      int lines = 0, bool nan_no_returns = true);

// A PointCloud2 as a cloud: x, y, z (float32 or float64, required) and, where present, line,
// beam, range (or range_m), returned and intensity in any numeric type. NaN points are kept (a
// no-return, or a driver's invalid point); `name` names the message in errors (Error: a missing
// x/y/z field, a field beyond the point step, a data size that does not match).
PointCloud from_cloud_msg(const sensor_msgs::PointCloud2& msg, const std::string& name);

Iso3 to_iso3(const geometry_msgs::Transform& t);
Iso3 to_iso3(const geometry_msgs::Pose& p);
geometry_msgs::Transform to_transform_msg(const Iso3& T);
geometry_msgs::Pose to_pose_msg(const Iso3& T);
geometry_msgs::Pose to_pose_msg(const Pose2& p, double z = 0.0);
Pose2 pose2_of(const Iso3& T);  // x, y and the yaw of the heading projected on the ground

// The grid as a map (REP-105 frame `frame`): free 0 (ground), occupied 100 (low obstacles, walls,
// steps), unknown -1: map_cell_class (grid/ros_map.hpp), as map_server's map.pgm.
nav_msgs::OccupancyGrid to_occupancy_msg(const NavGrid& grid, const std_msgs::Header& header);
// One attribute layer of the grid (Sec. II): 100 where the cell has `flag`, 0 where it is explored
// without it, -1 unexplored (for kExplored itself: 100 explored, -1 not).
nav_msgs::OccupancyGrid to_layer_msg(const NavGrid& grid, GridFlag flag,
                                     const std_msgs::Header& header);

}  // namespace gridnbv::ros1
