#pragma once
#include <span>

#include "gridnbv/core/enum_names.hpp"

namespace gridnbv {

// The next-best-view planners: the paper's (Sec. III-IV) and the baselines (issue 8).
enum class PlannerKind { kStrand, kFrontier, kVolumetric };

inline std::span<const EnumName<PlannerKind>> names_of(PlannerKind) {
  static constexpr EnumName<PlannerKind> kNames[] = {{PlannerKind::kStrand, "strand"},
                                                     {PlannerKind::kFrontier, "frontier"},
                                                     {PlannerKind::kVolumetric, "volumetric"}};
  return kNames;
}
inline const char* to_string(PlannerKind p) { return enum_name(p); }

}  // namespace gridnbv
