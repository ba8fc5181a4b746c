#pragma once
#include <string>
#include <vector>

#include "gridnbv/world/world_spec.hpp"

namespace gridnbv {

// Worlds that need no files (docs/world-format.md):
//  builtin:lab     three rooms and a 20 m corridor, about 170 m2 (the paper's lab, Sec. V-C)
//  builtin:clinic  a hospital-like floor of 720 m2: a 50 m corridor with ten rooms off it
std::vector<std::string> builtin_world_names();
// `name` without the "builtin:" prefix; throws Error for an unknown name.
WorldSpec builtin_world_spec(const std::string& name);
// The lab's YAML text, as compiled in.
const char* builtin_lab_yaml();

}  // namespace gridnbv
