// libFuzzer harness: a triangle mesh through Assimp; the first byte picks the format.
#include "fuzz_util.hpp"
#include "gridnbv/world/load.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gridnbv;
  if (size < 1) return 0;
  static const char* kExt[] = {".obj", ".stl", ".off", ".dae", ".ply"};
  const std::string path =
      fuzz::write(fuzz::scratch(), std::string("mesh") + kExt[data[0] % 5], data + 1, size - 1);
  // The mesh reader's child stops well before libFuzzer's own -timeout and -rss_limit_mb; worlds
  // up to 50 m. A world's floor rasters reach 1000 x 1000 probe cells from about 100 m on: 0.7 s
  // in Release, over 20 s under the sanitizers on a busy machine (a raster's size, not a parser's
  // bug; HostileInput checks the default limit and a 111 m world that is nearly all outside).
  WorldLoadSettings s;
  s.limits.max_extent_m = 50;
  s.limits.mesh_reader_timeout_s = 10;
  s.limits.mesh_reader_memory_mb = 2048;
  fuzz::expect_only_errors([&] { load_world(path, s); });
  return 0;
}
