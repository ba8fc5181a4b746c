// libFuzzer harness: a poses file (io/poses_file.hpp).
#include "fuzz_util.hpp"
#include "gridnbv/io/poses_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gridnbv;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::expect_only_errors([&] { parse_poses_text(text, "poses.csv"); });
  return 0;
}
