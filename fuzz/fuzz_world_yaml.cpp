// libFuzzer harness: a native world file (docs/world-format.md) read and built into a world.
#include "fuzz_util.hpp"
#include "gridnbv/world/load.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gridnbv;
  const std::string path = fuzz::write(fuzz::scratch(), "world.yaml", data, size);
  fuzz::expect_only_errors([&] { load_world(path); });
  return 0;
}
