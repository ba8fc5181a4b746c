#pragma once
#include <string>
#include <vector>

#include "gridnbv/core/image.hpp"

namespace gridnbv {

// An animated GIF (giflib) of equally sized frames, `delay_cs` hundredths of a second each, in a
// fixed 256-colour palette (a 6x6x6 cube and 40 greys). Written atomically.
void write_gif(const std::string& path, const std::vector<ImageRgb>& frames, int delay_cs = 50);

}  // namespace gridnbv
