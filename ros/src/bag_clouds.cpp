#include "gridnbv_ros/bag_clouds.hpp"

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>

#include <cmath>

#include "gridnbv/core/error.hpp"
#include "gridnbv/sensor/rosi_image.hpp"
#include "gridnbv_ros/conversions.hpp"

namespace gridnbv::ros1 {

namespace {

// Every transform of the bag, for lookups at any stamp it covers.
void load_tf(const rosbag::Bag& bag, tf2::BufferCore& tf) {
  rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{"/tf", "/tf_static"}));
  for (const rosbag::MessageInstance& m : view) {
    const auto msg = m.instantiate<tf2_msgs::TFMessage>();
    if (!msg) continue;
    const bool is_static = m.getTopic() == "/tf_static";
    for (const auto& t : msg->transforms) tf.setTransform(t, "bag", is_static);
  }
}

// The cloud without what it cannot place: a RoSi image in full, else its finite points.
PointCloud usable(const PointCloud& c, const RosiSettings& scanner, const std::string& name) {
  if (c.has_line() && c.has_beam()) return rosi_image_from_cloud(c, scanner, name).cloud;
  PointCloud out;
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (!c.points[k].allFinite()) continue;
    out.points.push_back(c.points[k]);
    if (c.has_returned()) out.returned.push_back(c.returned[k]);
    if (c.has_intensity()) out.intensity.push_back(c.intensity[k]);
  }
  return out;
}

}  // namespace

BagClouds read_bag_clouds(const std::string& path, const BagCloudsSettings& s,
                          const RosiSettings& scanner) {
  if (s.cloud_topic.empty()) throw Error(path, "--cloud-topic must name the clouds' topic");
  rosbag::Bag bag;
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const std::exception& e) {
    throw Error(path, std::string("cannot read the bag: ") + e.what());
  }
  BagClouds out;
  try {
    rosbag::View all(bag);
    const double span_s = (all.getEndTime() - all.getBeginTime()).toSec();
    tf2::BufferCore tf(ros::Duration(std::max(10.0, span_s + 10.0)));
    if (s.use_tf) load_tf(bag, tf);
    rosbag::View view(bag, rosbag::TopicQuery(s.cloud_topic));
    if (view.size() == 0) {
      std::string topics;
      for (const rosbag::ConnectionInfo* c : all.getConnections())
        topics += (topics.empty() ? "" : ", ") + c->topic + " (" + c->datatype + ")";
      throw Error(path, "no messages on '" + s.cloud_topic + "'; the bag holds " + topics);
    }
    std::size_t index = 0;
    for (const rosbag::MessageInstance& m : view) {
      const std::string name = path + ": " + s.cloud_topic + " message " + std::to_string(++index);
      const auto msg = m.instantiate<sensor_msgs::PointCloud2>();
      if (!msg) throw Error(name, "is a " + m.getDataType() + ", not a sensor_msgs/PointCloud2");
      if (out.clouds.size() >= s.max_clouds)
        throw Error(path, "holds more than " + std::to_string(s.max_clouds) + " clouds");
      Iso3 T = Iso3::Identity();
      if (s.use_tf) {
        try {
          T = to_iso3(
              tf.lookupTransform(s.fixed_frame, msg->header.frame_id, msg->header.stamp).transform);
        } catch (const tf2::TransformException&) {
          ++out.messages_without_tf;
          continue;
        }
      }
      PointCloud c = usable(from_cloud_msg(*msg, name), scanner, name);
      c.transform(T);
      out.clouds.push_back(std::move(c));
      out.T_fixed_sensor.push_back(T);
      out.stamps_s.push_back(msg->header.stamp.toSec());
    }
  } catch (const rosbag::BagException& e) {
    throw Error(path, std::string("cannot read the bag: ") + e.what());
  }
  if (out.clouds.empty())
    throw Error(path, "no cloud on '" + s.cloud_topic + "' could be taken into '" + s.fixed_frame +
                          "' (" + std::to_string(out.messages_without_tf) +
                          " without a transform at their stamp)");
  return out;
}

}  // namespace gridnbv::ros1
