// libFuzzer harness: the PLY reader (io/cloud_io.hpp).
#include "fuzz_util.hpp"
#include "gridnbv/io/cloud_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gridnbv;
  const std::string path = fuzz::write(fuzz::scratch(), "cloud.ply", data, size);
  fuzz::expect_only_errors([&] { read_ply(path); });
  return 0;
}
