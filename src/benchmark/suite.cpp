#include "gridnbv/benchmark/suite.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "gridnbv/config/config.hpp"
#include "io/yaml_util.hpp"

namespace gridnbv {

namespace {

// Section-wise merge of two config mappings (b's keys win).
YAML::Node merge_config(const YAML::Node& a, const YAML::Node& b) {
  YAML::Node out = YAML::Clone(a);
  if (!out || out.IsNull()) out = YAML::Node(YAML::NodeType::Map);
  if (!b || b.IsNull()) return out;
  for (const auto& sec : b) {
    const std::string name = sec.first.as<std::string>();
    if (sec.second.IsMap() && out[name] && out[name].IsMap())
      for (const auto& kv : sec.second)
        out[name][kv.first.as<std::string>()] = YAML::Clone(kv.second);
    else
      out[name] = YAML::Clone(sec.second);
  }
  return out;
}

std::string to_yaml(const YAML::Node& n) {
  if (!n || n.IsNull() || n.size() == 0) return "";
  YAML::Emitter e;
  e << n;
  return std::string(e.c_str()) + "\n";
}

}  // namespace

Suite load_suite(const std::string& path, const std::string& data_dir) {
  const yamlu::Reader r{path};
  const YAML::Node root = yamlu::load_file(path);
  r.require_map(root, "");
  r.check_keys(root,
               {"gridnbv_suite", "name", "planners", "seeds", "timeout_s", "config", "worlds"}, "");
  if (!root["gridnbv_suite"] || r.to_int(root["gridnbv_suite"], "gridnbv_suite") != 1)
    r.fail("gridnbv_suite", "must be 1 (the format version)");
  Suite s;
  s.name = root["name"] ? r.to_string(root["name"], "name")
                        : std::filesystem::path(path).stem().string();
  if (root["planners"]) {
    if (!root["planners"].IsSequence() || root["planners"].size() == 0)
      r.fail("planners", "expected a non-empty list");
    s.planners.clear();
    for (std::size_t i = 0; i < root["planners"].size(); ++i) {
      const std::string p = r.to_string(root["planners"][i], yamlu::Reader::index("planners", i));
      const auto kind = parse_enum<PlannerKind>(p);
      if (!kind)
        r.fail(yamlu::Reader::index("planners", i),
               "'" + p + "' is no planner (" + enum_choices<PlannerKind>() + ")");
      s.planners.push_back(*kind);
    }
  }
  if (root["seeds"]) s.seeds = r.to_int(root["seeds"], "seeds");
  if (s.seeds < 1 || s.seeds > 1000) r.fail("seeds", "must lie in [1, 1000]");
  if (root["timeout_s"]) s.timeout_s = r.to_double(root["timeout_s"], "timeout_s");
  if (!(s.timeout_s > 0)) r.fail("timeout_s", "must be > 0");
  const YAML::Node base = root["config"];
  if (base && !base.IsMap()) r.fail("config", "expected a mapping of config sections");
  const YAML::Node worlds = root["worlds"];
  if (!worlds || !worlds.IsSequence() || worlds.size() == 0)
    r.fail("worlds", "expected a non-empty list");
  std::set<std::string> names;
  for (std::size_t i = 0; i < worlds.size(); ++i) {
    const std::string where = yamlu::Reader::index("worlds", i);
    const YAML::Node w = worlds[i];
    r.require_map(w, where);
    r.check_keys(w, {"name", "world", "meters_per_pixel", "config", "timeout_s"}, where);
    if (!w["world"]) r.fail(where, "missing key 'world'");
    SuiteWorld sw;
    sw.spec = r.to_string(w["world"], yamlu::Reader::join(where, "world"));
    sw.name = w["name"] ? r.to_string(w["name"], yamlu::Reader::join(where, "name"))
                        : std::filesystem::path(sw.spec).stem().string();
    if (sw.name.empty() || sw.name.find_first_of("/\\ ,") != std::string::npos)
      r.fail(yamlu::Reader::join(where, "name"),
             "'" + sw.name + "' must be a plain folder name (no spaces, commas or slashes)");
    if (!names.insert(sw.name).second)
      r.fail(yamlu::Reader::join(where, "name"), "'" + sw.name + "' is used twice");
    if (w["meters_per_pixel"])
      sw.meters_per_pixel =
          r.to_double(w["meters_per_pixel"], yamlu::Reader::join(where, "meters_per_pixel"));
    if (sw.meters_per_pixel < 0)
      r.fail(yamlu::Reader::join(where, "meters_per_pixel"), "must be >= 0");
    sw.timeout_s = w["timeout_s"]
                       ? r.to_double(w["timeout_s"], yamlu::Reader::join(where, "timeout_s"))
                       : s.timeout_s;
    if (!(sw.timeout_s > 0)) r.fail(yamlu::Reader::join(where, "timeout_s"), "must be > 0");
    if (w["config"] && !w["config"].IsMap())
      r.fail(yamlu::Reader::join(where, "config"), "expected a mapping of config sections");
    sw.config_yaml = to_yaml(merge_config(base, w["config"]));
    if (!sw.config_yaml.empty())
      parse_config(sw.config_yaml, path + ": " + where + ".config");  // errors now, not per run
    if (sw.spec.rfind("data:", 0) == 0) {
      const auto file = std::filesystem::path(data_dir) / sw.spec.substr(5);
      sw.spec = file.string();
      if (data_dir.empty() || !std::filesystem::exists(file)) {
        sw.available = false;
        sw.missing = "data file " + file.string() + " not found (set GRIDNBV_DATA or --data)";
      }
    }
    s.worlds.push_back(std::move(sw));
  }
  return s;
}

CurveFigures curve_figures(const nlohmann::json& summary) {
  CurveFigures f;
  if (!summary.contains("coverage_curve")) return f;
  for (const auto& p : summary["coverage_curve"]) {
    const double floor = p.value("floor", 0.0);
    if (!f.scans_to_90 && floor >= 0.90)
      f.scans_to_90 = p.value("scan", 0.0), f.t90_s = p.value("time_s", 0.0),
      f.path_to_90_m = p.value("path_m", 0.0);
    if (!f.scans_to_95 && floor >= 0.95)
      f.scans_to_95 = p.value("scan", 0.0), f.t95_s = p.value("time_s", 0.0),
      f.path_to_95_m = p.value("path_m", 0.0);
  }
  return f;
}

std::vector<std::pair<std::string, nlohmann::json>> flatten_scalars(const nlohmann::json& j) {
  std::vector<std::pair<std::string, nlohmann::json>> out;
  std::function<void(const nlohmann::json&, const std::string&)> walk =
      [&](const nlohmann::json& n, const std::string& name) {
        if (n.is_object()) {
          for (auto it = n.begin(); it != n.end(); ++it)
            walk(it.value(), name.empty() ? it.key() : name + "." + it.key());
        } else if (!n.is_array()) {
          out.emplace_back(name, n);
        }
      };
  walk(j, "");
  return out;
}

namespace {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return q + "\"";
}

std::string fmt(double v, int prec = 6) {
  std::ostringstream o;
  o << std::setprecision(prec) << v;
  return o.str();
}

std::string json_text(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_float()) return fmt(v.get<double>(), 8);
  return v.dump();
}

std::string opt(const std::optional<double>& v) { return v ? fmt(*v, 8) : ""; }

}  // namespace

std::string results_csv(const std::vector<RunRecord>& runs) {
  const std::vector<std::string> fixed = {"world",  "planner",      "seed",        "status",
                                          "reason", "start_x",      "start_y",     "start_yaw_deg",
                                          "wall_s", "scans_to_90",  "scans_to_95", "t90_s",
                                          "t95_s",  "path_to_90_m", "path_to_95_m"};
  std::vector<std::string> keys;  // summary scalars, in order of first appearance
  std::set<std::string> have(fixed.begin(), fixed.end());
  for (const auto& r : runs)
    for (const auto& [k, v] : flatten_scalars(r.summary))
      if (have.insert(k).second) keys.push_back(k);
  std::ostringstream o;
  for (std::size_t i = 0; i < fixed.size(); ++i) o << (i ? "," : "") << fixed[i];
  for (const auto& k : keys) o << ',' << csv_field(k);
  o << '\n';
  for (const auto& r : runs) {
    const CurveFigures f = curve_figures(r.summary);
    o << csv_field(r.world) << ',' << to_string(r.planner) << ',' << r.seed << ','
      << to_string(r.status) << ',' << csv_field(r.reason) << ',' << fmt(r.start.x, 8) << ','
      << fmt(r.start.y, 8) << ',' << fmt(rad2deg(r.start.yaw), 6) << ',' << fmt(r.wall_s, 5) << ','
      << opt(f.scans_to_90) << ',' << opt(f.scans_to_95) << ',' << opt(f.t90_s) << ','
      << opt(f.t95_s) << ',' << opt(f.path_to_90_m) << ',' << opt(f.path_to_95_m);
    std::map<std::string, nlohmann::json> vals;
    for (auto& [k, v] : flatten_scalars(r.summary)) vals[k] = v;
    for (const auto& k : keys) o << ',' << (vals.count(k) ? csv_field(json_text(vals[k])) : "");
    o << '\n';
  }
  return o.str();
}

std::string curves_csv(const std::vector<RunRecord>& runs) {
  std::ostringstream o;
  o << "world,planner,seed,scan,time_s,path_m,floor,walls\n";
  for (const auto& r : runs) {
    if (r.status != RunStatus::kOk || !r.summary.contains("coverage_curve")) continue;
    for (const auto& p : r.summary["coverage_curve"])
      o << csv_field(r.world) << ',' << to_string(r.planner) << ',' << r.seed << ','
        << p.value("scan", 0) << ',' << fmt(p.value("time_s", 0.0), 8) << ','
        << fmt(p.value("path_m", 0.0), 8) << ',' << fmt(p.value("floor", 0.0), 6) << ','
        << fmt(p.value("walls", 0.0), 6) << '\n';
  }
  return o.str();
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  if (n == 0) return std::numeric_limits<double>::quiet_NaN();
  return n % 2 ? v[n / 2] : (std::isinf(v[n / 2]) ? kInf : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

std::string cell(double v, int prec) {
  if (std::isnan(v)) return "-";
  if (std::isinf(v)) return "never";
  std::ostringstream o;
  o << std::fixed << std::setprecision(prec) << v;
  return o.str();
}

struct Metric {
  const char* label;
  std::function<std::optional<double>(const RunRecord&)> get;  // nothing: the run has no value
  int prec;
};

std::optional<double> num(const nlohmann::json& s, const std::string& dotted) {
  const nlohmann::json* n = &s;
  std::stringstream ss(dotted);
  std::string part;
  while (std::getline(ss, part, '.')) {
    if (!n->is_object() || !n->contains(part)) return std::nullopt;
    n = &(*n)[part];
  }
  if (n->is_number()) return n->get<double>();
  if (n->is_boolean()) return n->get<bool>() ? 1.0 : 0.0;
  return std::nullopt;
}

}  // namespace

std::string world_table_markdown(const std::string& world, const std::vector<PlannerKind>& planners,
                                 const std::vector<RunRecord>& runs) {
  // "Never reached" counts as infinitely late in the medians (a planner that stalls must not
  // look good by dropping its failures).
  auto reached = [](std::optional<double> CurveFigures::*m) {
    return [m](const RunRecord& r) -> std::optional<double> {
      if (r.status != RunStatus::kOk) return std::nullopt;
      const CurveFigures f = curve_figures(r.summary);
      return f.*m ? *(f.*m) : kInf;
    };
  };
  auto field = [](const std::string& key, double scale) {
    return [key, scale](const RunRecord& r) -> std::optional<double> {
      if (r.status != RunStatus::kOk) return std::nullopt;
      const auto v = num(r.summary, key);
      return v ? std::optional<double>(*v * scale) : std::nullopt;
    };
  };
  const std::vector<Metric> metrics = {
      {"scans to 90 % floor", reached(&CurveFigures::scans_to_90), 0},
      {"scans to 95 % floor", reached(&CurveFigures::scans_to_95), 0},
      {"path to 95 % floor [m]", reached(&CurveFigures::path_to_95_m), 1},
      {"mission time to 90 % floor [s]", reached(&CurveFigures::t90_s), 0},
      {"final floor coverage [%]", field("coverage.floor", 100), 1},
      {"final wall coverage [%]", field("coverage.walls", 100), 1},
      {"depth images", field("scans", 1), 0},
      {"path length [m]", field("path_length_m", 1), 1},
      {"mission time [s]", field("mission_time_s", 1), 0},
      {"planning per decision [ms]", field("planning.per_decision_ms", 1), 1},
      {"model error sigma [cm]", field("model_error.std_m", 100), 2},
      {"ATE [cm]", field("localization.ate_m", 100), 1},
  };
  std::ostringstream o;
  o << "### " << world << "\n\n";
  o << "Median [min, max] over the seeds; in brackets after it, the median's ratio to "
       "strand's.\n\n";
  o << "| figure |";
  for (const auto p : planners) o << ' ' << to_string(p) << " |";
  o << "\n|---|";
  for (std::size_t i = 0; i < planners.size(); ++i) o << "---|";
  o << "\n| runs: ok / finished / all |";
  for (const auto& p : planners) {
    int all = 0, ok = 0, fin = 0;
    for (const auto& r : runs)
      if (r.world == world && r.planner == p) {
        ++all;
        ok += r.status == RunStatus::kOk;
        fin += r.status == RunStatus::kOk && r.summary.value("finished", false);
      }
    o << ' ' << ok << " / " << fin << " / " << all << " |";
  }
  o << '\n';
  std::map<std::string, double> strand_median;
  for (const auto& m : metrics) {
    o << "| " << m.label << " |";
    for (const auto& p : planners) {
      std::vector<double> v;
      for (const auto& r : runs)
        if (r.world == world && r.planner == p)
          if (const auto x = m.get(r)) v.push_back(*x);
      if (v.empty()) {
        o << " - |";
        continue;
      }
      const double med = median(v);
      if (p == PlannerKind::kStrand) strand_median[m.label] = med;
      o << ' ' << cell(med, m.prec) << " [" << cell(*std::min_element(v.begin(), v.end()), m.prec)
        << ", " << cell(*std::max_element(v.begin(), v.end()), m.prec) << "]";
      const auto s = strand_median.find(m.label);
      if (p != PlannerKind::kStrand && s != strand_median.end() && std::isfinite(s->second) &&
          s->second > 0 && std::isfinite(med))
        o << " (" << cell(med / s->second, 2) << "x)";
      o << " |";
    }
    o << '\n';
  }
  // The goals of issue 8, strand against frontier (and volumetric), medians.
  auto med_of = [&](PlannerKind planner, const Metric& m) {
    std::vector<double> v;
    for (const auto& r : runs)
      if (r.world == world && r.planner == planner)
        if (const auto x = m.get(r)) v.push_back(*x);
    return median(v);
  };
  auto has = [&](PlannerKind p) {
    return std::find(planners.begin(), planners.end(), p) != planners.end();
  };
  if (has(PlannerKind::kStrand) && has(PlannerKind::kFrontier)) {
    o << "\nGoals (strand's median against frontier's):\n\n";
    auto ratio_goal = [&](const Metric& m, double limit) {
      const double a = med_of(PlannerKind::kStrand, m), b = med_of(PlannerKind::kFrontier, m);
      const bool known = std::isfinite(a) && std::isfinite(b) && b > 0;
      o << "- " << m.label << ": strand / frontier = "
        << (known ? cell(a / b, 2) : std::string(std::isinf(a) ? "never reached by strand" : "n/a"))
        << " (goal <= " << cell(limit, 1) << "): "
        << (known && a / b <= limit             ? "met"
            : std::isfinite(a) && std::isinf(b) ? "met (frontier never got there)"
                                                : "NOT met")
        << "\n";
    };
    ratio_goal(metrics[1], 0.8);
    ratio_goal(metrics[2], 0.9);
    const double ws = med_of(PlannerKind::kStrand, metrics[5]),
                 wf = med_of(PlannerKind::kFrontier, metrics[5]);
    o << "- final wall coverage: strand " << cell(ws, 1) << " %, frontier " << cell(wf, 1)
      << " % (goal: strand >= frontier): " << (ws >= wf ? "met" : "NOT met") << "\n";
    if (has(PlannerKind::kVolumetric)) {
      const double ps = med_of(PlannerKind::kStrand, metrics[9]),
                   pv = med_of(PlannerKind::kVolumetric, metrics[9]);
      o << "- planning per decision: strand " << cell(ps, 1) << " ms, volumetric " << cell(pv, 1)
        << " ms (goal: below volumetric's): " << (ps < pv ? "met" : "NOT met") << "\n";
    }
    o << '\n';
  }
  return o.str();
}

}  // namespace gridnbv
