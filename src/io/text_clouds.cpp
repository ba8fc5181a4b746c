// Text point clouds of other toolkits: 3DTK's uos .3d scans (with their .frames / .pose) and
// libpointmatcher's CSV clouds (docs/point-cloud-io.md).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "gridnbv/core/error.hpp"
#include "gridnbv/io/cloud_io.hpp"
#include "gridnbv/io/text_file.hpp"
#include "io/cloud_fields.hpp"

namespace gridnbv {

namespace {

namespace fs = std::filesystem;

std::ifstream open_text(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw Error(path, "no such file");
  std::ifstream in(path);
  if (!in) throw Error(path, "cannot open");
  return in;
}

// The numbers of a line split at whitespace and, with commas, at commas too; false if a field is
// not one number.
bool split_numbers(std::string line, bool commas, std::vector<double>& out) {
  if (commas) std::replace(line.begin(), line.end(), ',', ' ');
  std::istringstream ls(line);
  out.clear();
  std::string tok;
  while (ls >> tok) {
    char* end = nullptr;
    const double v = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end != '\0') return false;
    out.push_back(v);
  }
  return true;
}

bool blank(const std::string& line) { return line.find_first_not_of(" \t\r") == std::string::npos; }

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

// 3DTK is left-handed in cm (x right, y up, z forward); gridnbv is right-handed in m (x forward,
// y left, z up): p = P p_3dtk / 100.
Eigen::Matrix3d from_3dtk() {
  Eigen::Matrix3d P;
  P << 0, 0, 1, -1, 0, 0, 0, 1, 0;
  return P;
}

Iso3 pose_from_3dtk(const Eigen::Matrix3d& R, const Vec3& t_cm, const std::string& file) {
  if (!R.allFinite() || !t_cm.allFinite() ||
      (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-3 ||
      R.determinant() < 0)
    throw Error(file, "the pose is not a finite rotation and translation");
  const Eigen::Matrix3d P = from_3dtk();
  Iso3 T = Iso3::Identity();
  Eigen::Matrix3d Rr = P * R * P.transpose();
  T.linear() = Eigen::Quaterniond(Rr).normalized().toRotationMatrix();
  T.translation() = P * t_cm / 100.0;
  return T;
}

// scanNNN.frames: one OpenGL column-major 4x4 and a type per line; the last line is the pose
// slam6d ended with.
Iso3 read_frames(const std::string& path) {
  std::ifstream in = open_text(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!blank(line)) last = line;
  std::vector<double> v;
  if (last.empty() || !split_numbers(last, false, v) || v.size() != 17)
    throw Error(path, "the last line is not a 3DTK frame (16 matrix values and a type)");
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = v[4 * c + r];
  if (v[3] != 0 || v[7] != 0 || v[11] != 0 || v[15] != 1)
    throw Error(path, "the last frame is not a rigid transform (bottom row 0 0 0 1)");
  return pose_from_3dtk(R, Vec3(v[12], v[13], v[14]), path);
}

// scanNNN.pose: "x y z" (cm) and "rx ry rz" (deg), R = Rx Ry Rz as 3DTK builds it.
Iso3 read_pose(const std::string& path) {
  const std::string text = read_text_file(path, 1 << 16);
  std::vector<double> v;
  if (!split_numbers(text, false, v) || v.size() != 6)
    throw Error(path, "a 3DTK pose is six numbers: x y z (cm) and rx ry rz (deg)");
  for (double& a : v)
    if (!std::isfinite(a)) throw Error(path, "a 3DTK pose must be finite");
  const auto deg = [](double a) { return a * M_PI / 180.0; };
  const Eigen::Matrix3d R =
      (Eigen::AngleAxisd(deg(v[3]), Vec3::UnitX()) * Eigen::AngleAxisd(deg(v[4]), Vec3::UnitY()) *
       Eigen::AngleAxisd(deg(v[5]), Vec3::UnitZ()))
          .toRotationMatrix();
  return pose_from_3dtk(R, Vec3(v[0], v[1], v[2]), path);
}

void add_3dtk_pose(const std::string& path, CloudReadResult& res) {
  const fs::path p(path);
  const fs::path frames = fs::path(p).replace_extension(".frames");
  const fs::path pose = fs::path(p).replace_extension(".pose");
  std::error_code ec;
  if (fs::is_regular_file(frames, ec)) {
    res.pose = read_frames(frames.string());
    res.pose_source = frames.string();
  } else if (fs::is_regular_file(pose, ec)) {
    res.pose = read_pose(pose.string());
    res.pose_source = pose.string();
  }
}

}  // namespace

CloudReadResult read_3dtk(const std::string& path) {
  std::ifstream in = open_text(path);
  CloudReadResult res;
  std::string line;
  std::vector<double> v;
  std::optional<detail::CloudAssembler> cloud;
  std::size_t columns = 0, n = 0;
  const Eigen::Matrix3d P = from_3dtk();
  while (std::getline(in, line)) {
    ++n;
    if (blank(line)) continue;
    if (!split_numbers(line, false, v)) {
      // Some uos files open with the scan's size ("360 x 225").
      if (n == 1 && line.find('x') != std::string::npos) continue;
      throw Error(path, "line " + std::to_string(n) + ": not numbers (3DTK uos: x y z [r])");
    }
    if (!cloud) {
      if (v.size() < 3 || v.size() > 4)
        throw Error(path, "line " + std::to_string(n) + ": " + std::to_string(v.size()) +
                              " columns; 3DTK uos scans are x y z or x y z reflectance");
      columns = v.size();
      std::vector<std::string> names = {"x", "y", "z"};
      if (columns == 4) names.push_back("intensity");
      cloud.emplace(path, names, res.ignored_fields);
    }
    if (v.size() != columns)
      throw Error(path, "line " + std::to_string(n) + " has " + std::to_string(v.size()) +
                            " columns, the first had " + std::to_string(columns));
    const Vec3 q = P * Vec3(v[0], v[1], v[2]) / 100.0;
    v[0] = q.x();
    v[1] = q.y();
    v[2] = q.z();
    cloud->add(v.data());
  }
  if (!cloud) throw Error(path, "no points");
  res.nan_points = cloud->nan_points();
  res.cloud = cloud->finish();
  add_3dtk_pose(path, res);
  return res;
}

CloudReadResult read_pointmatcher_csv(const std::string& path) {
  std::ifstream in = open_text(path);
  CloudReadResult res;
  std::string line;
  std::vector<double> v;
  std::optional<detail::CloudAssembler> cloud;
  std::size_t columns = 0, n = 0;
  bool commas = true;
  while (std::getline(in, line)) {
    ++n;
    if (blank(line)) continue;
    if (!cloud) {
      commas = line.find(',') != std::string::npos;
      std::vector<std::string> names;
      if (split_numbers(line, commas, v)) {
        // No header: x y z and columns gridnbv does not read.
        if (v.size() < 3)
          throw Error(path, "line " + std::to_string(n) + ": fewer than three columns (x y z)");
        names = {"x", "y", "z"};
        for (std::size_t k = 3; k < v.size(); ++k)
          names.push_back("column" + std::to_string(k + 1));
      } else {
        std::stringstream ss(line);
        std::string name;
        while (commas ? static_cast<bool>(std::getline(ss, name, ','))
                      : static_cast<bool>(ss >> name))
          if (!trim(name).empty()) names.push_back(trim(name));
        if (!names.empty() && names[0] == "reading")
          throw Error(path,
                      "a libpointmatcher list of clouds and poses, not a cloud: give its "
                      "clouds to --cloud and the list to --poses");
      }
      columns = names.size();
      cloud.emplace(path, names, res.ignored_fields);
      if (!split_numbers(line, commas, v)) continue;  // the header line
    } else if (!split_numbers(line, commas, v)) {
      throw Error(path, "line " + std::to_string(n) + ": a field is not a number");
    }
    if (v.size() != columns)
      throw Error(path, "line " + std::to_string(n) + " has " + std::to_string(v.size()) +
                            " values, the header " + std::to_string(columns) + " columns");
    cloud->add(v.data());
  }
  if (!cloud) throw Error(path, "no points");
  res.nan_points = cloud->nan_points();
  res.cloud = cloud->finish();
  return res;
}

}  // namespace gridnbv
