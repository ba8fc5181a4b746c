#pragma once
// Distances on a raster of cells (row-major, w x h), in thirds of a cell: 3 per side step, 4 per
// diagonal (the 3-4 chamfer metric, within 6 % of the Euclidean distance).
#include <cstdint>
#include <vector>

namespace gridnbv {

// Squared Euclidean distance, in cells², from every cell to the centre of the nearest cell where
// seed is set (exact; Felzenszwalb & Huttenlocher's lower envelope of parabolas). With no seed at
// all every cell gets +inf.
std::vector<float> euclidean_distance_sq(const std::vector<std::uint8_t>& seed, int w, int h);

// Distance from every cell to the nearest cell where seed is set, straight through everything.
std::vector<int> chamfer_distance(const std::vector<std::uint8_t>& seed, int w, int h);

// Distance from the seed cells measured through passable cells only (around walls, never across
// them), up to `limit`; cells farther (or not reached) get a value above limit. A cell that is not
// passable may be entered (it gets a distance) but the way does not go on from it.
std::vector<int> geodesic_distance(const std::vector<std::uint8_t>& seed,
                                   const std::vector<std::uint8_t>& passable, int w, int h,
                                   int limit);

}  // namespace gridnbv
