// libFuzzer harness: a floor-plan bitmap built into a world; the first byte picks the format.
#include "fuzz_util.hpp"
#include "gridnbv/world/load.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gridnbv;
  if (size < 1) return 0;
  static const char* kExt[] = {".png", ".pgm", ".bmp", ".jpg"};
  const std::string path =
      fuzz::write(fuzz::scratch(), std::string("plan") + kExt[data[0] % 4], data + 1, size - 1);
  WorldLoadSettings s;
  s.floorplan.meters_per_pixel = 0.05;
  fuzz::expect_only_errors([&] { load_world(path, s); });
  return 0;
}
