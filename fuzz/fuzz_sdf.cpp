// libFuzzer harness: a Gazebo SDF world (collision geometry, includes resolved beside it).
#include "fuzz_util.hpp"
#include "gridnbv/world/load.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gridnbv;
  const std::string path = fuzz::write(fuzz::scratch(), "world.sdf", data, size);
  fuzz::expect_only_errors([&] { load_world(path); });
  return 0;
}
