#include "grid_job.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "gridnbv/core/error.hpp"
#include "gridnbv/grid/regions.hpp"
#include "gridnbv/grid/ros_map.hpp"
#include "gridnbv/io/atomic_file.hpp"
#include "gridnbv/io/png.hpp"
#include "gridnbv/render/grid_image.hpp"

namespace gridnbv::cli {

GridProducts write_grid_products(const std::vector<PointCloud>& clouds, const Config& c,
                                 const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error(dir, "cannot create folder: " + ec.message());
  GridProducts out{NavGrid(c.grid), {}};
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& pc : clouds) out.grid.insert(pc);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (out.grid.empty()) throw Error(dir, "the clouds hold no returned points: no grid to build");
  out.doors = find_doors(out.grid, c.doors);
  const RegionMap regions = segment_regions(out.grid, out.doors);

  out.grid.save(dir + "/grid.gnbv");
  write_png(dir + "/grid.png", render_grid(out.grid, out.doors));
  write_ros_map(out.grid, dir + "/map.yaml");

  nlohmann::json j;
  j["cell_m"] = out.grid.cell_m();
  j["origin"] = {out.grid.origin().x(), out.grid.origin().y()};
  j["size_cells"] = {out.grid.width(), out.grid.height()};
  j["explored_m2"] = out.grid.explored_m2();
  j["doors"] = nlohmann::json::array();
  for (const auto& d : out.doors)
    j["doors"].push_back({{"center", {d.center.x(), d.center.y()}},
                          {"normal", {d.normal.x(), d.normal.y()}},
                          {"width_m", d.width_m},
                          {"has_lintel", d.has_lintel},
                          {"side_explored", {d.side_explored[0], d.side_explored[1]}}});
  j["regions"] = nlohmann::json::array();
  for (const auto& r : regions.regions)
    j["regions"].push_back({{"id", r.id},
                            {"area_m2", r.area_m2},
                            {"centroid", {r.centroid.x(), r.centroid.y()}},
                            {"doors", r.doors}});
  std::size_t beams = 0, missing = 0;
  bool has_returned = true;
  for (const auto& pc : clouds) {
    has_returned = has_returned && pc.has_returned();
    beams += pc.size();
    missing += pc.size() - pc.count_returns();
  }
  if (has_returned && beams > 0) {
    const double share = static_cast<double>(missing) / static_cast<double>(beams);
    j["no_return_share"] = share;
    j["region_type"] =
        to_string(share > c.regions.floor_no_return_share ? RegionType::kFloor : RegionType::kRoom);
  }
  write_file_atomic(dir + "/grid.json", [&](std::ostream& o) { o << j.dump(2) << "\n"; });
  std::printf(
      "grid of %zu clouds: %d x %d cells at %.3f m, %.1f m2 explored, %zu doors, %zu regions%s, "
      "%.1f ms\n",
      clouds.size(), out.grid.width(), out.grid.height(), out.grid.cell_m(),
      j["explored_m2"].get<double>(), out.doors.size(), regions.regions.size(),
      j.contains("region_type") ? (", a " + j["region_type"].get<std::string>()).c_str() : "", ms);
  return out;
}

}  // namespace gridnbv::cli
