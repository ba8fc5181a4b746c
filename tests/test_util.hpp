#pragma once
// Shared test helpers: temporary folders and the real data in ../shared/data ($GRIDNBV_DATA).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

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

// A SLAM-like map at 0.1 m: unknown (205) all around a closed building (walls 0, free 254) of
// 8 m x 4 m inner size, a 0.8 m gap in its east wall with a laser streak (free, 0.3 m wide) out
// into the unknown, and a free blob beyond the streak's end, cut off by unknown cells.
inline void write_slam_like_map(const TempDir& tmp) {
  const int w = 140, h = 80;
  std::vector<unsigned char> px(static_cast<std::size_t>(w) * h, 205);
  auto set = [&](int c0, int r0, int c1, int r1, unsigned char v) {
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) px[static_cast<std::size_t>(r) * w + c] = v;
  };
  set(19, 19, 100, 60, 0);     // the building's walls ...
  set(20, 20, 99, 59, 254);    // ... and its inside (8 m x 4 m)
  set(100, 36, 100, 43, 254);  // the gap in the east wall
  set(101, 38, 115, 40, 254);  // the streak
  set(120, 30, 135, 50, 254);  // the blob, beyond 0.4 m of unknown
  std::string pgm = "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  pgm.append(px.begin(), px.end());
  write_text(tmp.file("m.pgm"), pgm);
  write_text(tmp.file("m.yaml"), "image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n");
}

}  // namespace gridnbv::test
