// libFuzzer harness: the text cloud readers (io/cloud_io.hpp): libpointmatcher CSV and 3DTK .3d
// with its .frames or .pose. The first byte picks the reader; for 3DTK the bytes after the first
// NUL are the pose file beside the scan.
#include <algorithm>

#include "fuzz_util.hpp"
#include "gridnbv/io/cloud_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gridnbv;
  if (size < 1) return 0;
  const int pick = data[0] % 3;
  const std::uint8_t* begin = data + 1;
  const std::uint8_t* end = data + size;
  const auto dir = fuzz::scratch();
  if (pick == 0) {
    const std::string path = fuzz::write(dir, "cloud.csv", begin, size - 1);
    fuzz::expect_only_errors([&] { read_pointmatcher_csv(path); });
    return 0;
  }
  const std::uint8_t* nul = std::find(begin, end, 0);
  const std::string path =
      fuzz::write(dir, "scan000.3d", begin, static_cast<std::size_t>(nul - begin));
  if (nul != end)
    fuzz::write(dir, pick == 1 ? "scan000.frames" : "scan000.pose", nul + 1,
                static_cast<std::size_t>(end - nul - 1));
  fuzz::expect_only_errors([&] { read_3dtk(path); });
  return 0;
}
