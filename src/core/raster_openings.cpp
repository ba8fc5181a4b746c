#include "gridnbv/core/raster_openings.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

#include "gridnbv/core/error.hpp"

namespace gridnbv {

void OpeningSettings::validate() const {
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!(positive(min_width_m) && min_width_m < max_width_m && std::isfinite(max_width_m)))
    throw Error("openings", "need 0 < min_width_m < max_width_m");
  if (!positive(max_depth_m)) throw Error("openings", "max_depth_m must be > 0");
  if (!positive(side_probe_m)) throw Error("openings", "side_probe_m must be > 0");
  if (!(std::isfinite(side_margin_m) && side_margin_m >= 0))
    throw Error("openings", "side_margin_m must be >= 0");
  if (!(std::isfinite(separation_radius_m) && separation_radius_m >= 0))
    throw Error("openings", "separation_radius_m must be >= 0 (0: no separation test)");
  if (!(std::isfinite(jamb_min_length_m) && jamb_min_length_m >= 0))
    throw Error("openings", "jamb_min_length_m must be >= 0");
  if (!(std::isfinite(side_min_area_m2) && side_min_area_m2 >= 0))
    throw Error("openings", "side_min_area_m2 must be >= 0");
  if (!(std::isfinite(around_min_width_m) && around_min_width_m >= 0))
    throw Error("openings", "around_min_width_m must be >= 0");
  if (!(std::isfinite(merge_distance_m) && merge_distance_m >= 0))
    throw Error("openings", "merge_distance_m must be >= 0");
}

namespace {

// The raster seen along one direction: `line` across the opening's runs, `k` along them.
struct View {
  const std::vector<OpeningCell>& cells;
  int w, h;
  bool rows;  // runs along the rows
  int n_lines() const { return rows ? h : w; }
  int n_along() const { return rows ? w : h; }
  std::size_t idx(int line, int k) const {
    return rows ? static_cast<std::size_t>(line) * w + k : static_cast<std::size_t>(k) * w + line;
  }
  bool inside(int line, int k) const {
    return line >= 0 && k >= 0 && line < n_lines() && k < n_along();
  }
  OpeningCell at(int line, int k) const {
    return inside(line, k) ? cells[idx(line, k)] : OpeningCell::kOther;
  }
};

// Whether a cell has room around it: no blocked cell within `r` cells (a way around an opening
// goes only where something of around_min_width_m fits, not through a slit between wall ends).
// Checked where a flood goes, not for the whole raster: the grid can be large.
struct Roomy {
  const std::vector<OpeningCell>& cells;
  int w, h;
  bool other_open;
  std::vector<std::pair<int, int>> disk;
  Roomy(const std::vector<OpeningCell>& c, int w_, int h_, bool open, double r)
      : cells(c), w(w_), h(h_), other_open(open) {
    const int n = static_cast<int>(std::ceil(r));
    for (int dy = -n; dy <= n; ++dy)
      for (int dx = -n; dx <= n; ++dx)
        if (dx * dx + dy * dy < r * r) disk.emplace_back(dx, dy);
  }
  bool open(int c, int r) const {
    if (c < 0 || r < 0 || c >= w || r >= h) return false;
    const OpeningCell v = cells[static_cast<std::size_t>(r) * w + c];
    return v == OpeningCell::kFree || (other_open && v == OpeningCell::kOther);
  }
  bool operator()(const View& v, int l, int k) const {
    const int c = v.rows ? k : l, r = v.rows ? l : k;
    for (const auto& [dx, dy] : disk)
      if (!open(c + dx, r + dy)) return false;
    return true;
  }
};

// An opening's throat: lines l0..l1 of its narrowest part, along k0..k1, and its narrowest run.
struct Group {
  int l0, l1, k0, k1, min_run;
};

// Runs of free cells between two wall cells, min_px..max_px long, grouped (4-neighbours); of each
// group its throat, the lines around the narrowest run no more than `tol` cells wider (ragged
// jambs of a SLAM map flare out from there).
std::vector<Group> candidate_groups(const View& v, int min_px, int max_px, int tol) {
  std::vector<std::uint16_t> run(v.cells.size(), 0);  // max_px fits
  for (int line = 0; line < v.n_lines(); ++line)
    for (int k = 0; k < v.n_along();) {
      if (v.at(line, k) != OpeningCell::kFree) {
        ++k;
        continue;
      }
      const int k0 = k;
      while (k < v.n_along() && v.at(line, k) == OpeningCell::kFree) ++k;
      const int len = k - k0;
      if (v.at(line, k0 - 1) == OpeningCell::kWall && v.at(line, k) == OpeningCell::kWall &&
          len >= min_px && len <= max_px)
        for (int j = k0; j < k; ++j) run[v.idx(line, j)] = static_cast<std::uint16_t>(len);
    }
  std::vector<Group> groups;
  std::vector<std::uint8_t> seen(run.size(), 0);
  for (int line = 0; line < v.n_lines(); ++line)
    for (int k = 0; k < v.n_along(); ++k) {
      if (!run[v.idx(line, k)] || seen[v.idx(line, k)]) continue;
      // Per line of the group: its cells' extent along.
      std::vector<std::pair<int, int>> span;  // indexed by line - first line
      int first = line;
      std::deque<std::pair<int, int>> q{{line, k}};
      seen[v.idx(line, k)] = 1;
      while (!q.empty()) {
        const auto [l, a] = q.front();
        q.pop_front();
        if (l < first) {
          span.insert(span.begin(), first - l, {a, a});
          first = l;
        }
        if (l - first >= static_cast<int>(span.size())) span.resize(l - first + 1, {a, a});
        auto& sp = span[l - first];
        sp = {std::min(sp.first, a), std::max(sp.second, a)};
        const int dl[4] = {1, -1, 0, 0}, da[4] = {0, 0, 1, -1};
        for (int d = 0; d < 4; ++d) {
          const int nl = l + dl[d], na = a + da[d];
          if (!v.inside(nl, na) || !run[v.idx(nl, na)] || seen[v.idx(nl, na)]) continue;
          seen[v.idx(nl, na)] = 1;
          q.emplace_back(nl, na);
        }
      }
      auto len = [&](int i) { return span[i].second - span[i].first + 1; };
      int best = 0;
      for (int i = 1; i < static_cast<int>(span.size()); ++i)
        if (len(i) < len(best)) best = i;
      int i0 = best, i1 = best;
      while (i0 > 0 && len(i0 - 1) < len(best) + tol) --i0;
      while (i1 + 1 < static_cast<int>(span.size()) && len(i1 + 1) < len(best) + tol) ++i1;
      Group g{first + i0, first + i1, span[best].first, span[best].second, len(best)};
      for (int i = i0; i <= i1; ++i)
        g.k0 = std::min(g.k0, span[i].first), g.k1 = std::max(g.k1, span[i].second);
      groups.push_back(g);
    }
  return groups;
}

// The walls at both ends go on along the opening's line for `run` cells, with holes of at most
// one cell (a SLAM map's ragged wall): an opening between two wall runs, not a gap beside a
// speck, a cupboard's end or a pillar.
bool between_wall_runs(const View& v, const Group& g, int run, int max_hole) {
  for (const int dir : {-1, 1}) {
    int length = 0, hole = 0;
    for (int j = 1; j <= run && hole <= max_hole; ++j) {
      const int k = dir < 0 ? g.k0 - j : g.k1 + j;
      bool wall = false;
      for (int l = g.l0 - 2; l <= g.l1 + 2 && !wall; ++l) wall = v.at(l, k) == OpeningCell::kWall;
      hole = wall ? 0 : hole + 1;
      length = wall ? j : length;
    }
    if (length < run) return false;
  }
  return true;
}

// Share of free cells (or, given other_open, cells not seen yet) across the opening on a line.
double free_share(const View& v, const Group& g, int line, bool other_open) {
  int n = 0;
  for (int k = g.k0; k <= g.k1; ++k) {
    const OpeningCell c = v.at(line, k);
    n += c == OpeningCell::kFree || (other_open && c == OpeningCell::kOther);
  }
  return static_cast<double>(n) / (g.k1 - g.k0 + 1);
}

// Flood from the cells just beyond one side (dir -1: before l0, +1: after l1) through `way`
// cells within `probe` lines of it on that side, or within `radius` of its centre, never
// into the opening itself: how many cells it holds, and whether it reached the other side.
struct Flood {
  std::size_t cells = 0;
  bool met_other_side = false;
};
Flood flood_side(const View& v, const Group& g, int dir, int probe, int radius, const Roomy& way) {
  const int start_line = dir < 0 ? g.l0 - 1 : g.l1 + 1;
  const int other_line = dir < 0 ? g.l1 + 1 : g.l0 - 1;
  const double cl = 0.5 * (g.l0 + g.l1), ck = 0.5 * (g.k0 + g.k1);
  const int reach = std::max(radius, probe + (g.k1 - g.k0));
  const int l_lo = g.l0 - reach - 1, k_lo = g.k0 - reach - 1;
  const int wl = (g.l1 - g.l0) + 2 * reach + 3, wk = (g.k1 - g.k0) + 2 * reach + 3;
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(wl) * wk, 0);
  auto enter = [&](int l, int k) -> bool {
    const int il = l - l_lo, ik = k - k_lo;
    if (il < 0 || ik < 0 || il >= wl || ik >= wk || !v.inside(l, k)) return false;
    auto& s = seen[static_cast<std::size_t>(il) * wk + ik];
    if (s) return false;
    s = 1;
    return way(v, l, k);
  };
  std::deque<std::pair<int, int>> q;
  for (int k = g.k0; k <= g.k1; ++k)
    if (enter(start_line, k)) q.emplace_back(start_line, k);
  Flood f;
  const double r2 = static_cast<double>(radius) * radius;
  while (!q.empty()) {
    const auto [l, k] = q.front();
    q.pop_front();
    ++f.cells;
    if (l == other_line && k >= g.k0 && k <= g.k1) f.met_other_side = true;
    const int dl[4] = {1, -1, 0, 0}, dk[4] = {0, 0, 1, -1};
    for (int d = 0; d < 4; ++d) {
      const int nl = l + dl[d], nk = k + dk[d];
      if (nl >= g.l0 && nl <= g.l1 && nk >= g.k0 && nk <= g.k1) continue;  // the opening
      const int beyond = dir < 0 ? g.l0 - nl : nl - g.l1;
      const bool in_probe =
          beyond >= 1 && beyond <= probe && nk >= g.k0 - probe && nk <= g.k1 + probe;
      const double dlc = nl - cl, dkc = nk - ck;
      if ((in_probe || dlc * dlc + dkc * dkc <= r2) && enter(nl, nk)) q.emplace_back(nl, nk);
    }
  }
  return f;
}

// The widest free run through the opening's middle on the lines near0..near1 beyond one side:
// a door opens into space wider than itself, a narrowing of a corridor does not.
int side_width(const View& v, const Group& g, int dir, int near0, int near1, bool other_open) {
  const int kc = (g.k0 + g.k1) / 2;
  auto open = [&](int l, int k) {
    const OpeningCell c = v.at(l, k);
    return c == OpeningCell::kFree || (other_open && c == OpeningCell::kOther);
  };
  int best = 0;
  for (int d = near0; d <= near1; ++d) {
    const int l = dir < 0 ? g.l0 - d : g.l1 + d;
    if (!open(l, kc)) continue;
    int a = kc, b = kc;
    while (open(l, a - 1) && kc - a < 4 * (g.k1 - g.k0 + 1)) --a;
    while (open(l, b + 1) && b - kc < 4 * (g.k1 - g.k0 + 1)) ++b;
    best = std::max(best, b - a + 1);
  }
  return best;
}

struct Candidate {
  RasterOpening o;
  int width_px;
};

}  // namespace

std::vector<RasterOpening> find_openings(const std::vector<OpeningCell>& cells, int width,
                                         int height, double cell_m, const OpeningSettings& s,
                                         OpeningCounts* counts) {
  s.validate();
  if (!(cell_m > 0) || !std::isfinite(cell_m)) throw Error("openings", "cell_m must be > 0");
  if (cells.size() != static_cast<std::size_t>(width) * height)
    throw Error("openings", "the raster's size does not match width x height");
  OpeningCounts n;
  const int min_px = static_cast<int>(std::ceil(s.min_width_m / cell_m - 1e-9));
  const int max_px = static_cast<int>(std::floor(s.max_width_m / cell_m + 1e-9));
  if (s.max_width_m / cell_m > 60000)
    throw Error("openings", "max_width_m is more than 60,000 cells: the cell size is wrong");
  const int max_depth = std::max(1, static_cast<int>(std::round(s.max_depth_m / cell_m)));
  const int probe = std::max(1, static_cast<int>(std::round(s.side_probe_m / cell_m)));
  const int margin = static_cast<int>(std::round(s.side_margin_m / cell_m));
  const int radius = static_cast<int>(std::round(s.separation_radius_m / cell_m));
  const int tol = std::max(1, margin);
  const int near0 = std::max(1, static_cast<int>(std::round(0.3 / cell_m)));
  const int near1 = std::max(near0, static_cast<int>(std::round(0.6 / cell_m)));
  const int max_hole = std::max(1, static_cast<int>(std::round(0.1 / cell_m)));
  const int jamb = std::max(1, static_cast<int>(std::round(s.jamb_min_length_m / cell_m)));
  // Space beyond a side may be what is not seen yet (the grid); a way around goes through free
  // cells only: the unknown is no way around.
  const double clear = 0.5 * s.around_min_width_m / cell_m;
  const Roomy room(cells, width, height, s.other_is_open, clear),
      way(cells, width, height, false, clear);
  // Pass 1: door-shaped openings into space wider than themselves.
  struct Pending {
    bool rows;
    Group g;
  };
  std::vector<Pending> pending;
  for (const bool rows : {true, false}) {
    const View v{cells, width, height, rows};
    for (const Group& g : candidate_groups(v, min_px, max_px, tol)) {
      ++n.candidates;
      const int depth = g.l1 - g.l0 + 1, wpx = g.k1 - g.k0 + 1;
      if (depth > max_depth || wpx > max_px + tol || !between_wall_runs(v, g, jamb, max_hole)) {
        ++n.not_door_shaped;
        continue;
      }
      // A door joins two spaces: the lines just before and after it are mostly free (a pocket
      // in a wall drawn as two lines is closed on both).
      if (free_share(v, g, g.l0 - 1, s.other_is_open) < 0.5 ||
          free_share(v, g, g.l1 + 1, s.other_is_open) < 0.5) {
        ++n.closed_side;
        continue;
      }
      const double min_cells = s.side_min_area_m2 / (cell_m * cell_m);
      const auto area = [&](int dir) {
        return static_cast<double>(flood_side(v, g, dir, probe, 0, room).cells);
      };
      if (side_width(v, g, -1, near0, near1, s.other_is_open) < wpx + margin ||
          side_width(v, g, +1, near0, near1, s.other_is_open) < wpx + margin ||
          area(-1) < min_cells || area(+1) < min_cells) {
        ++n.narrow_side;
        continue;
      }
      pending.push_back({rows, g});
    }
  }
  // Pass 2: the sides meet nearby only through the opening.
  std::vector<Candidate> found;
  for (const Pending& p : pending) {
    const View v{cells, width, height, p.rows};
    const Group& g = p.g;
    if (radius > 0 && (flood_side(v, g, -1, probe, radius, way).met_other_side ||
                       flood_side(v, g, +1, probe, radius, way).met_other_side)) {
      ++n.not_separating;
      continue;
    }
    const int depth = g.l1 - g.l0 + 1, wpx = g.k1 - g.k0 + 1;
    RasterOpening o;
    o.along_rows = p.rows;
    o.c0 = p.rows ? g.k0 : g.l0, o.c1 = p.rows ? g.k1 : g.l1;
    o.r0 = p.rows ? g.l0 : g.k0, o.r1 = p.rows ? g.l1 : g.k1;
    o.width_m = g.min_run * cell_m, o.depth_m = depth * cell_m;
    found.push_back({o, wpx});
  }
  // One door per opening: the narrowest of those whose boxes lie within merge_distance_m.
  std::stable_sort(found.begin(), found.end(),
                   [](const Candidate& a, const Candidate& b) { return a.width_px < b.width_px; });
  const int gap = static_cast<int>(std::round(s.merge_distance_m / cell_m));
  std::vector<RasterOpening> out;
  for (const Candidate& c : found) {
    bool near = false;
    for (const RasterOpening& o : out)
      near = near || (c.o.c0 <= o.c1 + gap && o.c0 <= c.o.c1 + gap && c.o.r0 <= o.r1 + gap &&
                      o.r0 <= c.o.r1 + gap);
    if (near) {
      ++n.merged;
      continue;
    }
    out.push_back(c.o);
  }
  std::sort(out.begin(), out.end(), [](const RasterOpening& a, const RasterOpening& b) {
    return a.r0 != b.r0 ? a.r0 < b.r0 : a.c0 < b.c0;
  });
  if (counts) *counts = n;
  return out;
}

}  // namespace gridnbv
