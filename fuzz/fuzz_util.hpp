#pragma once
// Shared by the libFuzzer harnesses (docs/limits.md, `make fuzz`): the input as a file, and the
// rule that a parser may only fail with gridnbv's own Error.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "gridnbv/core/error.hpp"

namespace gridnbv::fuzz {

// A folder of this process, emptied before each input.
inline std::filesystem::path scratch() {
  static const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("gridnbv_fuzz_" + std::to_string(::getpid()));
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string write(const std::filesystem::path& dir, const std::string& name,
                         const std::uint8_t* data, std::size_t size) {
  const std::string path = (dir / name).string();
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

// Runs `f`; an Error is the expected way to refuse input, anything else escapes to libFuzzer as
// a finding (an uncaught exception aborts).
template <class F>
void expect_only_errors(F&& f) {
  try {
    f();
  } catch (const Error&) {
  }
}

}  // namespace gridnbv::fuzz
