#include "gridnbv/core/format.hpp"

#include <cstdio>
#include <sstream>

namespace gridnbv {

std::string fmt_xy(const Vec2& p) {
  std::ostringstream o;
  o.precision(3);
  o << "(" << p.x() << ", " << p.y() << ")";
  return o.str();
}

std::string fmt_g(double v, int digits) {
  std::ostringstream o;
  o.precision(digits);
  o << v;
  return o.str();
}

std::string fmt_hms(double s) {
  const int t = static_cast<int>(s + 0.5);
  char b[32];
  std::snprintf(b, sizeof(b), "%d:%02d:%02d", t / 3600, t / 60 % 60, t % 60);
  return b;
}

}  // namespace gridnbv
