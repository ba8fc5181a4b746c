#include "gridnbv/io/poses_file.hpp"

#include <cctype>
#include <cmath>
#include <optional>
#include <sstream>

#include "gridnbv/core/error.hpp"
#include "gridnbv/io/text_file.hpp"

namespace gridnbv {

namespace {

constexpr double kMaxCoordinateM = 1e4;  // float points keep millimetres out to here

bool is_header(const std::string& line) {
  std::stringstream ss(line);
  std::string tok;
  while (std::getline(ss, tok, ',')) {
    const auto i = tok.find_first_not_of(" \t");
    if (i == std::string::npos || !std::isalpha(static_cast<unsigned char>(tok[i]))) return false;
  }
  return true;
}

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

std::vector<Iso3> parse_poses_csv(const std::string& text, const std::string& name) {
  std::stringstream in(text);
  std::vector<Iso3> poses;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (const auto h = line.find('#'); h != std::string::npos) line.resize(h);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto v = parse_csv_numbers(line);
    if (!v && poses.empty() && is_header(line)) continue;
    const std::string at = "line " + std::to_string(n) + ": ";
    if (!v || v->size() != 6)
      throw Error(name, at + "expected x,y,z,roll_deg,pitch_deg,yaw_deg (six numbers, commas)");
    const auto& p = *v;
    for (int k = 0; k < 3; ++k)
      if (std::abs(p[k]) > kMaxCoordinateM)
        throw Error(name, at + "coordinate " + std::to_string(p[k]) + " m beyond +-10 km");
    for (int k = 3; k < 6; ++k)
      if (std::abs(p[k]) > 3600)
        throw Error(name, at + "angle " + std::to_string(p[k]) + " deg beyond +-3600");
    poses.push_back(
        iso3_from_xyzrpy(p[0], p[1], p[2], deg2rad(p[3]), deg2rad(p[4]), deg2rad(p[5])));
  }
  return poses;
}

std::vector<Iso3> read_poses_csv(const std::string& path) {
  return parse_poses_csv(read_text_file(path), path);
}

}  // namespace gridnbv
