#include "io/yaml_util.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>

#include "gridnbv/io/text_file.hpp"

namespace gridnbv::yamlu {

namespace {

std::string at_line(const YAML::Node& n) {
  const int line = n.Mark().line;
  return line >= 0 ? "line " + std::to_string(line + 1) + ": " : "";
}

// What yaml-cpp accepts but gridnbv's files never mean: keys that are lists or maps, a key given
// twice (yaml-cpp keeps both, a reader sees one), and trees that aliases blow up (each alias is
// counted as the copy it stands for).
void check_tree(const YAML::Node& root, const std::string& name) {
  std::vector<YAML::Node> todo = {root};
  std::size_t nodes = 0;
  while (!todo.empty()) {
    const YAML::Node n = todo.back();
    todo.pop_back();
    if (++nodes > kMaxNodes)
      throw Error(name, "more than " + std::to_string(kMaxNodes) +
                            " YAML nodes (aliases counted as copies; docs/limits.md)");
    if (n.IsSequence()) {
      for (const auto& item : n) todo.push_back(item);
    } else if (n.IsMap()) {
      std::set<std::string> keys;
      for (const auto& kv : n) {
        if (!kv.first.IsScalar())
          throw Error(name, at_line(kv.first) + "a key must be a plain value, not a list or map");
        if (!keys.insert(kv.first.Scalar()).second)
          throw Error(name, at_line(kv.first) + "duplicate key '" + kv.first.Scalar() + "'");
        todo.push_back(kv.second);
      }
    }
  }
}

// Aliases are counted on the parser's events, before a tree shares (or a reader copies) them.
class AliasCounter : public YAML::EventHandler {
 public:
  explicit AliasCounter(const std::string& name) : name_(name) {}
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    if (++aliases_ > kMaxAliases)
      throw Error(name_, "line " + std::to_string(mark.line + 1) + ": more than " +
                             std::to_string(kMaxAliases) + " YAML aliases (docs/limits.md)");
  }
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}

 private:
  const std::string& name_;
  std::size_t aliases_ = 0;
};

void count_aliases(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  AliasCounter counter(name);
  // The first document, the one YAML::Load reads (yaml-cpp 0.7 can loop forever looking for a
  // next one after some malformed input).
  parser.HandleNextDocument(counter);
}

// yaml-cpp reads some malformed text (a leading ',') as an empty document; a file with content
// that reads as nothing is an error, not an empty file.
void check_not_lost(const YAML::Node& n, const std::string& text, const std::string& name) {
  if (!n.IsNull()) return;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    line = line.substr(0, line.find('#'));
    line.erase(0, line.find_first_not_of(" \t\r"));
    line.erase(line.find_last_not_of(" \t\r") + 1);
    if (!line.empty() && line != "---" && line != "..." && line != "~" && line != "null")
      throw Error(name, "not YAML: '" + line.substr(0, 40) + "' reads as an empty document");
  }
}

YAML::Node checked(YAML::Node n, const std::string& name) {
  check_tree(n, name);
  return n;
}

}  // namespace

YAML::Node load_file(const std::string& path) {
  return load_string(read_text_file(path, kMaxFileBytes), path);
}

YAML::Node load_string(const std::string& text, const std::string& name) {
  if (text.size() > kMaxFileBytes)
    throw Error(name, "larger than " + std::to_string(kMaxFileBytes >> 20) +
                          " MiB, too large for a YAML file (docs/limits.md)");
  try {
    count_aliases(text, name);
    YAML::Node n = YAML::Load(text);
    check_not_lost(n, text, name);
    return checked(n, name);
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
