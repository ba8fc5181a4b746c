#include "gridnbv/mission/model_file.hpp"

#include <filesystem>
#include <fstream>

#include "gridnbv/core/error.hpp"
#include "gridnbv/eval/model_error.hpp"
#include "gridnbv/io/atomic_file.hpp"
#include "gridnbv/io/cloud_io.hpp"

namespace gridnbv {

void write_model_ply(const std::string& path, const CloudVisitor& model, double res, bool raw,
                     const MergedSlabFn& each_slab) {
  if (raw) {
    write_ply_points(path, model);
    if (each_slab) merge_model_slabs(model, res, each_slab);
    return;
  }
  // The vertex count heads the file: the points go to a side file first.
  const std::string body = temp_path_for(path + ".points");  // removed as stale if we die
  std::size_t n = 0;
  try {
    {
      std::ofstream f(body, std::ios::binary | std::ios::trunc);
      if (!f) throw Error(path, "cannot open " + body + " for writing");
      merge_model_slabs(model, res,
                        [&](const PointCloud& slab, std::span<const std::uint32_t> first) {
                          for (const Vec3f& p : slab.points)
                            f.write(reinterpret_cast<const char*>(p.data()), 12);
                          n += slab.size();
                          if (each_slab) each_slab(slab, first);
                        });
      f.flush();
      if (!f) throw Error(path, "write failed (disk full?)");
    }
    write_file_atomic(path, [&](std::ostream& out) {
      out << "ply\nformat binary_little_endian 1.0\ncomment written by gridnbv: the merged model, "
             "one point per "
          << res << " m cube\nelement vertex " << n
          << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
      std::ifstream in(body, std::ios::binary);
      if (n > 0) out << in.rdbuf();
    });
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(body, ec);
    throw;
  }
  std::error_code ec;
  std::filesystem::remove(body, ec);
}

}  // namespace gridnbv
