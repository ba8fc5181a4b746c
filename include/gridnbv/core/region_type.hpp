#pragma once
#include <span>

#include "gridnbv/core/enum_names.hpp"

namespace gridnbv {

// The kinds of region: Sec. IV's room and "floor" (a corridor), and beyond the paper (its outlook
// asks for more types) a hall, a large open area that is not a corridor. Printed as room,
// corridor, hall; "floor", the paper's word, is read as corridor.
enum class RegionType { kRoom, kFloor, kHall };

inline std::span<const EnumName<RegionType>> names_of(RegionType) {
  static constexpr EnumName<RegionType> kNames[] = {{RegionType::kRoom, "room"},
                                                    {RegionType::kFloor, "corridor"},
                                                    {RegionType::kHall, "hall"},
                                                    {RegionType::kFloor, "floor"}};
  return kNames;
}
inline const char* to_string(RegionType t) { return enum_name(t); }

}  // namespace gridnbv
