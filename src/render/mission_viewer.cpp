#include "gridnbv/render/mission_viewer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "gridnbv/core/error.hpp"
#include "gridnbv/grid/regions.hpp"
#include "gridnbv/io/atomic_file.hpp"
#include "gridnbv/io/base64.hpp"
#include "gridnbv/io/png.hpp"
#include "gridnbv/render/grid_image.hpp"

namespace gridnbv {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

double round_to(double v, double unit) { return std::round(v / unit) * unit; }
double cm(double v) { return round_to(v, 0.01); }

std::string data_uri_png(const std::vector<std::uint8_t>& png) {
  return "data:image/png;base64," + base64(png);
}

using Rgba = std::array<std::uint8_t, 4>;

// The grid's legend colours, the palette of every step's cell picture (index = legend code).
const std::vector<Rgba>& legend_palette() {
  static const std::vector<Rgba> p = [] {
    std::vector<Rgba> v;
    for (const auto& l : grid_legend()) v.push_back({l.color[0], l.color[1], l.color[2], 255});
    return v;
  }();
  return p;
}

// Region tints: index 0 transparent, then 255 hues a golden angle apart (neighbours differ).
const std::vector<Rgba>& region_palette() {
  static const std::vector<Rgba> p = [] {
    std::vector<Rgba> v{{0, 0, 0, 0}};
    for (int i = 1; i < 256; ++i) {
      const double h = std::fmod(i * 137.508, 360.0) / 60.0, x = 1 - std::abs(std::fmod(h, 2) - 1);
      const double rgb[6][3] = {{1, x, 0}, {x, 1, 0}, {0, 1, x}, {0, x, 1}, {x, 0, 1}, {1, 0, x}};
      const double* c = rgb[static_cast<int>(h) % 6];
      const auto ch = [](double f) { return static_cast<std::uint8_t>(std::lround(40 + 180 * f)); };
      v.push_back({ch(c[0]), ch(c[1]), ch(c[2]), 70});
    }
    return v;
  }();
  return p;
}

// One model point on its way to data/points.js (the side file's record).
struct ModelRecord {
  float x, y, z;
  std::uint32_t first_image;
  float signed_m;  // NaN: no ground truth
};

// The grid cells' legend codes (grid_legend(): 0 unexplored ... 8 door), window rows from the top.
std::vector<std::uint8_t> cell_codes(const NavGrid& g, const CellWindow& w,
                                     const std::vector<GridDoor>& doors) {
  std::vector<std::uint8_t> v(static_cast<std::size_t>(w.width()) * w.height());
  for (int y = w.y0; y <= w.y1; ++y)
    for (int x = w.x0; x <= w.x1; ++x)
      v[static_cast<std::size_t>(w.y1 - y) * w.width() + (x - w.x0)] =
          static_cast<std::uint8_t>(grid_cell_class(g, x, y));
  const auto door = static_cast<std::uint8_t>(grid_door_class());
  for_each_door_cell(g, doors, [&](int x, int y) {
    if (x >= w.x0 && x <= w.x1 && y >= w.y0 && y <= w.y1)
      v[static_cast<std::size_t>(w.y1 - y) * w.width() + (x - w.x0)] = door;
  });
  return v;
}

// Regions (1 + id mod 255 per cell, 0: none) and the labels of those the explorer typed.
json regions_json(const NavGrid& g, const CellWindow& w, const std::vector<GridDoor>& doors,
                  std::span<const TypedSpot> typed) {
  const RegionMap rm = segment_regions(g, doors);
  std::vector<std::uint8_t> v(static_cast<std::size_t>(w.width()) * w.height(), 0);
  for (int y = w.y0; y <= w.y1; ++y)
    for (int x = w.x0; x <= w.x1; ++x)
      if (const int id = rm.at(x, y); id >= 0)
        v[static_cast<std::size_t>(w.y1 - y) * w.width() + (x - w.x0)] =
            static_cast<std::uint8_t>(1 + id % 255);
  json list = json::array();
  int counts[3] = {0, 0, 0};
  std::vector<int> labelled;
  for (const auto& t : typed) {
    const int id = rm.at_point(t.spot);
    const int n = ++counts[static_cast<int>(t.type)];
    if (id < 0 || std::find(labelled.begin(), labelled.end(), id) != labelled.end()) continue;
    labelled.push_back(id);
    for (const auto& r : rm.regions)
      if (r.id == id)
        list.push_back({{"id", id},
                        {"type", to_string(t.type)},
                        {"label", std::string(to_string(t.type)) + " " + std::to_string(n)},
                        {"x", cm(r.centroid.x())},
                        {"y", cm(r.centroid.y())},
                        {"area_m2", round_to(r.area_m2, 0.1)}});
  }
  return {{"labels", data_uri_png(encode_png_indexed(w.width(), w.height(), region_palette(), v))},
          {"list", list}};
}

const char* outcome_name(ViewPlan::Outcome o) {
  switch (o) {
    case ViewPlan::Outcome::kView:
      return "view";
    case ViewPlan::Outcome::kRetry:
      return "retry";
    case ViewPlan::Outcome::kDone:
      return "done";
  }
  return "done";
}

json plan_json(const NavGrid& g, const ViewPlan& p) {
  json j = {{"outcome", outcome_name(p.outcome)},
            {"x", cm(p.position.x())},
            {"y", cm(p.position.y())},
            {"heading", round_to(p.heading, 1e-3)},
            {"quality", round_to(p.quality, 1e-4)},
            {"note", p.note}};
  json path = json::array();
  for (const Vec2& q : p.path.waypoints) path.push_back({cm(q.x()), cm(q.y())});
  j["path"] = path;
  if (p.outcome == ViewPlan::Outcome::kView) {
    json beams = json::array();
    for (const auto& b : p.beams)
      if (b.kind != SimulatedBeam::kNone)
        beams.push_back({round_to(b.angle, 1e-3), cm(b.range_m), static_cast<int>(b.kind)});
    j["beams"] = beams;
  }
  const NbvResult& r = p.rating;
  float q_max = 0;
  for (const float q : r.lattice_quality) q_max = std::max(q_max, q);
  if (q_max > 0) {
    json cells = json::array();
    for (std::size_t i = 0; i < r.lattice_cells.size(); ++i) {
      if (r.lattice_quality[i] <= 0) continue;
      const Vec2 c = g.cell_center(r.lattice_cells[i].x(), r.lattice_cells[i].y());
      cells.push_back({cm(c.x()), cm(c.y()), std::lround(255.0 * r.lattice_quality[i] / q_max)});
    }
    j["lattice"] = {{"step_m", r.lattice_step_cells * g.cell_m()},
                    {"max_quality", round_to(q_max, 1e-4)},
                    {"cells", cells}};
  }
  return j;
}

std::uint64_t mix(std::uint64_t z) {  // splitmix64's finaliser
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Whether a merged point stays in the browser's model: an even share `keep`, by the point's own
// coordinates (the same points every run, whatever the order).
bool kept(const ModelRecord& r, double keep) {
  if (keep >= 1.0) return true;
  std::uint32_t b[3];
  std::memcpy(b, &r.x, 4), std::memcpy(b + 1, &r.y, 4), std::memcpy(b + 2, &r.z, 4);
  const std::uint64_t h = mix(mix(mix(b[0]) ^ b[1]) ^ b[2]);
  return static_cast<double>(h >> 11) * 0x1.0p-53 < keep;
}

void write_base64(std::ostream& out, std::span<const std::uint8_t> bytes) {
  constexpr std::size_t kChunk = 3 * 65536;  // a multiple of 3: no padding inside
  for (std::size_t i = 0; i < bytes.size(); i += kChunk)
    out << base64(bytes.subspan(i, std::min(kChunk, bytes.size() - i)));
}

}  // namespace

struct MissionViewer::Impl {
  fs::path dir, data;
  ViewerSettings s;
  std::string steps_tmp, model_tmp;
  std::ofstream steps, model;
  int steps_written = 0;
  double cell_m = 0.05;  // the grid's
  std::size_t model_points = 0;
  bool model_has_error = false;
  Vec3f lo = Vec3f::Constant(std::numeric_limits<float>::max()),
        hi = Vec3f::Constant(std::numeric_limits<float>::lowest());

  void write_points(const std::string& path, int images, double voxel_m) const;
  ~Impl() {
    std::error_code ec;
    if (!steps_tmp.empty()) steps.close(), fs::remove(steps_tmp, ec);
    if (!model_tmp.empty()) model.close(), fs::remove(model_tmp, ec);
  }
};

MissionViewer::MissionViewer(std::string dir, const ViewerSettings& s)
    : p_(std::make_unique<Impl>()) {
  if (s.max_points < 1) throw Error("viewer", "max_points must be at least 1");
  p_->dir = fs::path(dir) / "viewer";
  p_->data = p_->dir / "data";
  p_->s = s;
  std::error_code ec;
  fs::create_directories(p_->data, ec);
  if (ec) throw Error(p_->data.string(), "cannot create folder: " + ec.message());
  p_->steps_tmp = temp_path_for((p_->data / "steps.js").string());
  p_->steps.open(p_->steps_tmp, std::ios::binary | std::ios::trunc);
  p_->model_tmp = temp_path_for((p_->data / "points.js").string() + ".records");
  p_->model.open(p_->model_tmp, std::ios::binary | std::ios::trunc);
  if (!p_->steps || !p_->model) throw Error(p_->data.string(), "cannot open files for writing");
}

MissionViewer::~MissionViewer() = default;

void MissionViewer::add_step(const NavGrid& g, const std::vector<GridDoor>& doors,
                             const ViewPlan* plan, const Pose2& robot, const StepFigures& f,
                             std::span<const TypedSpot> typed) {
  if (g.empty()) return;  // an image without a return: nothing to show yet
  p_->cell_m = g.cell_m();
  const CellWindow w = explored_window(g, p_->s.margin_cells);
  json j = {{"image", f.image}, {"mode", f.mode}, {"header", step_header(f)}};
  j["figures"] = {{"floor", f.floor ? json(round_to(*f.floor, 1e-4)) : json()},
                  {"walls", f.walls ? json(round_to(*f.walls, 1e-4)) : json()},
                  {"explored_m2", round_to(f.explored_m2, 0.1)},
                  {"time_s", round_to(f.time_s, 0.1)},
                  {"path_m", cm(f.path_m)}};
  j["pose"] = {cm(robot.x), cm(robot.y), round_to(robot.yaw, 1e-3)};
  const Vec2 corner = g.origin() + Vec2(w.x0, w.y0) * g.cell_m();
  j["grid"] = {{"x", round_to(corner.x(), 1e-4)},
               {"y", round_to(corner.y(), 1e-4)},
               {"w", w.width()},
               {"h", w.height()},
               {"cells", data_uri_png(encode_png_indexed(w.width(), w.height(), legend_palette(),
                                                         cell_codes(g, w, doors)))}};
  j["regions"] = regions_json(g, w, doors, typed);
  json dj = json::array();
  for (const auto& d : doors)
    dj.push_back({{"x", cm(d.center.x())},
                  {"y", cm(d.center.y())},
                  {"nx", round_to(d.normal.x(), 1e-3)},
                  {"ny", round_to(d.normal.y(), 1e-3)},
                  {"width_m", cm(d.width_m)},
                  {"open", d.open()}});
  j["doors"] = dj;
  if (plan) j["plan"] = plan_json(g, *plan);
  p_->steps << "GRIDNBV.steps.push(" << j.dump() << ");\n";
  if (!p_->steps) throw Error(p_->steps_tmp, "write failed (disk full?)");
  ++p_->steps_written;
}

void MissionViewer::add_model(const PointCloud& slab, std::span<const std::uint32_t> first,
                              std::span<const float> signed_m) {
  if (first.size() != slab.size() || (!signed_m.empty() && signed_m.size() != slab.size()))
    throw Error("viewer", "the model slab's fields differ in size");
  p_->model_has_error = p_->model_has_error || !signed_m.empty();
  for (std::size_t i = 0; i < slab.size(); ++i) {
    const Vec3f& q = slab.points[i];
    const ModelRecord r{q.x(), q.y(), q.z(), first[i],
                        signed_m.empty() ? std::numeric_limits<float>::quiet_NaN() : signed_m[i]};
    p_->model.write(reinterpret_cast<const char*>(&r), sizeof r);
    p_->lo = p_->lo.cwiseMin(q), p_->hi = p_->hi.cwiseMax(q);
  }
  p_->model_points += slab.size();
  if (!p_->model) throw Error(p_->model_tmp, "write failed (disk full?)");
}

// data/points.js: the kept points ordered by the image that first saw them (a counting sort over
// the side file, read twice), positions as 16-bit steps of the model's box.
void MissionViewer::Impl::write_points(const std::string& path, int images, double voxel_m) const {
  const double keep =
      model_points == 0 ? 1.0 : std::min(1.0, static_cast<double>(s.max_points) / model_points);
  const auto each = [&](const auto& fn) {
    std::ifstream in(model_tmp, std::ios::binary);
    ModelRecord r;
    while (in.read(reinterpret_cast<char*>(&r), sizeof r))
      if (kept(r, keep)) fn(r);
  };
  std::vector<std::size_t> per_image(static_cast<std::size_t>(std::max(images, 1)), 0);
  each([&](const ModelRecord& r) {
    if (r.first_image >= per_image.size()) per_image.resize(r.first_image + 1, 0);
    ++per_image[r.first_image];
  });
  std::vector<std::size_t> at(per_image.size(), 0);
  for (std::size_t i = 1; i < per_image.size(); ++i) at[i] = at[i - 1] + per_image[i - 1];
  const std::size_t n = at.back() + per_image.back();
  float scale[3], lo_[3] = {lo.x(), lo.y(), lo.z()};
  for (int k = 0; k < 3; ++k)
    scale[k] = n == 0 ? 1.0f : std::max((hi[k] - lo[k]) / 65535.0f, 1e-6f);
  std::vector<std::uint8_t> xyz(6 * n), err(model_has_error ? n : 0);
  each([&](const ModelRecord& r) {
    const std::size_t i = at[r.first_image]++;
    const float v[3] = {r.x, r.y, r.z};
    for (int k = 0; k < 3; ++k) {
      const auto q = static_cast<std::uint16_t>(
          std::clamp(std::lround((v[k] - lo_[k]) / scale[k]), 0L, 65535L));
      xyz[6 * i + 2 * k] = q & 0xff, xyz[6 * i + 2 * k + 1] = q >> 8;  // little-endian
    }
    if (!err.empty())
      err[i] = std::isnan(r.signed_m)
                   ? static_cast<std::uint8_t>(-128)
                   : static_cast<std::uint8_t>(static_cast<std::int8_t>(
                         std::clamp(std::lround(r.signed_m * 1000.0), -127L, 127L)));
  });
  json cumulative = json::array();
  std::size_t sum = 0;
  for (const std::size_t c : per_image) cumulative.push_back(sum += c);
  const json head = {{"count", n},
                     {"thinned_from", model_points},
                     {"voxel_m", voxel_m},
                     {"min", {lo_[0], lo_[1], lo_[2]}},
                     {"scale", {scale[0], scale[1], scale[2]}},
                     {"per_image", cumulative}};
  write_file_atomic(path, [&](std::ostream& out) {
    std::string h = head.dump();
    h.pop_back();  // the object stays open for the two arrays
    out << "GRIDNBV.points = " << h << ",\"xyz\":\"";
    write_base64(out, xyz);
    out << "\",\"error_mm\":";
    if (err.empty()) {
      out << "null";
    } else {
      out << '"';
      write_base64(out, err);
      out << '"';
    }
    out << "};\n";
  });
}

void MissionViewer::finish(const ViewerMission& m) {
  Impl& p = *p_;
  p.steps.close();
  p.model.close();
  if (!p.steps || !p.model) throw Error(p.data.string(), "write failed (disk full?)");
  p.write_points((p.data / "points.js").string(), m.images, m.merge_resolution_m);
  std::error_code ec;
  fs::remove(p.model_tmp, ec);
  p.model_tmp.clear();
  commit_temp_file(p.steps_tmp, (p.data / "steps.js").string());
  p.steps_tmp.clear();
  json legend = json::array();
  for (const auto& l : grid_legend())
    legend.push_back({{"name", l.name}, {"rgb", {l.color[0], l.color[1], l.color[2]}}});
  json T = json::array();
  const Eigen::Matrix4d Tm = m.T_base_sensor.matrix();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) T.push_back(round_to(Tm(r, c), 1e-6));
  const json mission = {{"format", 1},          {"world_name", m.world_name},
                        {"planner", m.planner}, {"finish_reason", m.finish_reason},
                        {"images", m.images},   {"steps", p.steps_written},
                        {"cell_m", p.cell_m},   {"robot_radius_m", m.robot_radius_m},
                        {"T_base_sensor", T},   {"voxel_m", m.merge_resolution_m},
                        {"legend", legend}};
  write_file_atomic((p.data / "mission.js").string(), [&](std::ostream& out) {
    out << "GRIDNBV.mission = " << mission.dump() << ";\n";
  });
  const auto asset = [&](const char* name, std::span<const char> bytes) {
    write_file_atomic((p.dir / name).string(),
                      [&](std::ostream& out) { out.write(bytes.data(), bytes.size()); });
  };
  asset("index.html", viewer_index_html());
  asset("gridnbv-viewer.js", viewer_script());
}

}  // namespace gridnbv
