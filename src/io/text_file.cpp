#include "gridnbv/io/text_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "gridnbv/core/error.hpp"

namespace gridnbv {

std::string read_text_file(const std::string& path, std::uintmax_t max_bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error(path, "is a folder, not a file");
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(path, "no such file");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw Error(path, "cannot read its size: " + ec.message());
  if (size > max_bytes)
    throw Error(path, "is " + std::to_string(size) + " bytes, more than the " +
                          std::to_string(max_bytes) + " a text input may have (docs/limits.md)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, "cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw Error(path, "read failed");
  return ss.str();
}

std::string last_line_of(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last.empty() ? "no output" : last;
}

}  // namespace gridnbv
