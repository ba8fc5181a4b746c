// libFuzzer harness: a Gazebo SDF world (collision geometry, includes resolved beside it).
#include "fuzz_util.hpp"
#include "gridnbv/world/load.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gridnbv;
  const std::string path = fuzz::write(fuzz::scratch(), "world.sdf", data, size);
  // The mesh reader's child stops well before libFuzzer's own -timeout and -rss_limit_mb; worlds
  // up to 200 m (a 566 m one rasterised for 20 s under the sanitizers: time bounded by the
  // extent, not a parser's bug; HostileInput checks the default limit).
  WorldLoadSettings s;
  s.limits.max_extent_m = 200;
  s.limits.mesh_reader_timeout_s = 10;
  s.limits.mesh_reader_memory_mb = 2048;
  fuzz::expect_only_errors([&] { load_world(path, s); });
  return 0;
}
