#pragma once
// Depth images from a rosbag (a recorded mission, a real robot's log): the PointCloud2 messages of
// one topic, each taken into a fixed frame by the bag's own /tf and /tf_static.
#include <string>
#include <vector>

#include "gridnbv/core/point_cloud.hpp"
#include "gridnbv/sensor/rosi.hpp"

namespace gridnbv::ros1 {

struct BagCloudsSettings {
  std::string cloud_topic;          // sensor_msgs/PointCloud2
  bool use_tf = false;              // take each cloud into fixed_frame by the bag's TF
  std::string fixed_frame = "map";  // with use_tf: the frame the clouds end up in
  std::size_t max_clouds = 100000;  // a bound on what is read (an error beyond it)
};

struct BagClouds {
  std::vector<PointCloud> clouds;    // in fixed_frame (use_tf), else as recorded
  std::vector<Iso3> T_fixed_sensor;  // each cloud's sensor pose (identity without use_tf)
  std::vector<double> stamps_s;
  std::size_t messages_without_tf = 0;  // clouds left out: no transform at their stamp
};

// Clouds that carry RoSi line and beam fields (gridnbv's own, as gridnbv_sim_node publishes
// them) become full depth images (their no-returns at max range, flagged returned = 0, by
// `scanner`); others keep their finite points. Throws Error(path, ...) for a bag that cannot be
// read, a topic it does not hold or whose type is not PointCloud2, or no cloud taken at all.
BagClouds read_bag_clouds(const std::string& path, const BagCloudsSettings& s,
                          const RosiSettings& scanner);

}  // namespace gridnbv::ros1
