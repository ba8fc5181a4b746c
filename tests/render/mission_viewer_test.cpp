// Issue 23: the replay viewer's data files (docs/viewer.md) as the library writes them.
#include "gridnbv/render/mission_viewer.hpp"

#include <gtest/gtest.h>
#include <png.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "gridnbv/core/error.hpp"
#include "planning/grid_fixtures.hpp"
#include "test_util.hpp"

namespace gridnbv {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// `PREFIX {json};` -> the JSON.
nlohmann::json object_of(const std::string& line, const std::string& prefix,
                         const std::string& suffix) {
  EXPECT_EQ(line.rfind(prefix, 0), 0u) << line.substr(0, 60);
  const std::size_t end = line.rfind(suffix);
  EXPECT_NE(end, std::string::npos);
  return nlohmann::json::parse(line.substr(prefix.size(), end - prefix.size()));
}

std::vector<std::uint8_t> unbase64(const std::string& s) {
  std::vector<std::uint8_t> out;
  int bits = 0, have = 0;
  for (const char c : s) {
    int v = -1;
    if (c >= 'A' && c <= 'Z') v = c - 'A';
    if (c >= 'a' && c <= 'z') v = c - 'a' + 26;
    if (c >= '0' && c <= '9') v = c - '0' + 52;
    if (c == '+') v = 62;
    if (c == '/') v = 63;
    if (v < 0) continue;
    bits = (bits << 6) | v, have += 6;
    if (have >= 8) out.push_back(static_cast<std::uint8_t>(bits >> (have -= 8)));
  }
  return out;
}

// The size of a PNG data URI's image.
std::pair<int, int> png_size(const std::string& uri) {
  const std::string head = "data:image/png;base64,";
  EXPECT_EQ(uri.rfind(head, 0), 0u);
  const std::vector<std::uint8_t> png = unbase64(uri.substr(head.size()));
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  EXPECT_TRUE(png_image_begin_read_from_memory(&img, png.data(), png.size()));
  const std::pair<int, int> wh{static_cast<int>(img.width), static_cast<int>(img.height)};
  png_image_free(&img);
  return wh;
}

StepFigures first_scan() {
  StepFigures f;
  f.image = 1, f.mode = "MakeFirstScan";
  return f;
}

PointCloud row_of_points(int n, float y) {
  PointCloud c;
  for (int i = 0; i < n; ++i) c.points.emplace_back(0.02f * i, y, 1.0f);
  return c;
}

TEST(MissionViewer, WritesItsFilesOnlyWhenFinishedAndEachIsDocumentedData) {
  test::TempDir tmp;
  const NavGrid g = test::west_known(4.0);
  {
    MissionViewer v(tmp.path().string());
    ViewPlan plan;
    plan.outcome = ViewPlan::Outcome::kView;
    plan.position = {2.0, 1.0};
    plan.path.waypoints = {{1.0, 1.0}, {2.0, 1.0}};
    plan.beams = {{0.0, 3.0, SimulatedBeam::kWall}, {1.0, 2.0, SimulatedBeam::kUnexplored}};
    v.add_step(g, {}, nullptr, {1, 1, 0}, {1, "MakeFirstScan", 0.2, 0.1, 10, 5, 0}, {});
    v.add_step(g, {}, &plan, {1.5, 1, 0}, {2, "ExploreRoom", std::nullopt, std::nullopt, 12, 9, 1},
               std::vector<TypedSpot>{{{1.0, 1.0}, RegionType::kRoom}});
    const PointCloud a = row_of_points(100, 0.0f), b = row_of_points(50, 1.0f);
    const std::vector<std::uint32_t> fa(100, 1), fb(50, 0);
    const std::vector<float> ea(100, 0.004f), eb(50, -0.5f);
    v.add_model(a, fa, ea);
    v.add_model(b, fb, eb);
    EXPECT_FALSE(fs::exists(tmp.file("viewer/data/steps.js")));  // nothing half-written
    v.finish({"box", "strand", "done", 2, 0.25, Iso3::Identity(), 0.02});
  }
  for (const char* f :
       {"index.html", "gridnbv-viewer.js", "data/mission.js", "data/steps.js", "data/points.js"})
    EXPECT_TRUE(fs::exists(tmp.file(std::string("viewer/") + f))) << f;
  for (const auto& e : fs::directory_iterator(tmp.file("viewer/data")))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();  // no leftovers
  EXPECT_NE(slurp(tmp.file("viewer/index.html")).find("data/steps.js"), std::string::npos);
  EXPECT_GT(fs::file_size(tmp.file("viewer/gridnbv-viewer.js")), 100000u);  // three.js inside

  const auto m = object_of(slurp(tmp.file("viewer/data/mission.js")), "GRIDNBV.mission = ", ";");
  EXPECT_EQ(m["images"], 2);
  EXPECT_EQ(m["steps"], 2);
  EXPECT_EQ(m["legend"].size(), 9u);
  EXPECT_EQ(m["T_base_sensor"].size(), 16u);

  std::istringstream steps(slurp(tmp.file("viewer/data/steps.js")));
  std::vector<nlohmann::json> s;
  for (std::string line; std::getline(steps, line);)
    s.push_back(object_of(line, "GRIDNBV.steps.push(", ");"));
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0]["mode"], "MakeFirstScan");
  EXPECT_EQ(s[0]["header"].get<std::string>().rfind("image 1 ", 0), 0u);
  EXPECT_DOUBLE_EQ(s[0]["figures"]["floor"].get<double>(), 0.2);
  EXPECT_TRUE(s[1]["figures"]["floor"].is_null());  // no ground truth: null, not 0
  EXPECT_FALSE(s[0].contains("plan"));
  const auto& grid = s[1]["grid"];
  EXPECT_EQ(png_size(grid["cells"]), std::make_pair(grid["w"].get<int>(), grid["h"].get<int>()));
  EXPECT_EQ(png_size(s[1]["regions"]["labels"]), png_size(grid["cells"]));
  ASSERT_EQ(s[1]["regions"]["list"].size(), 1u);
  EXPECT_EQ(s[1]["regions"]["list"][0]["label"], "room 1");
  EXPECT_EQ(s[1]["plan"]["outcome"], "view");
  EXPECT_EQ(s[1]["plan"]["beams"].size(), 2u);
  EXPECT_EQ(s[1]["plan"]["path"].size(), 2u);

  const auto p = object_of(slurp(tmp.file("viewer/data/points.js")), "GRIDNBV.points = ", ";");
  EXPECT_EQ(p["count"], 150);
  EXPECT_EQ(p["thinned_from"], 150);
  // Ordered by first image: image 1 saw the 50 of row b, image 2 the 100 of row a.
  EXPECT_EQ(p["per_image"], nlohmann::json({50, 150}));
  const auto xyz = unbase64(p["xyz"]);
  ASSERT_EQ(xyz.size(), 6u * 150);
  const auto y_of = [&](int i) {
    return p["min"][1].get<double>() +
           (xyz[6 * i + 2] | xyz[6 * i + 3] << 8) * p["scale"][1].get<double>();
  };
  EXPECT_NEAR(y_of(0), 1.0, 1e-3);
  EXPECT_NEAR(y_of(149), 0.0, 1e-3);
  const auto err = unbase64(p["error_mm"]);
  ASSERT_EQ(err.size(), 150u);
  EXPECT_EQ(static_cast<std::int8_t>(err[0]), -127);  // -0.5 m, clamped
  EXPECT_EQ(static_cast<std::int8_t>(err[149]), 4);
}

TEST(MissionViewer, ThinsABigModelEvenlyAndTheSameWayEveryTime) {
  const auto write = [](const std::string& dir) {
    MissionViewer v(dir, {1000, 4});
    v.add_step(test::west_known(4.0), {}, nullptr, {1, 1, 0}, first_scan(), {});
    PointCloud c;
    for (int i = 0; i < 10000; ++i) c.points.emplace_back(0.02f * (i % 100), 0.02f * (i / 100), 0);
    v.add_model(c, std::vector<std::uint32_t>(c.size(), 0), {});
    v.finish({"box", "strand", "done", 1, 0.25, Iso3::Identity(), 0.02});
    return object_of(slurp(dir + "/viewer/data/points.js"), "GRIDNBV.points = ", ";");
  };
  test::TempDir a, b;
  const auto pa = write(a.path().string()), pb = write(b.path().string());
  EXPECT_EQ(pa["thinned_from"], 10000);
  EXPECT_NEAR(pa["count"].get<double>(), 1000, 150);
  EXPECT_EQ(pa["xyz"], pb["xyz"]);
  EXPECT_TRUE(pa["error_mm"].is_null());  // no ground truth
}

TEST(MissionViewer, AMissionThatDiesLeavesNoDataFiles) {
  test::TempDir tmp;
  {
    MissionViewer v(tmp.path().string());
    v.add_step(test::west_known(4.0), {}, nullptr, {1, 1, 0}, first_scan(), {});
  }
  EXPECT_TRUE(fs::is_empty(tmp.file("viewer/data")));
  EXPECT_THROW(MissionViewer(tmp.path().string(), {0, 4}), Error);
}

}  // namespace
}  // namespace gridnbv
