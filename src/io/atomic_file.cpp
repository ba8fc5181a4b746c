#include "gridnbv/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "gridnbv/core/error.hpp"

namespace gridnbv {

namespace fs = std::filesystem;

namespace {

// Data on disk before the rename makes it visible, and the rename itself on disk after: a crash
// or power cut leaves the old file or the new one, never an empty one.
bool fsync_path(const std::string& p, int flags) {
  const int fd = ::open(p.c_str(), flags | O_CLOEXEC);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  ::close(fd);
  return ok;
}

}  // namespace

std::string temp_path_for(const std::string& path) {
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path() && !fs::is_directory(target.parent_path(), ec))
    throw Error(path, "folder " + target.parent_path().string() + " does not exist");
  return path + ".tmp." + std::to_string(::getpid());
}

void commit_temp_file(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  if (!fsync_path(tmp, O_RDONLY)) {
    fs::remove(tmp, ec);
    throw Error(path, "cannot write: fsync failed");
  }
  const fs::path target(path);
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw Error(path, "cannot write: " + ec.message());
  }
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  fsync_path(dir.string(), O_RDONLY | O_DIRECTORY);  // best effort: some file systems refuse
}

void write_path_atomic(const std::string& path,
                       const std::function<void(const std::string&)>& write) {
  const std::string tmp = temp_path_for(path);
  try {
    write(tmp);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
  commit_temp_file(tmp, path);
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
