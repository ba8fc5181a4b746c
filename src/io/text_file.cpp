#include "gridnbv/io/text_file.hpp"

#include <fstream>

namespace gridnbv {

std::string last_line_of(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last.empty() ? "no output" : last;
}

}  // namespace gridnbv
