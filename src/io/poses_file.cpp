#include "gridnbv/io/poses_file.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>

#include "gridnbv/core/error.hpp"
#include "gridnbv/io/atomic_file.hpp"
#include "gridnbv/io/text_file.hpp"

namespace gridnbv {

namespace {

constexpr double kMaxCoordinateM = 1e4;  // float points keep millimetres out to here
constexpr const char* kCsvColumns[6] = {"x", "y", "z", "roll_deg", "pitch_deg", "yaw_deg"};

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string tok;
  while (std::getline(ss, tok, sep)) {
    const auto a = tok.find_first_not_of(" \t\r"), b = tok.find_last_not_of(" \t\r");
    out.push_back(a == std::string::npos ? std::string() : tok.substr(a, b - a + 1));
  }
  return out;
}

bool is_header(const std::string& line) {
  for (const auto& tok : split(line, ','))
    if (tok.empty() || !std::isalpha(static_cast<unsigned char>(tok[0]))) return false;
  return true;
}

std::optional<std::vector<double>> parse_spaced_numbers(const std::string& line) {
  std::istringstream ls(line);
  std::vector<double> v;
  std::string tok;
  while (ls >> tok) {
    char* end = nullptr;
    v.push_back(std::strtod(tok.c_str(), &end));
    if (end == tok.c_str() || *end != '\0' || !std::isfinite(v.back())) return std::nullopt;
  }
  return v;
}

enum class Layout { kUnknown, kCsv, kTum, kPointmatcher };

struct Reader {
  std::string name;
  Layout layout = Layout::kUnknown;
  std::array<int, 6> column{0, 1, 2, 3, 4, 5};  // kCsvColumns[k] is in field column[k]
  std::vector<Iso3> poses;

  [[noreturn]] void fail(int n, const std::string& what) const {
    throw Error(name, "line " + std::to_string(n) + ": " + what);
  }

  void check_translation(int n, const Vec3& t) const {
    for (int k = 0; k < 3; ++k)
      if (std::abs(t[k]) > kMaxCoordinateM)
        fail(n, "coordinate " + std::to_string(t[k]) + " m beyond +-10 km");
  }

  // A header: the CSV's column names or libpointmatcher's list.
  void header(int n, const std::string& line) {
    const auto names = split(line, ',');
    if (names[0] == "reading") {
      if (names.size() != 17) fail(n, "a libpointmatcher list header is reading, gT00 ... gT33");
      layout = Layout::kPointmatcher;
      return;
    }
    if (names.size() != 6) fail(n, "the header must name x,y,z,roll_deg,pitch_deg,yaw_deg");
    std::array<bool, 6> seen{};
    for (int f = 0; f < 6; ++f) {
      int k = 0;
      while (k < 6 && names[f] != kCsvColumns[k]) ++k;
      if (k == 6 || seen[k])
        fail(n, "column '" + names[f] + "': the header must name x,y,z,roll_deg,pitch_deg,yaw_deg");
      seen[k] = true;
      column[k] = f;
    }
    layout = Layout::kCsv;
  }

  void csv_row(int n, const std::vector<double>& p) {
    if (p.size() != 6) fail(n, "expected x,y,z,roll_deg,pitch_deg,yaw_deg (six numbers, commas)");
    double v[6];
    for (int k = 0; k < 6; ++k) v[k] = p[column[k]];
    check_translation(n, Vec3(v[0], v[1], v[2]));
    for (int k = 3; k < 6; ++k)
      if (std::abs(v[k]) > 3600) fail(n, "angle " + std::to_string(v[k]) + " deg beyond +-3600");
    poses.push_back(
        iso3_from_xyzrpy(v[0], v[1], v[2], deg2rad(v[3]), deg2rad(v[4]), deg2rad(v[5])));
  }

  void tum_row(int n, const std::vector<double>& p) {
    if (p.size() != 8) fail(n, "expected t x y z qx qy qz qw (TUM: eight numbers, spaces)");
    const Eigen::Quaterniond q(p[7], p[4], p[5], p[6]);
    if (std::abs(q.norm() - 1.0) > 1e-3)
      fail(n, "quaternion norm " + std::to_string(q.norm()) + ", not 1");
    check_translation(n, Vec3(p[1], p[2], p[3]));
    Iso3 T = Iso3::Identity();
    T.linear() = q.normalized().toRotationMatrix();
    T.translation() = Vec3(p[1], p[2], p[3]);
    poses.push_back(T);
  }

  void pointmatcher_row(int n, const std::string& line) {
    auto f = split(line, ',');
    if (f.size() != 17) fail(n, "expected a file name and 16 numbers (gT00 ... gT33)");
    f.erase(f.begin());
    std::string joined;
    for (const auto& s : f) joined += s + ',';
    joined.pop_back();
    const auto v = parse_csv_numbers(joined);
    if (!v) fail(n, "a matrix entry is not a finite number");
    Eigen::Matrix4d M;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) M(r, c) = (*v)[4 * r + c];
    const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
    if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-3 ||
        R.determinant() < 0 ||
        (M.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-9)
      fail(n, "not a rigid transform");
    check_translation(n, M.topRightCorner<3, 1>());
    Iso3 T = Iso3::Identity();
    T.linear() = Eigen::Quaterniond(R).normalized().toRotationMatrix();
    T.translation() = M.topRightCorner<3, 1>();
    poses.push_back(T);
  }

  void line(int n, const std::string& text) {
    if (layout == Layout::kPointmatcher) return pointmatcher_row(n, text);
    const bool commas = text.find(',') != std::string::npos;
    if (layout == Layout::kUnknown) {
      if (commas && is_header(text)) return header(n, text);
      layout = commas ? Layout::kCsv : Layout::kUnknown;
      if (!commas) {
        const auto v = parse_spaced_numbers(text);
        if (v && v->size() == 8) layout = Layout::kTum;
        if (layout == Layout::kUnknown)
          fail(n,
               "expected x,y,z,roll_deg,pitch_deg,yaw_deg (six numbers, commas) or a TUM row "
               "t x y z qx qy qz qw");
      }
    }
    if (layout == Layout::kTum) {
      const auto v = parse_spaced_numbers(text);
      if (!v) fail(n, "a field is not a finite number");
      return tum_row(n, *v);
    }
    const auto v = parse_csv_numbers(text);
    if (!v) fail(n, "expected x,y,z,roll_deg,pitch_deg,yaw_deg (six finite numbers, commas)");
    csv_row(n, *v);
  }
};

}  // namespace

std::optional<std::vector<double>> parse_csv_numbers(const std::string& line) {
  std::stringstream ss(line);
  std::string tok;
  std::vector<double> v;
  while (std::getline(ss, tok, ',')) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(tok, &used));
      if (tok.find_first_not_of(" \t\r", used) != std::string::npos || !std::isfinite(v.back()))
        return std::nullopt;
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }
  return v;
}

std::vector<Iso3> parse_poses_text(const std::string& text, const std::string& name) {
  std::stringstream in(text);
  Reader r{name};
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (const auto h = line.find('#'); h != std::string::npos) line.resize(h);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    r.line(n, line);
  }
  return r.poses;
}

std::vector<Iso3> read_poses_file(const std::string& path) {
  return parse_poses_text(read_text_file(path), path);
}

void write_poses_csv(const std::string& path, const std::vector<Iso3>& poses) {
  write_file_atomic(path, [&](std::ostream& f) {
    f << "x,y,z,roll_deg,pitch_deg,yaw_deg\n" << std::setprecision(10);
    for (const Iso3& T : poses) {
      const Vec3 t = T.translation();
      const Vec3 rpy = rpy_of(T.linear());
      f << t.x() << ',' << t.y() << ',' << t.z() << ',' << rad2deg(rpy[0]) << ',' << rad2deg(rpy[1])
        << ',' << rad2deg(rpy[2]) << '\n';
    }
  });
}

void write_poses_tum(const std::string& path, std::span<const double> t_s,
                     std::span<const Iso3> poses, const std::string& comment) {
  write_file_atomic(path, [&](std::ostream& f) {
    f << "# timestamp tx ty tz qx qy qz qw (" << comment << ")\n"
      << std::fixed << std::setprecision(9);
    for (std::size_t i = 0; i < std::min(t_s.size(), poses.size()); ++i) {
      const Vec3 t = poses[i].translation();
      const Eigen::Quaterniond q(poses[i].linear());
      f << t_s[i] << ' ' << t.x() << ' ' << t.y() << ' ' << t.z() << ' ' << q.x() << ' ' << q.y()
        << ' ' << q.z() << ' ' << q.w() << '\n';
    }
  });
}

}  // namespace gridnbv
