#pragma once
#include <cstdint>
#include <string>

namespace gridnbv {

// Text inputs (configs, worlds, suites, pose files) are at most this large (docs/limits.md).
inline constexpr std::uintmax_t kMaxTextFileBytes = 64u << 20;

// The whole file; Error naming it if it is a folder, missing, unreadable or over max_bytes.
std::string read_text_file(const std::string& path, std::uintmax_t max_bytes = kMaxTextFileBytes);

// The last non-empty line of a text file (a failed process's error), or "no output".
std::string last_line_of(const std::string& path);

}  // namespace gridnbv
