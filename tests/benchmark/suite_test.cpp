// The benchmark suite of issue 8: suite files, figures read off coverage curves, tables, starts.
#include "gridnbv/benchmark/suite.hpp"

#include <gtest/gtest.h>

#include "gridnbv/core/error.hpp"
#include "gridnbv/sim/start_poses.hpp"
#include "gridnbv/world/load.hpp"
#include "test_util.hpp"

namespace gridnbv {
namespace {

std::string error_of(const std::string& path) {
  try {
    load_suite(path, "/nonexistent");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Suite, LoadsWorldsPlannersAndConfigs) {
  test::TempDir tmp;
  test::write_text(tmp.file("s.yaml"), R"(
gridnbv_suite: 1
name: small
planners: [strand, frontier]
seeds: 3
timeout_s: 60
config: {explorer: {max_steps: 50}}
worlds:
  - {name: lab, world: "builtin:lab", config: {explorer: {min_gain_m2: 0.25}}}
  - {name: plan, world: "data:floorplans/none.png", meters_per_pixel: 0.05, timeout_s: 10}
)");
  const Suite s = load_suite(tmp.file("s.yaml"), tmp.path().string());
  EXPECT_EQ(s.name, "small");
  EXPECT_EQ(s.planners, (std::vector<PlannerKind>{PlannerKind::kStrand, PlannerKind::kFrontier}));
  EXPECT_EQ(s.seeds, 3);
  ASSERT_EQ(s.worlds.size(), 2u);
  EXPECT_TRUE(s.worlds[0].available);
  EXPECT_DOUBLE_EQ(s.worlds[0].timeout_s, 60.0);
  // The suite's config and the world's, merged section by section.
  EXPECT_NE(s.worlds[0].config_yaml.find("max_steps: 50"), std::string::npos);
  EXPECT_NE(s.worlds[0].config_yaml.find("min_gain_m2: 0.25"), std::string::npos);
  EXPECT_FALSE(s.worlds[1].available);  // its data file is absent: skipped, with the reason
  EXPECT_NE(s.worlds[1].missing.find("none.png"), std::string::npos);
  EXPECT_DOUBLE_EQ(s.worlds[1].meters_per_pixel, 0.05);
  EXPECT_DOUBLE_EQ(s.worlds[1].timeout_s, 10.0);
}

TEST(Suite, BadFilesNameTheKey) {
  test::TempDir tmp;
  auto check = [&](const std::string& text, const std::string& expect) {
    test::write_text(tmp.file("bad.yaml"), text);
    const std::string e = error_of(tmp.file("bad.yaml"));
    EXPECT_NE(e.find(expect), std::string::npos) << "got: " << e;
    EXPECT_NE(e.find("bad.yaml"), std::string::npos) << e;
  };
  check("gridnbv_suite: 1\nworlds: [{world: 'builtin:lab'}]\nplanners: [astar]\n", "planners[0]");
  check("gridnbv_suite: 2\nworlds: [{world: 'builtin:lab'}]\n", "gridnbv_suite");
  check("gridnbv_suite: 1\n", "worlds");
  check(
      "gridnbv_suite: 1\nworlds: [{world: 'builtin:lab', name: a}, {world: 'builtin:clinic', name: "
      "a}]\n",
      "used twice");
  check("gridnbv_suite: 1\nworlds: [{world: 'builtin:lab', seeds: 2}]\n", "seeds");
  check("gridnbv_suite: 1\nseeds: 0\nworlds: [{world: 'builtin:lab'}]\n", "seeds");
  check("gridnbv_suite: 1\nworlds: [{world: 'builtin:lab', config: {explorer: {max_steps: -1}}}]\n",
        "max_steps");
  EXPECT_NE(error_of(tmp.file("missing.yaml")).find("missing.yaml"), std::string::npos);
}

nlohmann::json summary_with_curve() {
  nlohmann::json s;
  s["finished"] = true;
  s["scans"] = 4;
  s["coverage"] = {{"floor", 0.97}, {"walls", 0.9}};
  s["planning"] = {{"per_decision_ms", 12.5}};
  s["coverage_curve"] = nlohmann::json::array(
      {{{"scan", 1}, {"time_s", 5.0}, {"path_m", 0.0}, {"floor", 0.5}, {"walls", 0.4}},
       {{"scan", 2}, {"time_s", 20.0}, {"path_m", 3.0}, {"floor", 0.92}, {"walls", 0.8}},
       {{"scan", 3}, {"time_s", 30.0}, {"path_m", 5.5}, {"floor", 0.93}, {"walls", 0.85}},
       {{"scan", 4}, {"time_s", 42.0}, {"path_m", 8.0}, {"floor", 0.97}, {"walls", 0.9}}});
  return s;
}

TEST(Suite, FiguresFromTheCoverageCurve) {
  const CurveFigures f = curve_figures(summary_with_curve());
  EXPECT_EQ(f.scans_to_90, 2.0);
  EXPECT_EQ(f.t90_s, 20.0);
  EXPECT_EQ(f.path_to_90_m, 3.0);
  EXPECT_EQ(f.scans_to_95, 4.0);
  EXPECT_EQ(f.path_to_95_m, 8.0);
  nlohmann::json low = summary_with_curve();
  low["coverage_curve"].erase(3);
  EXPECT_FALSE(curve_figures(low).scans_to_95.has_value());  // never reached
}

TEST(Suite, EveryRunIsARowAndTheTableComparesToStrand) {
  std::vector<RunRecord> runs;
  for (const PlannerKind p : {PlannerKind::kStrand, PlannerKind::kFrontier}) {
    RunRecord r;
    r.world = "w", r.planner = p, r.seed = 1, r.status = RunStatus::kOk;
    r.summary = summary_with_curve();
    if (p == PlannerKind::kFrontier)
      r.summary["coverage_curve"][3]["scan"] = 8, r.summary["scans"] = 8;
    runs.push_back(r);
  }
  RunRecord failed;
  failed.world = "w", failed.planner = PlannerKind::kFrontier, failed.seed = 2,
  failed.status = RunStatus::kFailed;
  failed.reason = "gridnbv: error: x, y";
  runs.push_back(failed);
  const std::string csv = results_csv(runs);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);  // header + 3 rows
  EXPECT_NE(csv.find("scans_to_95"), std::string::npos);
  EXPECT_NE(csv.find("planning.per_decision_ms"), std::string::npos);
  EXPECT_NE(csv.find("\"gridnbv: error: x, y\""), std::string::npos);  // quoted: it holds a comma
  const std::string md =
      world_table_markdown("w", {PlannerKind::kStrand, PlannerKind::kFrontier}, runs);
  EXPECT_NE(md.find("| runs: ok / finished / all | 1 / 1 / 1 | 1 / 1 / 2 |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| scans to 95 % floor | 4 [4, 4] | 8 [8, 8] (2.00x) |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("strand / frontier = 0.50 (goal <= 0.8): met"), std::string::npos) << md;
  const std::string curves = curves_csv(runs);
  EXPECT_EQ(std::count(curves.begin(), curves.end(), '\n'),
            9);  // header + 4 + 4 (the failed run has none)
}

TEST(StartPoses, ReproducibleDifferentAndAllowed) {
  const World w = load_world("builtin:lab");
  const RayCaster rc(w.mesh);
  auto in_room_a = [](const Vec2& p) { return p.x() > 0 && p.x() < 7 && p.y() > 2.2; };
  const auto a = draw_start_poses(w, rc, 3, 1, in_room_a),
             b = draw_start_poses(w, rc, 3, 1, in_room_a);
  const auto c = draw_start_poses(w, rc, 1, 2, in_room_a);
  ASSERT_EQ(a.size(), 3u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_EQ(a[i].yaw, b[i].yaw);
    EXPECT_TRUE(in_room_a({a[i].x, a[i].y}));
  }
  EXPECT_FALSE(a[0].x == c[0].x && a[0].y == c[0].y && a[0].yaw == c[0].yaw);
  EXPECT_TRUE(draw_start_poses(w, rc, 2, 1, [](const Vec2&) { return false; }).empty());
  // The lab has a start of its own; interior_start keeps it.
  EXPECT_EQ(interior_start(w, rc)->x, w.start->x);
}

}  // namespace
}  // namespace gridnbv
