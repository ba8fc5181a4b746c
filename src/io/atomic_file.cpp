#include "gridnbv/io/atomic_file.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "gridnbv/core/error.hpp"

namespace gridnbv {

namespace fs = std::filesystem;

void write_path_atomic(const std::string& path,
                       const std::function<void(const std::string&)>& write) {
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path() && !fs::is_directory(target.parent_path(), ec))
    throw Error(path, "folder " + target.parent_path().string() + " does not exist");
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  try {
    write(tmp);
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw Error(path, "cannot write: " + ec.message());
  }
}

void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& write) {
  write_path_atomic(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path, "cannot open for writing");
    write(out);
    out.flush();
    if (!out) throw Error(path, "write failed (disk full?)");
  });
}

}  // namespace gridnbv
