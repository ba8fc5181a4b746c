#pragma once
// Depth images from a rosbag (a recorded mission, a real robot's log): the PointCloud2 messages of
// one topic, each taken into a fixed frame by the bag's own /tf and /tf_static.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gridnbv/core/point_cloud.hpp"
#include "gridnbv/exploration/log_robot.hpp"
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

struct BagImagesSettings {
  std::string cloud_topic;          // sensor_msgs/PointCloud2, one depth image a message
  std::string odom_frame = "odom";  // the odometry frame of the bag's TF
  std::string base_frame = "base_link";
  std::string odom_topic;           // nav_msgs/Odometry instead of TF odom -> base ("": TF)
  std::size_t max_clouds = 100000;  // a bound on what is read (an error beyond it)
};

// A recorded mission's depth images in order, read one at a time (a LogRobot's source): each
// cloud binned into a RoSi image in its own frame (rosi_image_from_cloud), with the base's
// odometry at its stamp (TF odom_frame -> base_frame, or the last nav_msgs/Odometry at or before
// it) and the sensor's pose in odom_frame. Clouds without odometry at their stamp are skipped and
// counted. The mounting T_base_sensor is the bag's TF base_frame -> the clouds' frame; a bag
// without it is an error (set_default_mount takes a mounting instead).
class BagImages {
 public:
  // Throws Error(path, ...) for a bag that cannot be read, a topic it does not hold or that is not
  // PointCloud2, an odometry topic that is not nav_msgs/Odometry.
  BagImages(const std::string& path, const BagImagesSettings& s, const RosiSettings& scanner);
  ~BagImages();
  BagImages(const BagImages&) = delete;
  BagImages& operator=(const BagImages&) = delete;

  std::optional<LoggedImage> next();
  // The mounting: the bag's TF from base_frame to the first cloud's frame, else `fallback`.
  Iso3 T_base_sensor(const Iso3& fallback, bool* from_bag = nullptr) const;
  std::size_t messages() const;  // on cloud_topic
  std::size_t skipped() const;   // without odometry at their stamp

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gridnbv::ros1
