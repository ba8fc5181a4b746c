// libFuzzer harness: a benchmark suite file (docs/benchmark.md).
#include "fuzz_util.hpp"
#include "gridnbv/benchmark/suite.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gridnbv;
  const auto dir = fuzz::scratch();
  const std::string path = fuzz::write(dir, "suite.yaml", data, size);
  fuzz::expect_only_errors([&] { load_suite(path, dir.string()); });
  return 0;
}
