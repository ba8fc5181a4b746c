#pragma once
// Connected components of a raster of cells (row-major, w x h).
#include <cstdint>
#include <vector>

namespace gridnbv {

// Per cell: the id 1..N of the connected area of set cells it belongs to (4- or 8-connected),
// or 0 where the cell is not set. Ids in raster order of each area's first cell.
std::vector<int> label_components(const std::vector<std::uint8_t>& set, int width, int height,
                                  bool eight_connected = true);

// A rectangle of cells, corners inclusive.
struct CellRect {
  int c0, r0, c1, r1;
};

// The set cells as rectangles (greedy: a row's run grows downward while the next row has the very
// same run).
std::vector<CellRect> rectangles_of(const std::vector<std::uint8_t>& set, int width, int height);

}  // namespace gridnbv
