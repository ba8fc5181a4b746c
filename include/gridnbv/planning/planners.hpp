#pragma once
#include <memory>

#include "gridnbv/planning/frontier.hpp"
#include "gridnbv/planning/planner.hpp"
#include "gridnbv/planning/strand.hpp"
#include "gridnbv/planning/volumetric.hpp"

namespace gridnbv {

// Every planner's settings; each planner reads its own.
struct PlannerSettings {
  NbvSettings strand;  // config section "planner" (Sec. III)
  FrontierSettings frontier;
  VolumetricSettings volumetric;
  void validate() const;
};

std::unique_ptr<Planner> make_planner(PlannerKind kind, const PlannerSettings& s);

}  // namespace gridnbv
