#pragma once
// Numbers as the mission log and the notes print them.
#include <string>

#include "gridnbv/core/types.hpp"

namespace gridnbv {

// "(x, y)" with three significant digits.
std::string fmt_xy(const Vec2& p);
// "h:mm:ss", rounded to the second.
std::string fmt_hms(double seconds);

}  // namespace gridnbv
