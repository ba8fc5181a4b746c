#include "gridnbv/core/format.hpp"

#include <sstream>

namespace gridnbv {

std::string fmt_xy(const Vec2& p) {
  std::ostringstream o;
  o.precision(3);
  o << "(" << p.x() << ", " << p.y() << ")";
  return o.str();
}

}  // namespace gridnbv
