#pragma once
// Door-wide openings in the walls of a raster of cells (row-major, w x h): one definition of a
// door for floor plans and the navigation grid (Sec. IV's doors, beyond the paper for real maps).
// An opening is a run of free cells between two wall cells, as wide as a door and no deeper than
// a wall, with straight jambs; it is a door when the space on each side is wider than the opening
// and the two sides meet, near it, only through it. Neighbouring openings are one door.
#include <cstdint>
#include <vector>

namespace gridnbv {

enum class OpeningCell : std::uint8_t {
  kFree,   // open floor: an opening is made of these
  kWall,   // bounds an opening (its jambs)
  kOther,  // neither (unknown, furniture that is no wall): breaks a run
};

struct OpeningSettings {
  double min_width_m = 0.6;  // narrower gaps are no doors
  double max_width_m = 1.4;  // wider gaps are passages
  // An opening is no deeper than a wall: its throat, the part less than side_margin_m wider than
  // its narrowest run, is at most this deep (a narrow stretch of corridor is deeper).
  double max_depth_m = 0.5;
  // The walls at both ends go on along the opening's line at least this far (a wall run each
  // side, not a cupboard's end or a pillar).
  double jamb_min_length_m = 0.4;
  // Each side's open space, probed this far beyond the opening, spans at least the opening's
  // width plus side_margin_m along it: a narrowing of a narrow corridor (ragged walls) is no door.
  double side_probe_m = 1.0;
  double side_margin_m = 0.3;
  // ... and holds at least this much open space near it, counted where a way around may go (a
  // pocket behind a desk holds less).
  double side_min_area_m2 = 1.0;
  // The sides meet within this radius of the opening's centre only through it: a gap between a
  // cupboard and a wall, with a way around the cupboard, is no door.
  double separation_radius_m = 2.0;
  // ... a way around counts where it is at least this wide (not a slit between two wall ends).
  double around_min_width_m = 0.3;
  // Openings closer than this (box to box) are one door: the narrowest is kept.
  double merge_distance_m = 0.5;
  // kOther cells count as open space beyond a side (the grid: a door into what is not seen yet).
  bool other_is_open = false;

  void validate() const;  // throws Error("openings", ...)
};

struct RasterOpening {
  int c0 = 0, r0 = 0, c1 = 0, r1 = 0;  // the opening's cells, an inclusive box
  bool along_rows = true;              // the opening runs along the rows (its wall does too)
  double width_m = 0.0, depth_m = 0.0;
};

// Why candidates were not doors, for the notes and the tests.
struct OpeningCounts {
  int candidates = 0, not_door_shaped = 0, closed_side = 0, narrow_side = 0, not_separating = 0,
      merged = 0;
};

std::vector<RasterOpening> find_openings(const std::vector<OpeningCell>& cells, int width,
                                         int height, double cell_m, const OpeningSettings& s,
                                         OpeningCounts* counts = nullptr);

}  // namespace gridnbv
