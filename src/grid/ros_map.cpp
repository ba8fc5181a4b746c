#include "gridnbv/grid/ros_map.hpp"

#include <filesystem>

#include "gridnbv/core/error.hpp"
#include "gridnbv/io/atomic_file.hpp"

namespace gridnbv {

void write_ros_map(const NavGrid& g, const std::string& yaml_path) {
  if (g.empty()) throw Error(yaml_path, "empty grid: no map to write");
  const std::filesystem::path yp(yaml_path);
  const std::string pgm_name = yp.stem().string() + ".pgm";
  const std::string pgm_path = (yp.parent_path() / pgm_name).string();
  write_file_atomic(pgm_path, [&](std::ostream& out) {
    out << "P5\n" << g.width() << " " << g.height() << "\n255\n";
    std::string row(static_cast<std::size_t>(g.width()), '\0');
    for (int y = g.height() - 1; y >= 0; --y) {  // the image's top row is the grid's last
      for (int x = 0; x < g.width(); ++x) {
        const MapCellClass k = map_cell_class(g.cell(x, y));
        const unsigned char v = k == MapCellClass::kOccupied ? 0
                                : k == MapCellClass::kFree   ? 254
                                                             : 205;
        row[static_cast<std::size_t>(x)] = static_cast<char>(v);
      }
      out.write(row.data(), static_cast<std::streamsize>(row.size()));
    }
  });
  write_file_atomic(yaml_path, [&](std::ostream& out) {
    out.precision(10);
    out << "image: " << pgm_name << "\nresolution: " << g.cell_m() << "\norigin: ["
        << g.origin().x() << ", " << g.origin().y()
        << ", 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n";
  });
}

}  // namespace gridnbv
