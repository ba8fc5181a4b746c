#pragma once
#include <string>

#include "gridnbv/core/image.hpp"

namespace gridnbv {

// PNG through libpng, written atomically.
void write_png(const std::string& path, const ImageRgb& img);

}  // namespace gridnbv
