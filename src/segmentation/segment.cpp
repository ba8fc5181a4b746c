#include "gridnbv/segmentation/segment.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "gridnbv/core/error.hpp"
#include "gridnbv/core/format.hpp"
#include "gridnbv/core/raster_distance.hpp"
#include "segmentation/region_shape.hpp"

namespace gridnbv {

void SegmentSettings::validate() const {
  auto positive = [](double v, const char* key) {
    if (!(v > 0) || !std::isfinite(v))
      throw Error("segment", std::string(key) + " must be a finite number > 0");
  };
  positive(door_max_width_m, "door_max_width_m");
  positive(passage_max_width_m, "passage_max_width_m");
  positive(door_max_width_share, "door_max_width_share");
  if (!(passage_max_width_share >= 0 && passage_max_width_share <= 1))
    throw Error("segment", "passage_max_width_share must be in [0, 1]");
  if (!(clutter_max_area_m2 >= 0) || !std::isfinite(clutter_max_area_m2))
    throw Error("segment", "clutter_max_area_m2 must be a finite number >= 0");
  positive(corridor_max_width_m, "corridor_max_width_m");
  positive(corridor_min_elongation, "corridor_min_elongation");
  positive(hall_min_area_m2, "hall_min_area_m2");
  if (!(door_min_width_m >= 0) || !(door_min_width_m < door_max_width_m))
    throw Error("segment", "door_min_width_m must be >= 0 and below door_max_width_m");
  if (!(door_max_width_share <= 1.0))
    throw Error("segment", "door_max_width_share must be in (0, 1]");
  if (hall_min_neighbours < 0) throw Error("segment", "hall_min_neighbours must be >= 0");
  if (!(min_region_area_m2 >= 0) || !std::isfinite(min_region_area_m2))
    throw Error("segment", "min_region_area_m2 must be a finite number >= 0");
}

namespace {

constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

// The free cells to label: all, or the largest 4-connected component.
std::vector<std::uint8_t> cells_to_label(const FreeSpaceMap& m, bool largest_only) {
  if (!largest_only) return m.free;
  const std::vector<int> comp = label_components(m.free, m.width, m.height, false);
  std::vector<std::size_t> size;
  for (const int c : comp)
    if (c > 0) {
      if (size.size() < static_cast<std::size_t>(c)) size.resize(c, 0);
      ++size[c - 1];
    }
  std::vector<std::uint8_t> keep(m.free.size(), 0);
  if (size.empty()) return keep;
  const int best = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin()) + 1;
  for (std::size_t i = 0; i < comp.size(); ++i) keep[i] = comp[i] == best;
  return keep;
}

// Free cells plus the small obstacles standing free among them (chair and table legs, columns,
// clutter): those must not cut a room in two.
std::vector<std::uint8_t> without_clutter(const std::vector<std::uint8_t>& cells, int w, int h,
                                          std::size_t max_cells) {
  std::vector<std::uint8_t> blocked(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) blocked[i] = !cells[i];
  const std::vector<int> comp = label_components(blocked, w, h, true);
  std::vector<std::size_t> size;
  std::vector<std::uint8_t> at_border;
  for (std::size_t i = 0; i < comp.size(); ++i) {
    if (!comp[i]) continue;
    if (size.size() < static_cast<std::size_t>(comp[i]))
      size.resize(comp[i], 0), at_border.resize(comp[i], 0);
    ++size[comp[i] - 1];
    const int x = static_cast<int>(i % w), y = static_cast<int>(i / w);
    if (x == 0 || y == 0 || x == w - 1 || y == h - 1) at_border[comp[i] - 1] = 1;
  }
  std::vector<std::uint8_t> out = cells;
  for (std::size_t i = 0; i < comp.size(); ++i)
    if (comp[i] && size[comp[i] - 1] <= max_cells && !at_border[comp[i] - 1]) out[i] = 1;
  return out;
}

// Distance (cells) from each cell to the nearest cell that is not free; outside the raster counts
// as not free.
std::vector<float> clearance(const std::vector<std::uint8_t>& free, int w, int h) {
  const int pw = w + 2, ph = h + 2;
  std::vector<std::uint8_t> seed(static_cast<std::size_t>(pw) * ph, 1);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c)
      seed[static_cast<std::size_t>(r + 1) * pw + c + 1] =
          !free[static_cast<std::size_t>(r) * w + c];
  const std::vector<float> d2 = euclidean_distance_sq(seed, pw, ph);
  std::vector<float> d(free.size(), 0.0f);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c)
      d[static_cast<std::size_t>(r) * w + c] =
          std::sqrt(d2[static_cast<std::size_t>(r + 1) * pw + c + 1]);
  return d;
}

struct Basins {
  std::vector<int> parent;
  std::vector<float> peak;  // the largest clearance in the basin: its inscribed radius
  int find(int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  int add(float p) {
    parent.push_back(static_cast<int>(parent.size()));
    peak.push_back(p);
    return parent.back();
  }
  void merge(int keep, int gone) {
    parent[gone] = keep;
    peak[keep] = std::max(peak[keep], peak[gone]);
  }
};

struct Flood {
  std::vector<int> basin;  // per cell, -1 if not labelled
  Basins basins;
  std::vector<DoorContact> contacts;  // where two basins met and were kept apart (basin ids)
};

// The cells in order of falling clearance (ties by index): squared clearances are integers, so a
// counting sort on them is exact.
std::vector<std::size_t> by_falling_clearance(const std::vector<float>& d,
                                              const std::vector<std::uint8_t>& cells) {
  std::vector<std::uint32_t> key(d.size(), 0);
  std::uint32_t top = 0;
  for (std::size_t i = 0; i < d.size(); ++i)
    if (cells[i])
      top = std::max(top, key[i] = static_cast<std::uint32_t>(std::lround(d[i] * d[i])));
  std::vector<std::size_t> start(static_cast<std::size_t>(top) + 2, 0);
  for (std::size_t i = 0; i < d.size(); ++i)
    if (cells[i]) ++start[top - key[i] + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<std::size_t> order(start.back());
  for (std::size_t i = 0; i < d.size(); ++i)
    if (cells[i]) order[start[top - key[i]]++] = i;
  return order;
}

// Sec. IV's rooms are joined by doors: flooding the clearance from its peaks down, two basins
// that meet stay apart only where they meet at a door (SegmentSettings).
Flood flood(const FreeSpaceMap& m, const std::vector<std::uint8_t>& cells,
            const std::vector<float>& d, const SegmentSettings& s) {
  Flood f;
  f.basin.assign(cells.size(), -1);
  const double max_door_cells = s.door_max_width_m / m.cell_m;
  const double max_passage_cells = s.passage_max_width_m / m.cell_m;
  std::vector<int> roots;
  for (const std::size_t i : by_falling_clearance(d, cells)) {
    const int x = static_cast<int>(i % m.width), y = static_cast<int>(i / m.width);
    // The cell joins the basin of its highest labelled neighbour (the way uphill), and meets
    // the others.
    roots.clear();
    int home = -1;
    float home_d = -1.0f;
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (nx < 0 || ny < 0 || nx >= m.width || ny >= m.height) continue;
      const std::size_t j = static_cast<std::size_t>(ny) * m.width + nx;
      if (f.basin[j] < 0) continue;
      const int r = f.basins.find(f.basin[j]);
      if (d[j] > home_d) home = r, home_d = d[j];
      if (std::find(roots.begin(), roots.end(), r) == roots.end()) roots.push_back(r);
    }
    if (roots.empty()) {
      f.basin[i] = f.basins.add(d[i]);
      continue;
    }
    f.basin[i] = home;
    const bool door_wide = 2.0 * d[i] - 1.0 <= max_door_cells;
    const bool passage_wide = 2.0 * d[i] - 1.0 <= max_passage_cells;
    for (const int other : roots) {
      if (other == home) continue;
      const float smaller = std::min(f.basins.peak[home], f.basins.peak[other]);
      const float larger = std::max(f.basins.peak[home], f.basins.peak[other]);
      if ((door_wide && d[i] <= s.door_max_width_share * smaller) ||
          (passage_wide && d[i] <= s.passage_max_width_share * larger))
        f.contacts.push_back({Vec2(x, y), d[i], home, other});
      else
        f.basins.merge(home, other);
    }
  }
  return f;
}

// Final labels 1..N from the basins, numbered in raster order of their first cell.
std::vector<int> number_basins(Flood& f, int& count) {
  std::vector<int> id(f.basins.parent.size(), 0), label(f.basin.size(), 0);
  count = 0;
  for (std::size_t i = 0; i < f.basin.size(); ++i) {
    if (f.basin[i] < 0) continue;
    int& r = id[f.basins.find(f.basin[i])];
    if (r == 0) r = ++count;
    label[i] = r;
  }
  for (auto& c : f.contacts) c.a = id[f.basins.find(c.a)], c.b = id[f.basins.find(c.b)];
  return label;
}

}  // namespace

Segmentation segment_free_space(const FreeSpaceMap& m, const SegmentSettings& s) {
  s.validate();
  if (m.width <= 0 || m.height <= 0 ||
      m.free.size() != static_cast<std::size_t>(m.width) * m.height)
    throw Error("segment", "the free-space raster is empty or its size does not match");
  if (!m.unknown.empty() && m.unknown.size() != m.free.size())
    throw Error("segment", "the unknown mask's size does not match the free-space raster");
  if (!(m.cell_m >= kMinCellM && m.cell_m <= kMaxCellM))
    throw Error("segment", "the cell size must lie in [0.001, 10] m, got " + fmt_g(m.cell_m));
  const std::vector<std::uint8_t> cells = cells_to_label(m, s.largest_component_only);
  const auto clutter_cells =
      static_cast<std::size_t>(s.clutter_max_area_m2 / (m.cell_m * m.cell_m));
  const std::vector<std::uint8_t> open = without_clutter(cells, m.width, m.height, clutter_cells);
  const std::vector<float> d = clearance(open, m.width, m.height);
  Flood f = flood(m, open, d, s);
  int count = 0;
  std::vector<int> label = number_basins(f, count);
  for (std::size_t i = 0; i < label.size(); ++i)
    if (!cells[i]) label[i] = 0;  // clutter is not free space
  return finish_segmentation(m, std::move(label), count, f.contacts, s);
}

}  // namespace gridnbv
