#pragma once
#include <cstdint>
#include <span>
#include <string>

namespace gridnbv {

// RFC 4648 base64 with padding (data URIs, binary arrays in the viewer's data files).
std::string base64(std::span<const std::uint8_t> bytes);

}  // namespace gridnbv
