#pragma once
// Internal: maps file fields (PLY properties, PCD fields) onto PointCloud members.
#include <cmath>
#include <cstring>
#include <istream>
#include <sstream>
#include <string>
#include <vector>

#include "gridnbv/core/error.hpp"
#include "gridnbv/core/point_cloud.hpp"

namespace gridnbv::detail {

class CloudAssembler {
 public:
  enum Target { kX, kY, kZ, kLine, kBeam, kRange, kReturned, kIntensity, kIgnore };

  CloudAssembler(std::string file, const std::vector<std::string>& names,
                 std::vector<std::string>& ignored)
      : file_(std::move(file)) {
    bool seen[kIgnore] = {};
    for (const auto& n : names) {
      Target t = target_of(n);
      if (t != kIgnore && seen[t]) throw Error(file_, "field '" + n + "' appears twice");
      if (t != kIgnore) seen[t] = true;
      if (t == kIgnore && n != "_") ignored.push_back(n);
      targets_.push_back(t);
    }
    if (!seen[kX] || !seen[kY] || !seen[kZ]) throw Error(file_, "no x, y and z fields");
    has_line_ = seen[kLine];
    has_beam_ = seen[kBeam];
    has_range_ = seen[kRange];
    has_returned_ = seen[kReturned];
    has_intensity_ = seen[kIntensity];
  }

  static Target target_of(const std::string& n) {
    if (n == "x") return kX;
    if (n == "y") return kY;
    if (n == "z") return kZ;
    if (n == "line") return kLine;
    if (n == "beam") return kBeam;
    if (n == "range") return kRange;
    if (n == "returned") return kReturned;
    if (n == "intensity" || n == "scalar_intensity" || n == "intensities") return kIntensity;
    return kIgnore;
  }

  void reserve(std::size_t n) {
    c_.points.reserve(n);
    if (has_line_) c_.line.reserve(n);
    if (has_beam_) c_.beam.reserve(n);
    if (has_range_) c_.range_m.reserve(n);
    if (has_returned_) c_.returned.reserve(n);
    if (has_intensity_) c_.intensity.reserve(n);
  }

  // One value per field, in the order the names were given. A point with x, y and z all NaN is
  // left out (counted in nan_points); one with only some of them NaN or infinite is an error.
  void add(const double* v) {
    Vec3f p;
    for (std::size_t k = 0; k < targets_.size(); ++k)
      if (targets_[k] <= kZ) p[targets_[k]] = static_cast<float>(v[k]);
    if (!p.allFinite()) {
      if (p.array().isNaN().all()) {
        ++nan_points_;
        return;
      }
      throw Error(file_, "point " + std::to_string(c_.points.size() + nan_points_) +
                             " has a non-finite coordinate");
    }
    for (std::size_t k = 0; k < targets_.size(); ++k) add_field(targets_[k], v[k]);
    c_.points.push_back(p);
  }

  std::size_t nan_points() const { return nan_points_; }
  std::size_t size() const { return c_.points.size(); }
  PointCloud finish() { return std::move(c_); }

 private:
  void add_field(Target t, double x) {
    switch (t) {
      case kLine:
        c_.line.push_back(to_u16(x, "line"));
        break;
      case kBeam:
        c_.beam.push_back(to_u16(x, "beam"));
        break;
      case kRange:
        if (!(x >= 0 && std::isfinite(x))) bad_value("range", x, "a finite range >= 0");
        c_.range_m.push_back(static_cast<float>(x));
        break;
      case kReturned:
        c_.returned.push_back(x != 0 ? 1 : 0);
        break;
      case kIntensity:
        if (!std::isfinite(x)) bad_value("intensity", x, "a finite number");
        c_.intensity.push_back(static_cast<float>(x));
        break;
      default:
        break;
    }
  }
  [[noreturn]] void bad_value(const char* name, double x, const char* wanted) const {
    throw Error(file_, std::string("field '") + name + "' of point " +
                           std::to_string(c_.points.size()) + " is " + std::to_string(x) +
                           ", expected " + wanted);
  }
  std::uint16_t to_u16(double x, const char* name) const {
    if (!(x >= 0 && x <= 65535))
      throw Error(file_, std::string("field '") + name + "' of point " +
                             std::to_string(c_.points.size()) + " out of range");
    return static_cast<std::uint16_t>(x);
  }
  std::string file_;
  std::vector<Target> targets_;
  PointCloud c_;
  std::size_t nan_points_ = 0;
  bool has_line_ = false, has_beam_ = false, has_range_ = false, has_returned_ = false,
       has_intensity_ = false;
};

// The seven numbers "tx ty tz qw qx qy qz" of a PCD VIEWPOINT (and gridnbv's PLY comment) read
// from `in`: the sensor's pose in the cloud's frame. Error naming the file for anything else.
inline Iso3 parse_viewpoint(const std::string& file, std::istream& in) {
  double v[7];
  for (double& x : v)
    if (!(in >> x) || !std::isfinite(x))
      throw Error(file, "VIEWPOINT must be seven finite numbers: tx ty tz qw qx qy qz");
  std::string extra;
  if (in >> extra) throw Error(file, "VIEWPOINT has more than seven numbers");
  Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
  if (std::abs(q.norm() - 1.0) > 1e-3)
    throw Error(file, "VIEWPOINT quaternion (qw qx qy qz) has norm " + std::to_string(q.norm()) +
                          ", not 1");
  Iso3 T = Iso3::Identity();
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = Vec3(v[0], v[1], v[2]);
  return T;
}

inline std::string format_viewpoint(const Iso3& T) {
  const Eigen::Quaterniond q(T.linear());
  std::ostringstream o;
  o.precision(9);
  o << T.translation().x() << ' ' << T.translation().y() << ' ' << T.translation().z() << ' '
    << q.w() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z();
  return o.str();
}

// Fields a cloud writes, in file order.
struct WriteField {
  const char* name;
  char pcd_type;  // F, U
  int size;       // bytes
};
inline std::vector<WriteField> write_fields(const PointCloud& c) {
  std::vector<WriteField> f = {{"x", 'F', 4}, {"y", 'F', 4}, {"z", 'F', 4}};
  if (c.has_line()) f.push_back({"line", 'U', 2});
  if (c.has_beam()) f.push_back({"beam", 'U', 2});
  if (c.has_range()) f.push_back({"range", 'F', 4});
  if (c.has_returned()) f.push_back({"returned", 'U', 1});
  if (c.has_intensity()) f.push_back({"intensity", 'F', 4});
  return f;
}

// Raw little-endian bytes of point i's fields, in write_fields order; returns bytes written.
inline std::size_t pack_point(const PointCloud& c, std::size_t i, unsigned char* out) {
  unsigned char* o = out;
  auto put = [&](const void* p, std::size_t n) {
    std::memcpy(o, p, n);
    o += n;
  };
  put(c.points[i].data(), 12);
  if (c.has_line()) put(&c.line[i], 2);
  if (c.has_beam()) put(&c.beam[i], 2);
  if (c.has_range()) put(&c.range_m[i], 4);
  if (c.has_returned()) put(&c.returned[i], 1);
  if (c.has_intensity()) put(&c.intensity[i], 4);
  return static_cast<std::size_t>(o - out);
}

}  // namespace gridnbv::detail
