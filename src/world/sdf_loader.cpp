// Gazebo SDF worlds and models: collision geometry only (visual meshes are often left out of
// copies, and collisions are what a laser should hit in simulation anyway).
#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "gridnbv/core/error.hpp"
#include "gridnbv/world/mesh_loader.hpp"

namespace gridnbv {

namespace fs = std::filesystem;

namespace {

using tinyxml2::XMLElement;

class SdfReader {
 public:
  SdfReader(std::string path, const MeshLoadSettings& s, const WorldLimits& l)
      : path_(std::move(path)), s_(s), limits_(l) {
    for (const auto& p : s.model_paths) roots_.emplace_back(p);
    for (const char* env :
         {"GAZEBO_MODEL_PATH", "GZ_SIM_RESOURCE_PATH", "IGN_GAZEBO_RESOURCE_PATH"})
      if (const char* v = std::getenv(env)) {
        std::stringstream ss(v);
        std::string item;
        while (std::getline(ss, item, ':'))
          if (!item.empty()) roots_.emplace_back(item);
      }
    const fs::path dir = fs::absolute(path_).parent_path();
    roots_.push_back(dir.parent_path() / "models");
    roots_.push_back(dir / "models");
    roots_.push_back(dir);
    // A model's own model.sdf names its meshes model://NAME/...: NAME is its folder, so the
    // folder holding it is a root too.
    roots_.push_back(dir.parent_path());
  }

  World read() {
    tinyxml2::XMLDocument doc;
    std::error_code ec;
    if (!fs::is_regular_file(path_, ec)) throw Error(path_, "no such file");
    if (doc.LoadFile(path_.c_str()) != tinyxml2::XML_SUCCESS)
      throw Error(path_, std::string("XML error: ") + doc.ErrorStr());
    const XMLElement* sdf = doc.FirstChildElement("sdf");
    if (!sdf) throw Error(path_, "no <sdf> root element");
    if (const XMLElement* world = sdf->FirstChildElement("world")) {
      for (auto* e = world->FirstChildElement(); e; e = e->NextSiblingElement()) {
        const std::string tag = e->Name();
        if (tag == "model") read_model(e, Eigen::Affine3d::Identity(), path_, 0);
        if (tag == "include") read_include(e, Eigen::Affine3d::Identity(), path_, 0);
      }
    } else if (const XMLElement* model = sdf->FirstChildElement("model")) {
      read_model(model, Eigen::Affine3d::Identity(), path_, 0);
    } else {
      throw Error(path_, "<sdf> holds neither a <world> nor a <model>");
    }
    report_missing();
    add_planes();
    if (world_.mesh.empty()) throw Error(path_, "no collision geometry found");
    check_world_extent(world_.mesh, path_, limits_);  // before rasters over its extent
    settle_mesh_floor(world_, ground_z_, s_.floor, path_);
    world_.name = fs::path(path_).stem().string();
    return std::move(world_);
  }

 private:
  [[noreturn]] void fail(const std::string& file, const std::string& what) const {
    throw Error(file, what);
  }

  Eigen::Affine3d pose_of(const XMLElement* e, const std::string& file) const {
    const XMLElement* p = e->FirstChildElement("pose");
    if (!p || !p->GetText()) return Eigen::Affine3d::Identity();
    std::stringstream ss(p->GetText());
    double v[6];
    for (double& x : v)
      if (!(ss >> x) || !std::isfinite(x))
        fail(file, std::string("<pose> of <") + e->Name() + "> needs six numbers");
    return Eigen::Affine3d(iso3_from_xyzrpy(v[0], v[1], v[2], v[3], v[4], v[5]).matrix());
  }

  std::vector<double> numbers(const XMLElement* parent, const char* tag, std::size_t n,
                              const std::string& file) const {
    const XMLElement* e = parent->FirstChildElement(tag);
    std::vector<double> out;
    if (!e || !e->GetText())
      fail(file, std::string("<") + parent->Name() + "> needs <" + tag + ">");
    std::stringstream ss(e->GetText());
    for (std::string tok; ss >> tok;) {  // each token one whole number ("1g300" is none)
      char* end = nullptr;
      out.push_back(std::strtod(tok.c_str(), &end));
      if (end != tok.c_str() + tok.size())
        fail(file, std::string("<") + tag + ">: '" + tok + "' is not a number");
    }
    if (out.size() != n ||
        std::any_of(out.begin(), out.end(), [](double d) { return !std::isfinite(d); }))
      fail(file, std::string("<") + tag + "> needs " + std::to_string(n) + " numbers");
    return out;
  }

  // model://name/rest -> a file under one of the roots; file:// and relative paths as given.
  // None when it is not there.
  std::optional<fs::path> resolve(const std::string& uri, const std::string& file) const {
    std::error_code ec;
    if (uri.rfind("model://", 0) == 0) {
      const std::string rest = uri.substr(8);
      for (const auto& r : roots_)
        if (fs::exists(r / rest, ec)) return r / rest;
      return std::nullopt;
    }
    fs::path p = uri.rfind("file://", 0) == 0 ? fs::path(uri.substr(7)) : fs::path(uri);
    if (p.is_relative()) p = fs::path(file).parent_path() / p;
    if (!fs::exists(p, ec)) return std::nullopt;
    return p;
  }

  // The model's name in model://NAME/..., lower case.
  static std::string model_name(const std::string& uri) {
    std::string n = uri.rfind("model://", 0) == 0 ? uri.substr(8) : uri;
    n = n.substr(0, n.find('/'));
    std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return std::tolower(c); });
    return n;
  }

  void add_missing(const std::string& uri, const std::string& file) {
    if (missing_uris_.insert(uri).second) missing_.push_back("'" + uri + "' (in " + file + ")");
  }

  // Everything that could not be found, at once: refused, or skipped with a warning.
  void report_missing() {
    if (missing_.empty()) return;
    std::string list, searched;
    for (const auto& m : missing_) list += (list.empty() ? "" : ", ") + m;
    for (const auto& r : roots_) searched += (searched.empty() ? "" : ", ") + r.string();
    const std::string what = std::to_string(missing_.size()) + " model" +
                             (missing_.size() == 1 ? "" : "s") + " or mesh" +
                             (missing_.size() == 1 ? "" : "es") + " not found: " + list +
                             " (searched " + searched + ")";
    if (!s_.skip_missing_models)
      fail(path_, what + "; add their folders with --model-path, or --skip-missing-models");
    world_.warnings.push_back(what + "; skipped (--skip-missing-models)");
  }

  // A horizontal plane under everything else is the ground plane (Gazebo's ground_plane model
  // is a 100 m plane); any other plane is a surface of its own.
  void add_planes() {
    const Bounds3 b = world_.mesh.bounds();
    for (const Plane& pl : planes_) {
      const Vec3 n = pl.T.linear() * Vec3::UnitZ();
      const Vec3 c = pl.T.translation();
      const bool under_all = !b.empty() && n.z() > 0.999 && c.z() <= b.min.z() + 0.05 &&
                             c.x() - pl.hx <= b.min.x() && c.x() + pl.hx >= b.max.x() &&
                             c.y() - pl.hy <= b.min.y() && c.y() + pl.hy >= b.max.y();
      if (under_all) {
        ground_z_ = ground_z_ ? std::min(*ground_z_, c.z()) : c.z();
        continue;
      }
      const auto q = [&](double x, double y) -> Vec3f {
        return (pl.T * Vec3(x, y, 0)).cast<float>();
      };
      world_.mesh.add_quad(q(-pl.hx, -pl.hy), q(pl.hx, -pl.hy), q(pl.hx, pl.hy), q(-pl.hx, pl.hy));
    }
  }

  static bool remote(const std::string& uri) {
    return uri.rfind("http://", 0) == 0 || uri.rfind("https://", 0) == 0;
  }

  void read_include(const XMLElement* inc, const Eigen::Affine3d& T_parent, const std::string& file,
                    int depth) {
    const XMLElement* u = inc->FirstChildElement("uri");
    if (!u || !u->GetText()) fail(file, "<include> without <uri>");
    const std::string uri = u->GetText();
    if (remote(uri)) {
      std::string lower = uri;
      std::transform(lower.begin(), lower.end(), lower.begin(),
                     [](unsigned char c) { return std::tolower(c); });
      if (lower.find("ground plane") != std::string::npos ||
          lower.find("ground_plane") != std::string::npos) {
        set_ground(T_parent, inc, file);
        world_.notes.push_back("fuel model '" + uri + "': a ground plane");
      } else if (const auto k = lower.find("/models/");
                 k == std::string::npos ||
                 !light(lower.substr(k + 8, lower.find('/', k + 8) - k - 8))) {
        world_.notes.push_back("fuel model '" + uri + "' skipped (no network access)");
      }
      return;
    }
    const auto found = resolve(uri, file);
    if (!found) {
      const std::string name = model_name(uri);
      if (name == "ground_plane")
        set_ground(T_parent, inc, file);
      else if (!light(name))
        add_missing(uri, file);
      return;
    }
    const fs::path dir = *found;
    fs::path sdf_file = dir / "model.sdf";
    std::error_code ec;
    if (fs::is_regular_file(dir, ec)) sdf_file = dir;
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile(sdf_file.c_str()) != tinyxml2::XML_SUCCESS)
      fail(sdf_file.string(), std::string("XML error: ") + doc.ErrorStr());
    const XMLElement* sdf = doc.FirstChildElement("sdf");
    const XMLElement* model = sdf ? sdf->FirstChildElement("model") : nullptr;
    if (!model) fail(sdf_file.string(), "no <sdf><model>");
    // An <include>'s own pose replaces the included model's pose.
    const bool has_pose = inc->FirstChildElement("pose") != nullptr;
    read_model(model, has_pose ? T_parent * pose_of(inc, file) : T_parent, sdf_file.string(),
               depth + 1, !has_pose);
  }

  // Gazebo's light models carry no geometry.
  static bool light(const std::string& name) { return name == "sun" || name == "light"; }

  void set_ground(const Eigen::Affine3d& T_parent, const XMLElement* inc, const std::string& file) {
    const double z = (T_parent * pose_of(inc, file)).translation().z();
    ground_z_ = ground_z_ ? std::min(*ground_z_, z) : z;
  }

  void read_model(const XMLElement* model, const Eigen::Affine3d& T_parent, const std::string& file,
                  int depth, bool use_own_pose = true) {
    if (depth > 32) fail(file, "models nested more than 32 deep (an include cycle?)");
    if (++models_ > limits_.max_sdf_models)
      fail(file, "more than limits.max_sdf_models (" + std::to_string(limits_.max_sdf_models) +
                     ") models, includes expanded");
    const Eigen::Affine3d T = use_own_pose ? T_parent * pose_of(model, file) : T_parent;
    for (auto* e = model->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string tag = e->Name();
      if (tag == "link") read_link(e, T, file);
      if (tag == "model") read_model(e, T, file, depth + 1);
      if (tag == "include") read_include(e, T, file, depth);
    }
  }

  void read_link(const XMLElement* link, const Eigen::Affine3d& T_model, const std::string& file) {
    const Eigen::Affine3d T_link = T_model * pose_of(link, file);
    for (auto* c = link->FirstChildElement("collision"); c;
         c = c->NextSiblingElement("collision")) {
      const Eigen::Affine3d T = T_link * pose_of(c, file);
      const XMLElement* g = c->FirstChildElement("geometry");
      if (!g) fail(file, "<collision> without <geometry>");
      add_geometry(g, T, file);
    }
  }

  void add_geometry(const XMLElement* g, const Eigen::Affine3d& T, const std::string& file) {
    const Iso3 Ti(T.matrix());
    if (const auto* box = g->FirstChildElement("box")) {
      const auto v = numbers(box, "size", 3, file);
      world_.mesh.add_box(Ti, Vec3(v[0], v[1], v[2]) * 0.5);
    } else if (const auto* cyl = g->FirstChildElement("cylinder")) {
      world_.mesh.add_cylinder(Ti, numbers(cyl, "radius", 1, file)[0],
                               numbers(cyl, "length", 1, file)[0]);
    } else if (const auto* sph = g->FirstChildElement("sphere")) {
      // A sphere as a short cylinder stack is enough for a laser at centimetre accuracy.
      const double r = numbers(sph, "radius", 1, file)[0];
      for (int k = -3; k <= 3; ++k) {
        const double z = r * k / 4.0, rr = std::sqrt(std::max(0.0, r * r - z * z));
        Iso3 Tk = Ti * Eigen::Translation3d(0, 0, z);
        world_.mesh.add_cylinder(Tk, rr, r / 4.0, 16);
      }
    } else if (const auto* plane = g->FirstChildElement("plane")) {
      std::vector<double> size = {100, 100};
      if (plane->FirstChildElement("size")) size = numbers(plane, "size", 2, file);
      Eigen::Affine3d Tp = T;
      if (plane->FirstChildElement("normal")) {
        const auto nv = numbers(plane, "normal", 3, file);
        const Vec3 nrm(nv[0], nv[1], nv[2]);
        if (!(nrm.norm() > 0)) fail(file, "<plane> <normal> must not be zero");
        Tp = T * Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), nrm.normalized());
      }
      planes_.push_back({Tp, size[0] / 2, size[1] / 2});
    } else if (const auto* mesh = g->FirstChildElement("mesh")) {
      const XMLElement* u = mesh->FirstChildElement("uri");
      if (!u || !u->GetText()) fail(file, "<mesh> without <uri>");
      const std::string uri = u->GetText();
      if (remote(uri)) {
        world_.notes.push_back("remote mesh '" + uri + "' skipped (no network access)");
        return;
      }
      Eigen::Affine3d Ts = T;
      if (mesh->FirstChildElement("scale")) {
        const auto sc = numbers(mesh, "scale", 3, file);
        Ts = T * Eigen::Scaling(sc[0], sc[1], sc[2]);
      }
      MeshLoadSettings ms;
      ms.unit_scale = s_.unit_scale;
      const auto found = resolve(uri, file);
      if (!found) {
        add_missing(uri, file);
        return;
      }
      const std::string mpath = found->string();
      auto it = cache_.find(mpath);
      if (it == cache_.end()) it = cache_.emplace(mpath, load_mesh_file(mpath, ms, limits_)).first;
      if (world_.mesh.num_triangles() + it->second.num_triangles() > limits_.max_mesh_triangles)
        fail(file, "more than limits.max_mesh_triangles (" +
                       std::to_string(limits_.max_mesh_triangles) + ") triangles");
      world_.mesh.append(it->second, Ts);
    }
  }

  std::string path_;
  MeshLoadSettings s_;
  WorldLimits limits_;
  std::uint64_t models_ = 0;
  std::vector<fs::path> roots_;
  std::map<std::string, TriangleMesh> cache_;
  World world_;
  struct Plane {
    Eigen::Affine3d T;
    double hx, hy;
  };
  std::vector<Plane> planes_;
  std::vector<std::string> missing_;
  std::set<std::string> missing_uris_;
  std::optional<double> ground_z_;
};

}  // namespace

World load_sdf_world(const std::string& path, const MeshLoadSettings& s, const WorldLimits& l) {
  return SdfReader(path, s, l).read();
}

}  // namespace gridnbv
