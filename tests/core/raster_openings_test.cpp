#include "gridnbv/core/raster_openings.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "gridnbv/core/error.hpp"

namespace gridnbv {
namespace {

// A raster drawn as text, one row a line: '#' wall, '.' free, '?' other. 0.1 m a cell.
struct Art {
  int w = 0, h = 0;
  std::vector<OpeningCell> cells;
  explicit Art(const std::vector<std::string>& rows) {
    h = static_cast<int>(rows.size());
    w = static_cast<int>(rows[0].size());
    for (const auto& r : rows)
      for (const char c : r)
        cells.push_back(c == '#'   ? OpeningCell::kWall
                        : c == '.' ? OpeningCell::kFree
                                   : OpeningCell::kOther);
  }
  std::vector<RasterOpening> find(const OpeningSettings& s = {}) const {
    return find_openings(cells, w, h, 0.1, s);
  }
};

// Two rooms, 3 m deep, parted by a wall with one 0.9 m door.
std::vector<std::string> two_rooms(const std::string& wall_row) {
  std::vector<std::string> rows;
  const std::string edge(wall_row.size(), '#');
  std::string room(wall_row.size(), '.');
  room.front() = room.back() = '#';
  rows.push_back(edge);
  for (int i = 0; i < 30; ++i) rows.push_back(room);
  rows.push_back(wall_row);
  for (int i = 0; i < 30; ++i) rows.push_back(room);
  rows.push_back(edge);
  return rows;
}

TEST(RasterOpenings, ADoorBetweenTwoRoomsIsOneDoor) {
  const Art a(two_rooms("####################.........#####################"));
  const auto o = a.find();
  ASSERT_EQ(o.size(), 1u);
  EXPECT_TRUE(o[0].along_rows);
  EXPECT_EQ(o[0].c0, 20);
  EXPECT_EQ(o[0].c1, 28);
  EXPECT_EQ(o[0].r0, 31);
  EXPECT_NEAR(o[0].width_m, 0.9, 1e-9);
}

TEST(RasterOpenings, TooNarrowOrTooWideIsNoDoor) {
  EXPECT_TRUE(Art(two_rooms("######################....########################")).find().empty());
  EXPECT_TRUE(Art(two_rooms("##########..............................##########")).find().empty());
}

// Two doors between the same rooms, farther apart than separation_radius_m, are both doors.
TEST(RasterOpenings, TwoDoorsOfOneRoomAreBothFound) {
  const Art a(two_rooms("#####.........######################.........#####"));
  EXPECT_EQ(a.find().size(), 2u);
}

// A wall stub and a cupboard 0.8 m long, 0.9 m apart, with a way around the cupboard: the gap
// between them is no door. Without the way around (the cupboard reaching the far wall) it is.
TEST(RasterOpenings, AGapBesideACupboardIsNoDoor) {
  std::string row(50, '.');
  row.front() = row.back() = '#';
  std::vector<std::string> rows(40, row);
  rows.front() = rows.back() = std::string(50, '#');
  for (int c = 1; c <= 14; ++c) rows[10][c] = '#';  // the stub
  for (int r = 8; r <= 13; ++r)
    for (int c = 24; c <= 31; ++c) rows[r][c] = '#';  // the cupboard
  EXPECT_TRUE(Art(rows).find().empty());
  for (int c = 31; c <= 48; ++c) rows[10][c] = '#';  // now a wall
  EXPECT_EQ(Art(rows).find().size(), 1u);
}

// A corridor 1.1 m wide: every line across it is door-wide, but it is deeper than a wall and its
// sides are no wider than it: no door anywhere along it.
TEST(RasterOpenings, ANarrowCorridorHasNoDoors) {
  std::vector<std::string> rows(80, std::string(31, '#'));
  for (int r = 1; r < 79; ++r) rows[r].replace(10, 11, std::string(11, '.'));
  // Ragged walls: a bump every metre narrows it to 0.9 m for a cell.
  for (int r = 5; r < 79; r += 10) rows[r][10] = rows[r][20] = '#';
  EXPECT_TRUE(Art(rows).find().empty());
}

// A door in a wall drawn as a double line (two faces with a white core, as architectural plans
// draw walls) is one door, not two.
TEST(RasterOpenings, ADoorInAThickWallIsOneDoor) {
  auto rows = two_rooms("####################.........#####################");
  rows.insert(rows.begin() + 31, "#..................#.........#...................#");
  rows.insert(rows.begin() + 31, "####################.........#####################");
  EXPECT_EQ(Art(rows).find().size(), 1u);
}

// On the grid, a door into what is not seen yet is a door: the unknown counts as space beyond.
TEST(RasterOpenings, ADoorIntoTheUnknown) {
  auto rows = two_rooms("####################.........#####################");
  for (std::size_t r = 32; r < rows.size(); ++r)
    for (auto& c : rows[r])
      if (c == '.') c = '?';
  OpeningSettings s;
  EXPECT_TRUE(Art(rows).find(s).empty());
  s.other_is_open = true;
  EXPECT_EQ(Art(rows).find(s).size(), 1u);
}

TEST(RasterOpenings, BadSettingsAndRastersAreErrors) {
  const Art a(two_rooms("####################.........#####################"));
  OpeningSettings s;
  s.min_width_m = 2.0;
  EXPECT_THROW(a.find(s), Error);
  s = {};
  s.side_margin_m = std::nan("");
  EXPECT_THROW(a.find(s), Error);
  EXPECT_THROW(find_openings(a.cells, a.w + 1, a.h, 0.1, {}), Error);
  EXPECT_THROW(find_openings(a.cells, a.w, a.h, 0.0, {}), Error);
  EXPECT_THROW(find_openings(a.cells, a.w, a.h, 1e-6, {}), Error);
}

}  // namespace
}  // namespace gridnbv
