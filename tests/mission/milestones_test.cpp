// Issue 21, item 3: summary.json's milestones of the floor coverage.
#include <gtest/gtest.h>

#include "gridnbv/mission/report_json.hpp"

namespace gridnbv {
namespace {

TEST(Milestones, FirstImageAtEachShareAndTheTimeFrom99PercentToTheEnd) {
  const std::vector<CoveragePoint> curve = {{1, 10.0, 0.0, 0.50, 0.4},
                                            {2, 30.0, 2.0, 0.91, 0.8},
                                            {3, 50.0, 4.0, 0.95, 0.9},
                                            {4, 70.0, 6.0, 0.99, 0.95},
                                            {5, 90.0, 8.0, 1.00, 0.97}};
  const nlohmann::json m = milestones_json(curve, 120.0);
  EXPECT_EQ(m["floor_90"]["scan"], 2);
  EXPECT_DOUBLE_EQ(m["floor_90"]["time_s"].get<double>(), 30.0);
  EXPECT_EQ(m["floor_95"]["scan"], 3);  // exactly 95 % counts
  EXPECT_DOUBLE_EQ(m["floor_95"]["path_m"].get<double>(), 4.0);
  EXPECT_EQ(m["floor_99"]["scan"], 4);
  EXPECT_DOUBLE_EQ(m["after_floor_99_s"].get<double>(), 50.0);
  // Never reached: null, not 0.
  const nlohmann::json never =
      milestones_json(std::vector<CoveragePoint>(curve.begin(), curve.begin() + 2), 40.0);
  EXPECT_TRUE(never["floor_95"].is_null());
  EXPECT_TRUE(never["after_floor_99_s"].is_null());
  EXPECT_TRUE(milestones_json({}, 0.0)["floor_90"].is_null());
}

}  // namespace
}  // namespace gridnbv
