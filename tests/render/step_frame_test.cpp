// Issue 23: step pictures a person can read: one canvas size, a header with the step's figures,
// a scale bar, the path travelled; the GIF written frame by frame.
#include "gridnbv/render/step_frame.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "gridnbv/core/error.hpp"
#include "gridnbv/io/gif.hpp"
#include "planning/grid_fixtures.hpp"
#include "test_util.hpp"

namespace gridnbv {
namespace {

// A room 4 m wide, its east end unknown (planning/grid_fixtures.hpp).
NavGrid room() { return test::west_known(4.0); }

// Pixels of the header strip (the top rows) that are text, not its background.
int header_text_pixels(const ImageRgb& img) {
  int n = 0;
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < img.width; ++x) n += img.get(x, y) == Rgb{255, 255, 255};
  return n;
}

TEST(StepFrame, EveryStepHasTheCanvasSizeAndAHeaderOfItsFigures) {
  const NavGrid g = room();
  const std::vector<Pose2> path = {{1, 1, 0}, {2, 1, 0}, {3, 2, 1}};
  StepFigures f{12, "ExploreRoom", 0.452, 0.301, 23.5, 123.0, 4.2};
  EXPECT_EQ(step_header(f),
            "image 12   ExploreRoom   floor 45.2 %   walls 30.1 %   explored 23.5 m2   time 123 s"
            "   path 4.2 m");
  f.floor.reset(), f.walls.reset();  // a real robot's: no coverage
  EXPECT_EQ(step_header(f).find("floor"), std::string::npos);
  const StepImageSettings s;
  const ImageRgb a = render_step_frame(g, {}, nullptr, path.back(), path, f, s);
  EXPECT_EQ(a.width, s.width_px);
  EXPECT_EQ(a.height, s.height_px);
  EXPECT_GT(header_text_pixels(a), 200);
  // The header is drawn from the figures: other figures, other pixels.
  f.image = 99;
  const ImageRgb b = render_step_frame(g, {}, nullptr, path.back(), path, f, s);
  EXPECT_NE(a.data, b.data);
  // A bigger canvas keeps its size too, and its text grows.
  const ImageRgb big = render_step_frame(g, {}, nullptr, path.back(), path, f, {2000, 1200});
  EXPECT_EQ(big.width, 2000);
  EXPECT_EQ(big.height, 1200);
  EXPECT_GT(header_text_pixels(big), header_text_pixels(b));
  EXPECT_THROW(render_step_frame(g, {}, nullptr, path.back(), path, f, {10, 10}), Error);
}

TEST(StepFrame, TheAnimationIsWrittenFrameByFrameAndReadableByAll) {
  test::TempDir tmp;
  const std::string gif = tmp.file("a.gif");
  {
    GifWriter w(gif, 64, 40, 10);
    w.add(ImageRgb(64, 40, {255, 0, 0}));
    w.add(ImageRgb(64, 40, {0, 0, 255}));
    EXPECT_THROW(w.add(ImageRgb(10, 10)), Error);
    EXPECT_FALSE(std::filesystem::exists(gif));  // nothing at the path until it is finished
  }
  EXPECT_FALSE(std::filesystem::exists(gif));  // an unfinished writer leaves nothing
  for (const auto& e : std::filesystem::directory_iterator(tmp.path())) ADD_FAILURE() << e.path();
  GifWriter w(gif, 64, 40, 10);
  w.add(ImageRgb(64, 40, {255, 0, 0}));
  w.finish();
  std::ifstream in(gif, std::ios::binary);
  char magic[6] = {};
  in.read(magic, 6);
  EXPECT_EQ(std::string(magic, 6), "GIF89a");
  const mode_t mask = ::umask(0);
  ::umask(mask);
  EXPECT_EQ(std::filesystem::status(gif).permissions() & std::filesystem::perms::all,
            static_cast<std::filesystem::perms>(0666 & ~mask));
  const ImageRgb d = downscale(ImageRgb(1280, 800, {10, 20, 30}), 640);
  EXPECT_EQ(d.width, 640);
  EXPECT_EQ(d.height, 400);
  EXPECT_EQ(d.get(5, 5), (Rgb{10, 20, 30}));
}

}  // namespace
}  // namespace gridnbv
