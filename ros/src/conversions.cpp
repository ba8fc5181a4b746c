#include "gridnbv_ros/conversions.hpp"

#include <sensor_msgs/point_cloud2_iterator.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <optional>

#include "gridnbv/core/error.hpp"
#include "gridnbv/grid/ros_map.hpp"

namespace gridnbv::ros1 {

namespace {

using sensor_msgs::PointField;

void add_field(sensor_msgs::PointCloud2& m, const std::string& name, std::uint8_t type,
               std::uint32_t size) {
  PointField f;
  f.name = name, f.offset = m.point_step, f.datatype = type, f.count = 1;
  m.fields.push_back(f);
  m.point_step += size;
}

template <typename T>
void put(std::uint8_t* at, T v) {
  std::memcpy(at, &v, sizeof v);
}

std::uint32_t type_size(std::uint8_t t) {
  switch (t) {
    case PointField::INT8:
    case PointField::UINT8:
      return 1;
    case PointField::INT16:
    case PointField::UINT16:
      return 2;
    case PointField::INT32:
    case PointField::UINT32:
    case PointField::FLOAT32:
      return 4;
    case PointField::FLOAT64:
      return 8;
    default:
      return 0;
  }
}

// A field's value as double, whatever its type.
double get(const std::uint8_t* at, std::uint8_t type) {
  switch (type) {
    case PointField::INT8:
      return static_cast<std::int8_t>(*at);
    case PointField::UINT8:
      return *at;
#define GRIDNBV_GET(K, T)          \
  case PointField::K: {            \
    T v;                           \
    std::memcpy(&v, at, sizeof v); \
    return static_cast<double>(v); \
  }
      GRIDNBV_GET(INT16, std::int16_t)
      GRIDNBV_GET(UINT16, std::uint16_t)
      GRIDNBV_GET(INT32, std::int32_t)
      GRIDNBV_GET(UINT32, std::uint32_t)
      GRIDNBV_GET(FLOAT32, float)
      GRIDNBV_GET(FLOAT64, double)
#undef GRIDNBV_GET
    default:
      return std::numeric_limits<double>::quiet_NaN();
  }
}

struct FieldAt {
  std::uint32_t offset = 0;
  std::uint8_t type = 0;
};

std::optional<FieldAt> find_field(const sensor_msgs::PointCloud2& m, const std::string& name,
                                  const std::string& what) {
  for (const auto& f : m.fields) {
    if (f.name != name) continue;
    const std::uint32_t size = type_size(f.datatype);
    if (size == 0)
      throw Error(what,
                  "field '" + name + "' has an unknown datatype " + std::to_string(f.datatype));
    if (static_cast<std::uint64_t>(f.offset) + size > m.point_step)
      throw Error(what, "field '" + name + "' lies beyond the point step of " +
                            std::to_string(m.point_step) + " bytes");
    return FieldAt{f.offset, f.datatype};
  }
  return std::nullopt;
}

}  // namespace

sensor_msgs::PointCloud2 to_cloud_msg(const PointCloud& c, const std_msgs::Header& header,
                                      int lines, bool nan_no_returns) {
  sensor_msgs::PointCloud2 m;
  m.header = header;
  m.point_step = 0;
  add_field(m, "x", PointField::FLOAT32, 4);
  add_field(m, "y", PointField::FLOAT32, 4);
  add_field(m, "z", PointField::FLOAT32, 4);
  if (c.has_line()) add_field(m, "line", PointField::UINT16, 2);
  if (c.has_beam()) add_field(m, "beam", PointField::UINT16, 2);
  if (c.has_range()) add_field(m, "range", PointField::FLOAT32, 4);
  if (c.has_intensity()) add_field(m, "intensity", PointField::FLOAT32, 4);
  if (c.has_returned()) add_field(m, "returned", PointField::UINT8, 1);
  const bool organised = lines > 0 && c.size() % static_cast<std::size_t>(lines) == 0;
  m.height = organised ? static_cast<std::uint32_t>(lines) : 1;
  m.width = static_cast<std::uint32_t>(c.size() / m.height);
  m.is_bigendian = false;
  m.row_step = m.point_step * m.width;
  m.is_dense = true;
  m.data.resize(static_cast<std::size_t>(m.point_step) * c.size());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t k = 0; k < c.size(); ++k) {
    std::uint8_t* p = m.data.data() + k * m.point_step;
    const bool blank = nan_no_returns && !c.is_return(k);
    m.is_dense = m.is_dense && !blank;
    const Vec3f v = blank ? Vec3f(nan, nan, nan) : c.points[k];
    put(p, v.x()), put(p + 4, v.y()), put(p + 8, v.z());
    std::uint32_t o = 12;
    if (c.has_line()) put(p + o, c.line[k]), o += 2;
    if (c.has_beam()) put(p + o, c.beam[k]), o += 2;
    if (c.has_range()) put(p + o, c.range_m[k]), o += 4;
    if (c.has_intensity()) put(p + o, c.intensity[k]), o += 4;
    if (c.has_returned()) put(p + o, c.returned[k]);
  }
  return m;
}

PointCloud from_cloud_msg(const sensor_msgs::PointCloud2& m, const std::string& name) {
  if (m.is_bigendian) throw Error(name, "big-endian point clouds are not supported");
  const std::uint64_t n = static_cast<std::uint64_t>(m.width) * m.height;
  if (m.point_step == 0 || m.row_step < static_cast<std::uint64_t>(m.point_step) * m.width ||
      m.data.size() < static_cast<std::uint64_t>(m.row_step) * m.height)
    throw Error(name, "data holds " + std::to_string(m.data.size()) + " bytes, too few for " +
                          std::to_string(m.width) + " x " + std::to_string(m.height) +
                          " points of " + std::to_string(m.point_step) + " bytes");
  const auto x = find_field(m, "x", name), y = find_field(m, "y", name),
             z = find_field(m, "z", name);
  if (!x || !y || !z) throw Error(name, "needs the fields x, y and z");
  const auto line = find_field(m, "line", name), beam = find_field(m, "beam", name);
  auto range = find_field(m, "range", name);
  if (!range) range = find_field(m, "range_m", name);
  const auto ret = find_field(m, "returned", name), in = find_field(m, "intensity", name);
  PointCloud c;
  c.points.resize(n);
  if (line && beam) c.line.resize(n), c.beam.resize(n);
  if (range) c.range_m.resize(n);
  if (ret) c.returned.resize(n);
  if (in) c.intensity.resize(n);
  std::size_t k = 0;
  for (std::uint32_t r = 0; r < m.height; ++r)
    for (std::uint32_t col = 0; col < m.width; ++col, ++k) {
      const std::uint8_t* p = m.data.data() + static_cast<std::size_t>(r) * m.row_step +
                              static_cast<std::size_t>(col) * m.point_step;
      c.points[k] = Vec3(get(p + x->offset, x->type), get(p + y->offset, y->type),
                         get(p + z->offset, z->type))
                        .cast<float>();
      if (line && beam) {
        const double l = get(p + line->offset, line->type), b = get(p + beam->offset, beam->type);
        if (!(l >= 0 && l <= 65535 && b >= 0 && b <= 65535))
          throw Error(name, "point " + std::to_string(k) + " has line or beam out of range");
        c.line[k] = static_cast<std::uint16_t>(l), c.beam[k] = static_cast<std::uint16_t>(b);
      }
      if (range) c.range_m[k] = static_cast<float>(get(p + range->offset, range->type));
      if (ret) c.returned[k] = get(p + ret->offset, ret->type) != 0 ? 1 : 0;
      if (in) c.intensity[k] = static_cast<float>(get(p + in->offset, in->type));
    }
  return c;
}

Iso3 to_iso3(const geometry_msgs::Transform& t) {
  Iso3 T = Iso3::Identity();
  T.translation() = Vec3(t.translation.x, t.translation.y, t.translation.z);
  T.linear() = Eigen::Quaterniond(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return T;
}

Iso3 to_iso3(const geometry_msgs::Pose& p) {
  geometry_msgs::Transform t;
  t.translation.x = p.position.x, t.translation.y = p.position.y, t.translation.z = p.position.z;
  t.rotation = p.orientation;
  return to_iso3(t);
}

geometry_msgs::Transform to_transform_msg(const Iso3& T) {
  geometry_msgs::Transform t;
  t.translation.x = T.translation().x();
  t.translation.y = T.translation().y();
  t.translation.z = T.translation().z();
  const Eigen::Quaterniond q(T.linear());
  t.rotation.w = q.w(), t.rotation.x = q.x(), t.rotation.y = q.y(), t.rotation.z = q.z();
  return t;
}

geometry_msgs::Pose to_pose_msg(const Iso3& T) {
  const geometry_msgs::Transform t = to_transform_msg(T);
  geometry_msgs::Pose p;
  p.position.x = t.translation.x, p.position.y = t.translation.y, p.position.z = t.translation.z;
  p.orientation = t.rotation;
  return p;
}

geometry_msgs::Pose to_pose_msg(const Pose2& p, double z) { return to_pose_msg(to_iso3(p, z)); }

Pose2 pose2_of(const Iso3& T) {
  const Vec3 x = T.linear().col(0);
  return {T.translation().x(), T.translation().y(), std::atan2(x.y(), x.x())};
}

namespace {

nav_msgs::OccupancyGrid empty_map(const NavGrid& g, const std_msgs::Header& header) {
  nav_msgs::OccupancyGrid m;
  m.header = header;
  m.info.map_load_time = header.stamp;
  m.info.resolution = static_cast<float>(g.cell_m());
  m.info.width = static_cast<std::uint32_t>(g.width());
  m.info.height = static_cast<std::uint32_t>(g.height());
  m.info.origin.position.x = g.origin().x();
  m.info.origin.position.y = g.origin().y();
  m.info.origin.orientation.w = 1.0;
  m.data.assign(static_cast<std::size_t>(g.width()) * g.height(), -1);
  return m;
}

}  // namespace

// Row-major from the lower-left cell, as the grid's own index: the same layout as OccupancyGrid.
nav_msgs::OccupancyGrid to_occupancy_msg(const NavGrid& g, const std_msgs::Header& header) {
  nav_msgs::OccupancyGrid m = empty_map(g, header);
  for (std::size_t k = 0; k < g.cells().size(); ++k) switch (map_cell_class(g.cells()[k])) {
      case MapCellClass::kFree:
        m.data[k] = 0;
        break;
      case MapCellClass::kOccupied:
        m.data[k] = 100;
        break;
      case MapCellClass::kUnknown:
        break;
    }
  return m;
}

nav_msgs::OccupancyGrid to_layer_msg(const NavGrid& g, GridFlag flag,
                                     const std_msgs::Header& header) {
  nav_msgs::OccupancyGrid m = empty_map(g, header);
  for (std::size_t k = 0; k < g.cells().size(); ++k) {
    const std::uint16_t f = g.cells()[k].flags;
    if (f & flag)
      m.data[k] = 100;
    else if (f & kExplored)
      m.data[k] = 0;
  }
  return m;
}

}  // namespace gridnbv::ros1
