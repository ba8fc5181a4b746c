#include "io/yaml_util.hpp"

#include <algorithm>
#include <filesystem>

namespace gridnbv::yamlu {

YAML::Node load_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(path, "no such file");
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw Error(path,
                "YAML syntax error at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

YAML::Node load_string(const std::string& text, const std::string& name) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(name,
                "YAML syntax error at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

void Reader::check_keys(const YAML::Node& n, std::initializer_list<const char*> allowed,
                        const std::string& where) const {
  require_map(n, where);
  for (const auto& kv : n) {
    const std::string key = kv.first.as<std::string>();
    if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; })) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      fail(join(where, key), "unknown key (allowed: " + list + ")");
    }
  }
}

double Reader::to_double(const YAML::Node& n, const std::string& where) const {
  if (!n.IsScalar()) fail(where, "expected a number");
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(where, "expected a number, got '" + n.Scalar() + "'");
  }
  if (!std::isfinite(v)) fail(where, "must be finite, got '" + n.Scalar() + "'");
  return v;
}

int Reader::to_int(const YAML::Node& n, const std::string& where) const {
  if (!n.IsScalar()) fail(where, "expected an integer");
  try {
    return n.as<int>();
  } catch (const YAML::Exception&) {
    fail(where, "expected an integer, got '" + n.Scalar() + "'");
  }
}

long long Reader::to_int64(const YAML::Node& n, const std::string& where) const {
  if (!n.IsScalar()) fail(where, "expected an integer");
  try {
    return n.as<long long>();
  } catch (const YAML::Exception&) {
    fail(where, "expected an integer, got '" + n.Scalar() + "'");
  }
}

bool Reader::to_bool(const YAML::Node& n, const std::string& where) const {
  if (!n.IsScalar()) fail(where, "expected true or false");
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    fail(where, "expected true or false, got '" + n.Scalar() + "'");
  }
}

std::string Reader::to_string(const YAML::Node& n, const std::string& where) const {
  if (!n.IsScalar()) fail(where, "expected a string");
  return n.Scalar();
}

std::vector<double> Reader::to_doubles(const YAML::Node& n, const std::string& where) const {
  if (!n.IsSequence()) fail(where, "expected a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(to_double(n[i], index(where, i)));
  return out;
}

Vec2 Reader::to_vec2(const YAML::Node& n, const std::string& where) const {
  const auto v = to_doubles(n, where);
  if (v.size() != 2) fail(where, "expected [x, y]");
  return {v[0], v[1]};
}

Vec3 Reader::to_vec3(const YAML::Node& n, const std::string& where) const {
  const auto v = to_doubles(n, where);
  if (v.size() != 3) fail(where, "expected [x, y, z]");
  return {v[0], v[1], v[2]};
}

std::vector<Vec2> Reader::to_points(const YAML::Node& n, const std::string& where) const {
  if (!n.IsSequence()) fail(where, "expected a list of [x, y] points");
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(to_vec2(n[i], index(where, i)));
  return out;
}

}  // namespace gridnbv::yamlu
