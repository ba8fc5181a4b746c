#include "gridnbv/io/mesh_io.hpp"

#include <filesystem>

#include "gridnbv/core/error.hpp"
#include "gridnbv/io/atomic_file.hpp"

namespace gridnbv {

void write_mesh(const std::string& path, const TriangleMesh& m) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".ply") {
    write_file_atomic(path, [&](std::ostream& out) {
      out << "ply\nformat binary_little_endian 1.0\ncomment written by gridnbv\nelement vertex "
          << m.vertices.size()
          << "\nproperty float x\nproperty float y\nproperty float z\nelement face "
          << m.triangles.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
      for (const auto& v : m.vertices) out.write(reinterpret_cast<const char*>(v.data()), 12);
      for (const auto& t : m.triangles) {
        const unsigned char three = 3;
        out.write(reinterpret_cast<const char*>(&three), 1);
        out.write(reinterpret_cast<const char*>(t.data()), 12);
      }
    });
  } else if (ext == ".obj") {
    write_file_atomic(path, [&](std::ostream& out) {
      out << "# written by gridnbv\n";
      out.precision(7);
      for (const auto& v : m.vertices) out << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
      for (const auto& t : m.triangles)
        out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
    });
  } else {
    throw Error(path, "unknown mesh format (use .ply or .obj)");
  }
}

}  // namespace gridnbv
