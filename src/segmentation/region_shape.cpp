#include "segmentation/region_shape.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <queue>

#include "gridnbv/core/error.hpp"
#include "gridnbv/core/raster_distance.hpp"

namespace gridnbv {

namespace {

using Pair = std::pair<int, int>;
Pair ordered(int a, int b) { return a < b ? Pair{a, b} : Pair{b, a}; }

// Cells shared along the border of each pair of touching labels (4-neighbours).
std::map<Pair, int> borders(const std::vector<int>& label, int w, int h) {
  std::map<Pair, int> out;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int a = label[static_cast<std::size_t>(y) * w + x];
      if (!a) continue;
      if (x + 1 < w)
        if (const int b = label[static_cast<std::size_t>(y) * w + x + 1]; b && b != a)
          ++out[ordered(a, b)];
      if (y + 1 < h)
        if (const int b = label[static_cast<std::size_t>(y + 1) * w + x]; b && b != a)
          ++out[ordered(a, b)];
    }
  return out;
}

// A region below the minimum area joins the neighbour it shares the longest border with,
// smallest first. Returns the label each label ends up as.
std::vector<int> merge_small(const std::vector<int>& label, int w, int h, int count,
                             std::size_t min_cells) {
  std::vector<std::size_t> size(count + 1, 0);
  for (const int l : label) ++size[l];
  std::vector<std::map<int, int>> adj(count + 1);
  for (const auto& [p, n] : borders(label, w, h))
    adj[p.first][p.second] = n, adj[p.second][p.first] = n;
  std::vector<int> into(count + 1);
  for (int i = 0; i <= count; ++i) into[i] = i;
  using Entry = std::pair<std::size_t, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  for (int i = 1; i <= count; ++i) queue.push({size[i], i});
  while (!queue.empty()) {
    const auto [sz, small] = queue.top();
    queue.pop();
    if (sz >= min_cells) break;
    if (into[small] != small || sz != size[small] || adj[small].empty()) continue;
    int best = 0, best_len = 0;
    for (const auto& [nb, len] : adj[small])
      if (len > best_len) best = nb, best_len = len;
    for (const auto& [nb, len] : adj[small]) {
      adj[nb].erase(small);
      if (nb == best) continue;
      adj[best][nb] += len;
      adj[nb][best] += len;
    }
    adj[small].clear();
    into[small] = best;
    size[best] += size[small];
    queue.push({size[best], best});
  }
  for (int i = 1; i <= count; ++i) {
    int r = i;
    while (into[r] != r) r = into[r];
    into[i] = r;
  }
  return into;
}

// Contacts of one pair of regions near each other are one door (the first, at the widest
// clearance, gives its centre and width).
std::vector<SegmentDoor> group_doors(const std::vector<DoorContact>& contacts,
                                     const std::vector<int>& into, double cell_m,
                                     double min_width_m) {
  std::vector<SegmentDoor> doors;
  std::vector<double> reach;  // cells around a door's centre that belong to it
  for (const auto& c : contacts) {
    const int a = into[c.a], b = into[c.b];
    if (a == b) continue;
    const Pair p = ordered(a, b);
    bool known = false;
    for (std::size_t k = 0; k < doors.size() && !known; ++k)
      known = doors[k].region_a == p.first && doors[k].region_b == p.second &&
              (doors[k].center_px - c.cell).norm() <= reach[k];
    if (known) continue;
    const double width_m = (2.0 * c.clearance - 1.0) * cell_m;
    doors.push_back({c.cell, width_m, p.first, p.second});
    reach.push_back(std::max(2.0 * c.clearance, 1.0 / cell_m));
  }
  std::erase_if(doors, [&](const SegmentDoor& d) { return d.width_m < min_width_m; });
  return doors;
}

void region_statistics(Segmentation& out) {
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      const int l = out.at(x, y);
      if (!l) continue;
      SegmentRegion& r = out.regions[l - 1];
      if (r.cells == 0) r.min_col = r.max_col = x, r.min_row = r.max_row = y;
      ++r.cells;
      r.centroid_px += Vec2(x, y);
      r.min_col = std::min(r.min_col, x), r.max_col = std::max(r.max_col, x);
      r.min_row = std::min(r.min_row, y), r.max_row = std::max(r.max_row, y);
    }
  for (auto& r : out.regions) {
    r.area_m2 = static_cast<double>(r.cells) * out.cell_m * out.cell_m;
    if (r.cells) r.centroid_px /= static_cast<double>(r.cells);
  }
  for (const auto& d : out.doors) {
    out.regions[d.region_a - 1].neighbours.push_back(d.region_b);
    out.regions[d.region_b - 1].neighbours.push_back(d.region_a);
  }
  for (auto& r : out.regions) {
    std::sort(r.neighbours.begin(), r.neighbours.end());
    r.neighbours.erase(std::unique(r.neighbours.begin(), r.neighbours.end()), r.neighbours.end());
  }
}

// Sec. IV's floor is a corridor; beyond the paper a hall is a large open area. By shape alone,
// so that the type does not depend on the scanner's range (docs/segmentation.md).
RegionType classify(const SegmentRegion& r, const SegmentSettings& s) {
  if (r.width_m <= s.corridor_max_width_m && r.elongation >= s.corridor_min_elongation)
    return RegionType::kFloor;
  const bool hub = static_cast<int>(r.neighbours.size()) >= s.hall_min_neighbours;
  return r.area_m2 >= s.hall_min_area_m2 && hub ? RegionType::kHall : RegionType::kRoom;
}

}  // namespace

namespace {

// Flood fill over the box (w x h) from the cells already set in `reached`, into the cells `may`
// lets in.
template <class May>
void flood(std::vector<std::uint8_t>& reached, int w, int h, const May& may) {
  std::vector<std::size_t> stack;
  for (std::size_t i = 0; i < reached.size(); ++i)
    if (reached[i]) stack.push_back(i);
  while (!stack.empty()) {
    const std::size_t i = stack.back();
    stack.pop_back();
    const int x = static_cast<int>(i % w), y = static_cast<int>(i / w);
    const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int nx = x + dx[k], ny = y + dy[k];
      if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
      const std::size_t j = static_cast<std::size_t>(ny) * w + nx;
      if (!reached[j] && may(nx, ny)) reached[j] = 1, stack.push_back(j);
    }
  }
}

}  // namespace

RegionShape region_shape(const FreeSpaceMap& m, const std::vector<int>& label,
                         const SegmentRegion& r) {
  // The region in its bounding box with a margin of one cell. What is not the region and cannot
  // be reached from the margin without crossing the region or the unknown is a hole (furniture:
  // filled, also when its shadow is unseen); the unknown bounds no circle.
  const int w = r.max_col - r.min_col + 3, h = r.max_row - r.min_row + 3;
  enum Kind : std::uint8_t { kMine, kKnown, kUnknown, kMargin };
  const auto kind = [&](int x, int y) {
    const int c = x + r.min_col - 1, row = y + r.min_row - 1;
    if (c < r.min_col || row < r.min_row || c > r.max_col || row > r.max_row) return kMargin;
    const std::size_t i = static_cast<std::size_t>(row) * m.width + c;
    if (label[i] == r.id) return kMine;
    return !m.unknown.empty() && m.unknown[i] ? kUnknown : kKnown;
  };
  std::vector<std::uint8_t> bound(static_cast<std::size_t>(w) * h, 0);
  bound[0] = 1;  // a margin cell
  flood(bound, w, h, [&](int x, int y) { return kind(x, y) == kKnown || kind(x, y) == kMargin; });
  std::vector<std::uint8_t> outside = bound;
  flood(outside, w, h, [&](int x, int y) { return kind(x, y) == kUnknown; });
  const std::vector<float> d2 = euclidean_distance_sq(bound, w, h);
  float top = 0.0f;
  std::size_t filled = 0;
  for (std::size_t i = 0; i < d2.size(); ++i)
    if (!outside[i]) top = std::max(top, d2[i]), ++filled;
  RegionShape out;
  out.width_m = (2.0 * std::sqrt(top) - 1.0) * m.cell_m;
  out.filled_area_m2 = static_cast<double>(filled) * m.cell_m * m.cell_m;
  if (out.width_m > 0) out.elongation = out.filled_area_m2 / (out.width_m * out.width_m);
  return out;
}

Segmentation finish_segmentation(const FreeSpaceMap& m, std::vector<int> label, int count,
                                 const std::vector<DoorContact>& contacts,
                                 const SegmentSettings& s) {
  const auto min_cells =
      static_cast<std::size_t>(std::ceil(s.min_region_area_m2 / (m.cell_m * m.cell_m)));
  std::vector<int> into = merge_small(label, m.width, m.height, count, min_cells);
  // Number what is left 1..N in raster order of first cells.
  std::vector<int> id(count + 1, 0);
  int n = 0;
  Segmentation out;
  out.width = m.width, out.height = m.height, out.cell_m = m.cell_m;
  out.label.assign(label.size(), 0);
  for (std::size_t i = 0; i < label.size(); ++i) {
    if (!label[i]) continue;
    int& k = id[into[label[i]]];
    if (!k) k = ++n;
    label[i] = k;
    out.label[i] = static_cast<std::uint16_t>(std::min(k, 65535));
  }
  if (n > 65535) throw Error("segment", "more than 65,535 regions: the labels do not fit 16 bits");
  for (int& t : into) t = id[t];
  out.regions.resize(n);
  for (int k = 0; k < n; ++k) out.regions[k].id = k + 1;
  out.doors = group_doors(contacts, into, m.cell_m, s.door_min_width_m);
  region_statistics(out);
  for (auto& r : out.regions) {
    const RegionShape shape = region_shape(m, label, r);
    r.width_m = shape.width_m;
    r.elongation = shape.elongation;
    r.type = classify(r, s);
  }
  return out;
}

}  // namespace gridnbv
