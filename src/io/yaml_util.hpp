#pragma once
// Internal helpers to read YAML with errors that name the file and the key path.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <initializer_list>
#include <string>
#include <vector>

#include "gridnbv/core/error.hpp"
#include "gridnbv/core/types.hpp"

namespace gridnbv::yamlu {

// Limits of every YAML file gridnbv reads (docs/limits.md): a world of thousands of walls has
// some 10^5 nodes.
inline constexpr std::size_t kMaxNodes = 2'000'000;
inline constexpr std::size_t kMaxAliases = 1'000;
inline constexpr std::uintmax_t kMaxFileBytes = 64u << 20;

// Loads a YAML file; throws Error(path, ...) if it is missing, does not parse, has a key twice or
// a key that is not a plain value, more aliases than kMaxAliases or more nodes than kMaxNodes.
YAML::Node load_file(const std::string& path);
YAML::Node load_string(const std::string& text, const std::string& name);

struct Reader {
  std::string file;

  [[noreturn]] void fail(const std::string& where, const std::string& problem) const {
    throw Error(file, where.empty() ? problem : where + ": " + problem);
  }
  static std::string join(const std::string& where, const std::string& key) {
    return where.empty() ? key : where + "." + key;
  }
  static std::string index(const std::string& where, std::size_t i) {
    return where + "[" + std::to_string(i) + "]";
  }
  void require_map(const YAML::Node& n, const std::string& where) const {
    if (!n.IsMap()) fail(where, "expected a mapping");
  }
  void check_keys(const YAML::Node& n, std::initializer_list<const char*> allowed,
                  const std::string& where) const;
  double to_double(const YAML::Node& n, const std::string& where) const;
  int to_int(const YAML::Node& n, const std::string& where) const;
  long long to_int64(const YAML::Node& n, const std::string& where) const;
  bool to_bool(const YAML::Node& n, const std::string& where) const;
  std::string to_string(const YAML::Node& n, const std::string& where) const;
  Vec2 to_vec2(const YAML::Node& n, const std::string& where) const;
  Vec3 to_vec3(const YAML::Node& n, const std::string& where) const;
  std::vector<double> to_doubles(const YAML::Node& n, const std::string& where) const;
  std::vector<Vec2> to_points(const YAML::Node& n, const std::string& where) const;

  double get_double(const YAML::Node& m, const char* key, const std::string& where) const {
    if (!m[key]) fail(join(where, key), "missing");
    return to_double(m[key], join(where, key));
  }
  double get_double(const YAML::Node& m, const char* key, const std::string& where,
                    double fallback) const {
    return m[key] ? to_double(m[key], join(where, key)) : fallback;
  }
  Vec2 get_vec2(const YAML::Node& m, const char* key, const std::string& where) const {
    if (!m[key]) fail(join(where, key), "missing");
    return to_vec2(m[key], join(where, key));
  }
  std::string get_string(const YAML::Node& m, const char* key, const std::string& where,
                         const std::string& fallback) const {
    return m[key] ? to_string(m[key], join(where, key)) : fallback;
  }
};

}  // namespace gridnbv::yamlu
