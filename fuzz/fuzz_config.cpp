// libFuzzer harness: a config file (docs/config.md), parsed and validated.
#include "fuzz_util.hpp"
#include "gridnbv/config/config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gridnbv;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::expect_only_errors([&] { parse_config(text, "config.yaml").validate(); });
  return 0;
}
