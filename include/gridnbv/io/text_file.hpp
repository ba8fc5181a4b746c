#pragma once
#include <string>

namespace gridnbv {

// The last non-empty line of a text file (a failed process's error), or "no output".
std::string last_line_of(const std::string& path);

}  // namespace gridnbv
