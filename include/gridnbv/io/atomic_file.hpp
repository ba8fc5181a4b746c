#pragma once
#include <functional>
#include <ostream>
#include <string>

namespace gridnbv {

// Writes `path` whole or not at all: the content goes to a temporary file beside it, which is
// renamed over `path` only when `write` returned and the stream is good. Throws Error(path, ...).
void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& write);
// The same for writers that want a file name (libpng): `write` gets the temporary path.
void write_path_atomic(const std::string& path,
                       const std::function<void(const std::string&)>& write);
// The two halves, for a file written over time (an animation frame by frame): the temporary
// name beside `path` (NAME.tmp.PID; its folder must exist), and its move over `path` once it is
// complete (fsync, rename; the temporary file is removed on failure).
std::string temp_path_for(const std::string& path);
void commit_temp_file(const std::string& tmp, const std::string& path);

}  // namespace gridnbv
