#include "gridnbv/planning/planners.hpp"

#include <array>

#include "gridnbv/core/error.hpp"

namespace gridnbv {

namespace {

struct Entry {
  PlannerKind kind;
  const char* name;
  std::unique_ptr<Planner> (*make)(const PlannerSettings&);
};

// The registry: one row a planner.
constexpr Entry kPlanners[] = {
    {PlannerKind::kStrand, "strand",
     [](const PlannerSettings& s) -> std::unique_ptr<Planner> {
       return std::make_unique<StrandPlanner>(s.strand);
     }},
    {PlannerKind::kFrontier, "frontier",
     [](const PlannerSettings& s) -> std::unique_ptr<Planner> {
       return std::make_unique<FrontierPlanner>(s.frontier);
     }},
    {PlannerKind::kVolumetric, "volumetric",
     [](const PlannerSettings& s) -> std::unique_ptr<Planner> {
       return std::make_unique<VolumetricPlanner>(s.volumetric);
     }},
};

constexpr std::size_t kCount = std::size(kPlanners);
constexpr std::array<EnumName<PlannerKind>, kCount> names() {
  std::array<EnumName<PlannerKind>, kCount> out{};
  for (std::size_t i = 0; i < kCount; ++i) out[i] = {kPlanners[i].kind, kPlanners[i].name};
  return out;
}
constexpr auto kNames = names();

}  // namespace

std::span<const EnumName<PlannerKind>> names_of(PlannerKind) { return kNames; }

void PlannerSettings::validate() const {
  strand.validate();
  frontier.validate();
  volumetric.validate();
}

std::unique_ptr<Planner> make_planner(PlannerKind kind, const PlannerSettings& s) {
  for (const Entry& e : kPlanners)
    if (e.kind == kind) return e.make(s);
  throw Error("planner", "no planner registered for this kind");
}

}  // namespace gridnbv
