#pragma once
// Numbers as the mission log and the notes print them.
#include <string>

#include "gridnbv/core/types.hpp"

namespace gridnbv {

// "(x, y)" with three significant digits.
std::string fmt_xy(const Vec2& p);
// A number with `digits` significant digits, for messages ("1e-300", "0.05", "nan").
std::string fmt_g(double v, int digits = 6);
// "h:mm:ss", rounded to the second.
std::string fmt_hms(double seconds);

}  // namespace gridnbv
