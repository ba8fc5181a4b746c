#pragma once
// Shared test helpers: temporary folders and the real data in ../shared/data ($GRIDNBV_DATA).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace gridnbv::test {

inline std::filesystem::path data_dir() {
  if (const char* d = std::getenv("GRIDNBV_DATA")) return d;
  return GRIDNBV_DATA_DIR;
}

// The path of a file of the real data set, or "" (the caller skips) when it is absent.
inline std::string data_file(const std::string& rel) {
  const auto p = data_dir() / rel;
  return std::filesystem::exists(p) ? p.string() : std::string();
}

#define GRIDNBV_REQUIRE_DATA(var, rel)                                                        \
  const std::string var = ::gridnbv::test::data_file(rel);                                    \
  if (var.empty())                                                                            \
    GTEST_SKIP() << "real data " << rel << " not found under " << ::gridnbv::test::data_dir() \
                 << " (set GRIDNBV_DATA): skipped";

// A fresh folder per test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("gridnbv_test_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
             std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// Two 4 m x 4 m rooms joined by a door with a lintel: the smallest world with a FindNewRoom.
inline constexpr const char* kTwoRoomsYaml = R"(gridnbv_world: 1
ceiling_height_m: 2.5
defaults: {wall_height_m: 2.5, wall_thickness_m: 0.15}
walls:
  - {points: [[0, 0], [8, 0], [8, 4], [0, 4]], closed: true}
  - {points: [[4, 0], [4, 4]]}
doors:
  - {center: [4, 2], width_m: 0.9, height_m: 2.0}
start: {x: 1.5, y: 1.5, yaw_deg: 0}
)";

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

}  // namespace gridnbv::test
