#pragma once
#include <span>

#include "gridnbv/core/enum_names.hpp"

namespace gridnbv {

// The two kinds of region of Sec. IV: a room, and a "floor" (a corridor, longer than the
// scanner's range).
enum class RegionType { kRoom, kFloor };

inline std::span<const EnumName<RegionType>> names_of(RegionType) {
  static constexpr EnumName<RegionType> kNames[] = {{RegionType::kRoom, "room"},
                                                    {RegionType::kFloor, "floor"}};
  return kNames;
}
inline const char* to_string(RegionType t) { return enum_name(t); }

}  // namespace gridnbv
