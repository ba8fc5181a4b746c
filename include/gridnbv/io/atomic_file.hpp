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

}  // namespace gridnbv
