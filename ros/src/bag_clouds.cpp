#include "gridnbv_ros/bag_clouds.hpp"

#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <cmath>

#include "gridnbv/core/error.hpp"
#include "gridnbv/sensor/rosi_image.hpp"
#include "gridnbv_ros/conversions.hpp"

namespace gridnbv::ros1 {

namespace {

void open_bag(rosbag::Bag& bag, const std::string& path) {
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const std::exception& e) {
    throw Error(path, std::string("cannot read the bag: ") + e.what());
  }
}

std::string topics_of(const rosbag::Bag& bag) {
  rosbag::View all(bag);
  std::string topics;
  for (const rosbag::ConnectionInfo* c : all.getConnections())
    topics += (topics.empty() ? "" : ", ") + c->topic + " (" + c->datatype + ")";
  return topics;
}

// A transform buffer that keeps the whole bag's span.
std::unique_ptr<tf2::BufferCore> tf_buffer_for(const rosbag::Bag& bag) {
  rosbag::View all(bag);
  const double span_s = (all.getEndTime() - all.getBeginTime()).toSec();
  return std::make_unique<tf2::BufferCore>(ros::Duration(std::max(10.0, span_s + 10.0)));
}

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
  return c.select([&](std::size_t k) { return c.points[k].allFinite(); });
}

}  // namespace

BagClouds read_bag_clouds(const std::string& path, const BagCloudsSettings& s,
                          const RosiSettings& scanner) {
  if (s.cloud_topic.empty()) throw Error(path, "--cloud-topic must name the clouds' topic");
  rosbag::Bag bag;
  open_bag(bag, path);
  BagClouds out;
  try {
    const std::unique_ptr<tf2::BufferCore> tf = tf_buffer_for(bag);
    if (s.use_tf) load_tf(bag, *tf);
    rosbag::View view(bag, rosbag::TopicQuery(s.cloud_topic));
    if (view.size() == 0)
      throw Error(path, "no messages on '" + s.cloud_topic + "'; the bag holds " + topics_of(bag));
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
          T = to_iso3(tf->lookupTransform(s.fixed_frame, msg->header.frame_id, msg->header.stamp)
                          .transform);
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

namespace {

struct OdomSample {
  double t_s;
  Iso3 T_odom_base;
};

}  // namespace

struct BagImages::Impl {
  std::string path;
  BagImagesSettings s;
  RosiSettings scanner;
  rosbag::Bag bag;
  std::unique_ptr<tf2::BufferCore> tf;
  std::unique_ptr<rosbag::View> view;
  rosbag::View::iterator it;
  std::vector<OdomSample> odom;  // by stamp, with odom_topic
  std::string sensor_frame;      // the first cloud's
  std::size_t index = 0, taken = 0, skipped = 0;

  void load_odometry() {
    rosbag::View v(bag, rosbag::TopicQuery(s.odom_topic));
    if (v.size() == 0)
      throw Error(path, "no messages on '" + s.odom_topic + "'; the bag holds " + topics_of(bag));
    for (const rosbag::MessageInstance& m : v) {
      const auto msg = m.instantiate<nav_msgs::Odometry>();
      if (!msg)
        throw Error(path, s.odom_topic + " holds " + m.getDataType() + ", not nav_msgs/Odometry");
      if (odom.size() >= 10 * s.max_clouds + 1000000)
        throw Error(path, s.odom_topic + ": more odometry messages than gridnbv reads");
      odom.push_back({msg->header.stamp.toSec(), to_iso3(msg->pose.pose)});
    }
    std::stable_sort(odom.begin(), odom.end(),
                     [](const OdomSample& a, const OdomSample& b) { return a.t_s < b.t_s; });
  }

  // The base in the odometry frame at t: TF, or the last odometry message at or before it.
  std::optional<Iso3> odom_base(const ros::Time& t) const {
    if (s.odom_topic.empty()) {
      try {
        return to_iso3(tf->lookupTransform(s.odom_frame, s.base_frame, t).transform);
      } catch (const tf2::TransformException&) {
        return std::nullopt;
      }
    }
    const auto after = std::upper_bound(odom.begin(), odom.end(), t.toSec(),
                                        [](double v, const OdomSample& o) { return v < o.t_s; });
    if (after == odom.begin()) return std::nullopt;
    return std::prev(after)->T_odom_base;
  }

  std::optional<Iso3> base_sensor(const std::string& frame) const {
    try {
      return to_iso3(tf->lookupTransform(s.base_frame, frame, ros::Time(0)).transform);
    } catch (const tf2::TransformException&) {
      return std::nullopt;
    }
  }
};

BagImages::BagImages(const std::string& path, const BagImagesSettings& s,
                     const RosiSettings& scanner)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = path, m.s = s, m.scanner = scanner;
  if (s.cloud_topic.empty()) throw Error(path, "--cloud-topic must name the clouds' topic");
  open_bag(m.bag, path);
  try {
    m.tf = tf_buffer_for(m.bag);
    load_tf(m.bag, *m.tf);
    if (!s.odom_topic.empty()) m.load_odometry();
    m.view = std::make_unique<rosbag::View>(m.bag, rosbag::TopicQuery(s.cloud_topic));
    if (m.view->size() == 0)
      throw Error(path,
                  "no messages on '" + s.cloud_topic + "'; the bag holds " + topics_of(m.bag));
    if (m.view->size() > s.max_clouds)
      throw Error(path, "holds more than " + std::to_string(s.max_clouds) + " clouds");
    m.it = m.view->begin();
    const auto first = m.it->instantiate<sensor_msgs::PointCloud2>();
    if (!first)
      throw Error(
          path, s.cloud_topic + " holds " + m.it->getDataType() + ", not sensor_msgs/PointCloud2");
    m.sensor_frame = first->header.frame_id;
  } catch (const rosbag::BagException& e) {
    throw Error(path, std::string("cannot read the bag: ") + e.what());
  }
}

BagImages::~BagImages() = default;

std::size_t BagImages::messages() const { return impl_->view->size(); }
std::size_t BagImages::skipped() const { return impl_->skipped; }

Iso3 BagImages::T_base_sensor(const Iso3& fallback, bool* from_bag) const {
  const std::optional<Iso3> T = impl_->base_sensor(impl_->sensor_frame);
  if (from_bag) *from_bag = T.has_value();
  return T.value_or(fallback);
}

std::optional<LoggedImage> BagImages::next() {
  Impl& m = *impl_;
  try {
    for (; m.it != m.view->end(); ++m.it) {
      const std::string name =
          m.path + ": " + m.s.cloud_topic + " message " + std::to_string(++m.index);
      const auto msg = m.it->instantiate<sensor_msgs::PointCloud2>();
      if (!msg)
        throw Error(name, "is a " + m.it->getDataType() + ", not a sensor_msgs/PointCloud2");
      if (msg->header.frame_id != m.sensor_frame)
        throw Error(name, "is in frame '" + msg->header.frame_id + "', the first cloud in '" +
                              m.sensor_frame + "': one sensor frame a replay");
      const std::optional<Iso3> base = m.odom_base(msg->header.stamp);
      const std::optional<Iso3> mount = m.base_sensor(msg->header.frame_id);
      if (!base) {
        ++m.skipped;
        continue;
      }
      LoggedImage out;
      out.image = rosi_image_from_cloud(from_cloud_msg(*msg, name), m.scanner, name);
      out.odometry = pose2_of(*base);
      // The sensor as the bag places it: the base by odometry, then the mounting.
      out.image.T_world_sensor = *base * mount.value_or(m.scanner.T_base_sensor());
      out.image.stamp_s = msg->header.stamp.toSec();
      ++m.it;
      ++m.taken;
      return out;
    }
  } catch (const rosbag::BagException& e) {
    throw Error(m.path, std::string("cannot read the bag: ") + e.what());
  }
  if (m.taken == 0 && m.skipped > 0)
    throw Error(m.path,
                "none of its " + std::to_string(m.skipped) + " clouds on " + m.s.cloud_topic +
                    " has odometry at its stamp (" +
                    (m.s.odom_topic.empty() ? "TF " + m.s.odom_frame + " -> " + m.s.base_frame
                                            : m.s.odom_topic + " from " +
                                                  std::to_string(m.odom.size()) + " messages") +
                    "): check --odom-frame, --base-frame or --odom-topic");
  return std::nullopt;
}

}  // namespace gridnbv::ros1
