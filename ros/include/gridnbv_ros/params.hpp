#pragma once
// Private ROS parameters (~name) with defaults, read once where the node starts.
#include <ros/ros.h>

#include <string>

#include "gridnbv/config/config.hpp"

namespace gridnbv::ros1 {

template <typename T>
T param(const ros::NodeHandle& pnh, const std::string& key, const T& fallback) {
  T v = fallback;
  pnh.param(key, v, fallback);
  return v;
}

// gridnbv's own settings: the YAML file named by ~config (docs/config.md), else the defaults.
inline Config config_param(const ros::NodeHandle& pnh) {
  const std::string path = param<std::string>(pnh, "config", "");
  Config c = path.empty() ? Config{} : load_config(path);
  c.validate();
  return c;
}

}  // namespace gridnbv::ros1
