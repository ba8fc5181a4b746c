// libFuzzer harness: a ROS map_server map. The first byte picks what the rest is: the YAML (with
// a fixed 8 x 8 image beside it) or the image (with a fixed YAML).
#include "fuzz_util.hpp"
#include "gridnbv/world/load.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gridnbv;
  if (size < 1) return 0;
  const auto dir = fuzz::scratch();
  static const std::string yaml =
      "image: map.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: "
      "0.65\nfree_thresh: 0.196\n";
  std::string pgm = "P5\n8 8\n255\n" + std::string(64, '\xff');
  for (int i = 0; i < 8; ++i) pgm[11 + i] = pgm[11 + 56 + i] = pgm[11 + 8 * i] = '\0';
  const bool fuzz_yaml = data[0] % 2 == 0;
  const auto* d = reinterpret_cast<const std::uint8_t*>(fuzz_yaml ? pgm.data() : yaml.data());
  fuzz::write(dir, fuzz_yaml ? "map.pgm" : "map.yaml", d, fuzz_yaml ? pgm.size() : yaml.size());
  const std::string path = fuzz::write(dir, fuzz_yaml ? "map.yaml" : "map.pgm", data + 1, size - 1);
  fuzz::expect_only_errors([&] { load_world(fuzz_yaml ? path : (dir / "map.yaml").string()); });
  return 0;
}
