#pragma once
// Checks on worlds shared by the world and mesh tests.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gridnbv/world/ray_caster.hpp"
#include "gridnbv/world/world.hpp"

namespace gridnbv::test {

// A start stands on the floor with open space around it: at least `clear_m` to the nearest surface
// in every direction at knee height (not on a laser streak, not in a wall gap, not outside).
inline void expect_open_start(const World& w, const RayCaster& rc, const Pose2& s, double clear_m,
                              double floor_tolerance_m) {
  const Vec3f o(static_cast<float>(s.x), static_cast<float>(s.y),
                static_cast<float>(w.floor_z_m) + 0.5f);
  EXPECT_NEAR(rc.cast_one(o, Vec3f(0, 0, -1), 5.0f), 0.5, floor_tolerance_m)
      << "no floor under the start";
  for (int k = 0; k < 32; ++k) {
    const double a = 2 * std::numbers::pi * k / 32;
    const Vec3f d(static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a)), 0.0f);
    EXPECT_GT(rc.cast_one(o, d, 50.0f), clear_m) << "towards " << a << " rad";
  }
}

}  // namespace gridnbv::test
