#include "gridnbv/grid/nav_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "gridnbv/core/error.hpp"
#include "gridnbv/core/format.hpp"
#include "gridnbv/io/atomic_file.hpp"

namespace gridnbv {

namespace {
constexpr double kBinBelowFloorM = 0.4;  // bins start this far below the floor
constexpr double kBinM = 0.05;
constexpr int kBins = 64;   // so they end 2.8 m above the floor
constexpr int kChunk = 64;  // the grid grows in steps of 64 cells

std::uint64_t bin_mask(int lo, int hi) {
  lo = std::max(lo, 0);
  hi = std::min(hi, kBins - 1);
  if (lo > hi) return 0;
  return (~0ull >> (63 - hi)) & (~0ull << lo);
}

// Rounded to the nearest millimetre, clamped to +-32 m; branch-free (the insertion's hot loop).
std::int16_t to_mm(float z) {
  const float mm = std::min(std::max(z * 1000.0f, -32000.0f), 32000.0f);
  return static_cast<std::int16_t>(static_cast<int>(mm + 32768.5f) - 32768);
}
}  // namespace

void GridSettings::validate() const {
  auto bad = [](const std::string& m) { throw Error("grid", m); };
  for (double v : {cell_m, floor_z_m, floor_tolerance_m, robot_height_m, ceiling_cutoff_m,
                   robot_radius_m, passage_radius_m, passage_cost, step_max_m, slope_max_deg,
                   slope_baseline_m, ground_max_height_m, grow_margin_m})
    if (!std::isfinite(v)) bad("every setting must be finite");
  if (!(cell_m >= 0.005 && cell_m <= 1.0)) bad("cell_m must lie in [0.005, 1]");
  if (!(floor_tolerance_m > 0 && floor_tolerance_m < robot_height_m))
    bad("floor_tolerance_m must lie in (0, robot_height_m)");
  if (!(robot_height_m < ceiling_cutoff_m)) bad("ceiling_cutoff_m must exceed robot_height_m");
  if (ceiling_cutoff_m > kBins * kBinM - kBinBelowFloorM)
    bad("ceiling_cutoff_m must be at most 2.8 m (the height bins end there)");
  if (!(robot_radius_m >= 0 && robot_radius_m <= 5)) bad("robot_radius_m must lie in [0, 5]");
  if (!(passage_radius_m >= 0 && passage_radius_m <= robot_radius_m))
    bad("passage_radius_m (" + fmt_g(passage_radius_m) + ") must lie in [0, robot_radius_m = " +
        fmt_g(robot_radius_m) + "]: a path cannot need more room than a goal");
  if (!(passage_cost >= 0 && passage_cost <= 1000)) bad("passage_cost must lie in [0, 1000]");
  if (!(step_max_m > 0)) bad("step_max_m must be > 0");
  if (!(slope_max_deg > 0 && slope_max_deg < 90)) bad("slope_max_deg must lie in (0, 90)");
  if (!(slope_baseline_m >= cell_m)) bad("slope_baseline_m must be at least one cell");
  if (!(ground_max_height_m >= 0 && ground_max_height_m < robot_height_m))
    bad("ground_max_height_m must lie in [0, robot_height_m)");
  if (!(grow_margin_m > std::max(robot_radius_m, slope_baseline_m) + 2 * cell_m))
    bad("grow_margin_m must exceed robot_radius_m and slope_baseline_m");
  if (max_cells < 1) bad("max_cells must be >= 1");
}

NavGrid::NavGrid(const GridSettings& s) : s_(s) {
  s_.validate();
  const auto disk = [&](double radius_m) {
    const double r = radius_m / s_.cell_m + 1e-9;  // 0.3 / 0.05 must give 6 cells, not 5.999
    const int ri = static_cast<int>(std::floor(r));
    std::vector<std::pair<int, int>> rows;
    for (int dy = -ri; dy <= ri; ++dy)
      rows.emplace_back(dy,
                        static_cast<int>(std::floor(std::sqrt(std::max(0.0, r * r - dy * dy)))));
    return rows;
  };
  disk_ = disk(s_.robot_radius_m);
  tight_disk_ = disk(s_.passage_radius_m);
  slope_cells_ = std::max(1, static_cast<int>(std::lround(s_.slope_baseline_m / s_.cell_m)));
  const double z0 = s_.floor_z_m - kBinBelowFloorM;
  band_.floor = static_cast<float>(s_.floor_z_m);
  band_.ground_max = static_cast<float>(s_.floor_z_m + s_.ground_max_height_m);
  band_.inv_bin = static_cast<float>(1.0 / kBinM);
  band_.low = static_cast<float>((s_.floor_tolerance_m - z0) / kBinM - 0.5);
  band_.high = static_cast<float>((s_.robot_height_m - z0) / kBinM - 0.5);
  band_.top = static_cast<float>((s_.ceiling_cutoff_m - z0) / kBinM - 0.5);
  step_mm_ = static_cast<int>(std::lround(s_.step_max_m * 1000));
  slope_rise_mm_ = static_cast<int>(slope_cells_ * s_.cell_m *
                                    std::tan(s_.slope_max_deg * std::numbers::pi / 180.0) * 1000.0);
}

void NavGrid::clear_cells() {
  std::fill(cells_.begin(), cells_.end(), GridCell{});
  std::fill(near_.begin(), near_.end(), std::uint16_t{0});
  std::fill(tight_.begin(), tight_.end(), std::uint16_t{0});
}

void NavGrid::clear() {
  cells_.clear();
  near_.clear();
  tight_.clear();
  width_ = height_ = 0;
  origin_ = Vec2::Zero();
}

std::optional<Eigen::Vector2i> NavGrid::cell_of(const Vec2& p) const {
  const int ix = static_cast<int>(std::floor((p.x() - origin_.x()) / s_.cell_m));
  const int iy = static_cast<int>(std::floor((p.y() - origin_.y()) / s_.cell_m));
  if (!contains(ix, iy)) return std::nullopt;
  return Eigen::Vector2i(ix, iy);
}

std::size_t NavGrid::count(GridFlag f) const {
  return static_cast<std::size_t>(std::count_if(
      cells_.begin(), cells_.end(), [f](const GridCell& c) { return (c.flags & f) != 0; }));
}

void NavGrid::grow_to(const Vec2& lo, const Vec2& hi) {
  const double cm = s_.cell_m;
  // Global cell indices (anchored at the world origin) keep cells aligned across growth.
  auto gidx = [cm](double v) { return static_cast<long long>(std::floor(v / cm)); };
  const long long gx0 = std::llround(origin_.x() / cm), gy0 = std::llround(origin_.y() / cm);
  const long long need_x0 = gidx(lo.x()), need_y0 = gidx(lo.y()), need_x1 = gidx(hi.x()),
                  need_y1 = gidx(hi.y());
  if (!cells_.empty() && need_x0 >= gx0 && need_y0 >= gy0 && need_x1 < gx0 + width_ &&
      need_y1 < gy0 + height_)
    return;
  const long long m = static_cast<long long>(std::ceil(s_.grow_margin_m / cm));
  auto align_down = [](long long v) {
    return v >= 0 ? v / kChunk * kChunk : -((-v + kChunk - 1) / kChunk) * kChunk;
  };
  long long nx0 = align_down(need_x0 - m), ny0 = align_down(need_y0 - m);
  long long nx1 = align_down(need_x1 + m) + kChunk, ny1 = align_down(need_y1 + m) + kChunk;
  if (!cells_.empty()) {
    nx0 = std::min(nx0, gx0), ny0 = std::min(ny0, gy0);
    nx1 = std::max(nx1, gx0 + width_), ny1 = std::max(ny1, gy0 + height_);
  }
  const long long nw = nx1 - nx0, nh = ny1 - ny0;
  if (nw > 2'000'000'000LL || nh > 2'000'000'000LL ||
      static_cast<std::uint64_t>(nw) * static_cast<std::uint64_t>(nh) > s_.max_cells)
    throw Error("grid", "a point at (" + std::to_string(lo.x()) + ", " + std::to_string(lo.y()) +
                            ")..(" + std::to_string(hi.x()) + ", " + std::to_string(hi.y()) +
                            ") would grow the grid to " + std::to_string(nw) + " x " +
                            std::to_string(nh) + " cells, more than max_cells");
  std::vector<GridCell> next(static_cast<std::size_t>(nw * nh));
  std::vector<std::uint16_t> next_near(next.size(), 0), next_tight(next.size(), 0);
  for (int y = 0; y < height_; ++y) {
    const std::ptrdiff_t from = static_cast<std::ptrdiff_t>(y) * width_;
    const std::ptrdiff_t to = static_cast<std::ptrdiff_t>((gy0 + y - ny0) * nw + (gx0 - nx0));
    std::copy_n(cells_.begin() + from, width_, next.begin() + to);
    std::copy_n(near_.begin() + from, width_, next_near.begin() + to);
    std::copy_n(tight_.begin() + from, width_, next_tight.begin() + to);
  }
  cells_.swap(next);
  near_.swap(next_near);
  tight_.swap(next_tight);
  width_ = static_cast<int>(nw);
  height_ = static_cast<int>(nh);
  origin_ = Vec2(static_cast<double>(nx0) * cm, static_cast<double>(ny0) * cm);
}

// Direct attributes from the cell's points (Sec. II): the bands are read against the cell's own
// ground where it has one, else against the floor.
void NavGrid::classify(GridCell& c) const {
  c.flags &= ~(kLowObstacle | kHighObstacle | kWall | kGround | kHasFloor);
  if (!(c.flags & kExplored)) return;
  const float g = c.z_min_mm * 1e-3f;
  const bool has_floor = g <= band_.ground_max;
  const float ref = has_floor ? g : band_.floor;
  // Bin b (centre z0 + (b + 0.5) * kBinM) lies in a band (a, b] of heights above ref; the offsets
  // are kept in bin units (band_), so this is three float-to-int conversions.
  const float r = ref * band_.inv_bin;
  auto first_above = [&](float off) {
    const float x = r + off;
    const int i = static_cast<int>(x);
    return i - (x < static_cast<float>(i)) + 1;  // floor(x) + 1
  };
  const int low0 = first_above(band_.low), high0 = first_above(band_.high);
  const int top = first_above(band_.top) - 1;
  const bool low = (c.bins & bin_mask(low0, high0 - 1)) != 0;
  const bool high = (c.bins & bin_mask(high0, top)) != 0;
  if (low) c.flags |= kLowObstacle;
  if (high) c.flags |= kHighObstacle;
  if (low && high) c.flags |= kWall;
  if (has_floor) c.flags |= kHasFloor;
  if (has_floor && !low) c.flags |= kGround;
}

namespace {
void stamp_disk(std::vector<std::uint16_t>& plane, int w, int h,
                const std::vector<std::pair<int, int>>& disk, int ix, int iy, int delta) {
  for (const auto& [dy, hw] : disk) {
    const int y = iy + dy;
    if (y < 0 || y >= h) continue;
    const int x0 = std::max(0, ix - hw), x1 = std::min(w - 1, ix + hw);
    std::uint16_t* row = &plane[static_cast<std::size_t>(y) * w];
    for (int x = x0; x <= x1; ++x) row[x] = static_cast<std::uint16_t>(row[x] + delta);
  }
}
}  // namespace

void NavGrid::stamp_near(int ix, int iy, int delta) {
  stamp_disk(near_, width_, height_, disk_, ix, iy, delta);
  stamp_disk(tight_, width_, height_, tight_disk_, ix, iy, delta);
}

// The passage plane from the cells (a loaded grid file holds only the robot_radius_m plane).
void NavGrid::restamp_tight() {
  tight_.assign(cells_.size(), 0);
  for (std::size_t i = 0; i < cells_.size(); ++i)
    if (cells_[i].flags & (kLowObstacle | kStepEdge))
      stamp_disk(tight_, width_, height_, tight_disk_, static_cast<int>(i % width_),
                 static_cast<int>(i / width_), 1);
}

// Indirect attributes that depend on neighbours: steps and slopes (Sec. II, last paragraph) and
// whether an unexplored cell (a possible hole) lies next to the cell.
// Rechecked cells lie at least a slope baseline and two cells inside the grid (insert's guard), so
// their neighbours are addressed without bounds checks.
void NavGrid::recheck(std::size_t i) {
  GridCell* c = &cells_[i];
  const bool was_edge = c->flags & kStepEdge;
  c->flags &= ~(kStep | kStepEdge | kInterior);
  bool step = false, edge = false;
  if (c->flags & kExplored) {
    const std::ptrdiff_t w = width_;
    const std::ptrdiff_t ring[8] = {-w - 1, -w, -w + 1, -1, 1, w - 1, w, w + 1};
    // Interior: the floor is known all around (seen, or an obstacle there): a neighbour seen only
    // from above (the ceiling over a pit whose bottom is hidden) may be a hole.
    bool interior = true;
    for (const std::ptrdiff_t d : ring)
      interior = interior && (c[d].flags & (kHasFloor | kLowObstacle));
    if (interior) c->flags |= kInterior;
    if (c->flags & kGround) {
      const int g = c->z_min_mm;
      // A height change the points show: the higher side a level (two of its neighbours with a
      // floor within a step of it), not one cell whose floor was not sampled (a wall's foot seen
      // from afar, a spike); against an obstacle's cell only downwards (its lowest point below
      // this ground: a drop), as an obstacle's lowest point above it says nothing of the floor.
      auto level = [&](const GridCell* h) {
        int near = 0;
        for (const std::ptrdiff_t d : ring)
          near += (h[d].flags & kHasFloor) && std::abs(h[d].z_min_mm - h->z_min_mm) <= step_mm_;
        return near >= 2;
      };
      auto differs = [&](std::ptrdiff_t d, int limit_mm) {
        const GridCell& n = c[d];
        if (!(n.flags & kHasFloor)) return false;
        const int dz = n.z_min_mm - g;
        if (!(n.flags & kGround)) return -dz > limit_mm && level(c);
        return std::abs(dz) > limit_mm && level(dz > 0 ? c + d : c);
      };
      for (const std::ptrdiff_t d : ring) edge = edge || differs(d, step_mm_);
      step = edge;
      const std::ptrdiff_t k = slope_cells_;
      for (const std::ptrdiff_t d : {k, -k, k * w, -k * w})
        step = step || differs(d, slope_rise_mm_);
      if (step) c->flags |= kStep;
      if (edge) c->flags |= kStepEdge;
    }
  }
  // A step's edge keeps the robot's footprint off as an obstacle does: its centre stays a radius
  // away, so no wheel hangs over a drop. (Cells a slope baseline away are steps, not edges.)
  if (edge != was_edge)
    stamp_near(static_cast<int>(i % width_), static_cast<int>(i / width_), edge ? 1 : -1);
}

std::size_t NavGrid::mark_void(std::span<const Vec2> pts) { return mark_unexplored(pts, kVoid); }
std::size_t NavGrid::mark_unseen(std::span<const Vec2> pts) {
  return mark_unexplored(pts, kUnseen);
}

std::size_t NavGrid::mark_unexplored(std::span<const Vec2> pts, GridFlag flag) {
  if (pts.empty()) return 0;
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  std::size_t usable = 0;
  for (const Vec2& p : pts)
    if (p.allFinite() && p.cwiseAbs().maxCoeff() < 1e7)
      lo = lo.cwiseMin(p), hi = hi.cwiseMax(p), ++usable;
  if (usable == 0) return 0;
  grow_to(lo, hi);
  std::size_t marked = 0;
  for (const Vec2& p : pts) {
    if (!(p.allFinite() && p.cwiseAbs().maxCoeff() < 1e7)) continue;
    const auto c = cell_of(p);
    if (!c) continue;
    GridCell& cell = cells_[index(c->x(), c->y())];
    if (cell.flags & (kExplored | flag)) continue;
    cell.flags |= flag;
    ++marked;
  }
  return marked;
}

InsertStats NavGrid::insert(const PointCloud& pc) {
  InsertStats st;
  const std::size_t touched = bin_points(pc, st);
  st.cells_touched = touched;
  if (touched > 0) reclassify(touched, st);
  return st;
}

// The points into their cells' heights and bins; returns the cells touched (their state before,
// in before_). A touched cell marks cells a slope baseline away for a recheck, which reads as far
// again: so every touched cell lies at least `guard` cells inside the grid, and the offsets need
// no bounds checks. A point outside the grid or within the guard band of its edge grows it once to
// hold all the points still to come (plus the band and the margin), and the cells already touched
// are re-addressed; so there is no separate bounds pass in the common case.
std::size_t NavGrid::bin_points(const PointCloud& pc, InsertStats& st) {
  const std::uint8_t* ret = pc.returned.empty() ? nullptr : pc.returned.data();
  // A returned point with finite coordinates (|v| < 1e7 is false for NaN and infinities).
  auto usable = [&](std::size_t i) {
    const Vec3f& p = pc.points[i];
    return (!ret || ret[i]) && std::abs(p.x()) < 1e7f && std::abs(p.y()) < 1e7f &&
           std::abs(p.z()) < 1e7f;
  };
  const std::size_t n = pc.size();
  if (before_.size() < n) before_.resize(n);
  Before* before = before_.data();
  std::size_t n_before = 0;
  const float inv = static_cast<float>(1.0 / s_.cell_m);
  const float z0 = static_cast<float>(s_.floor_z_m - kBinBelowFloorM);
  const float inv_bin = static_cast<float>(1.0 / kBinM);
  float ox = 0, oy = 0;
  std::uint32_t w = 0, h = 0;
  GridCell* cells = nullptr;
  auto refresh = [&] {
    ox = static_cast<float>(origin_.x()), oy = static_cast<float>(origin_.y());
    w = static_cast<std::uint32_t>(width_), h = static_cast<std::uint32_t>(height_);
    cells = cells_.data();
  };
  refresh();
  const float guard = static_cast<float>(2 * slope_cells_ + 2);
  const double guard_m = guard * s_.cell_m;
  auto grow_for_rest = [&](std::size_t from) {
    constexpr float inf = std::numeric_limits<float>::infinity();
    float x0 = inf, y0 = inf, x1 = -inf, y1 = -inf;
    for (std::size_t i = from; i < n; ++i) {
      if (!usable(i)) continue;
      const Vec3f& p = pc.points[i];
      x0 = std::min(x0, p.x()), y0 = std::min(y0, p.y()), x1 = std::max(x1, p.x()),
      y1 = std::max(y1, p.y());
    }
    const Vec2 old_origin = origin_;
    const std::uint32_t old_w = w;
    grow_to(Vec2(x0 - guard_m, y0 - guard_m), Vec2(x1 + guard_m, y1 + guard_m));
    const long long dx = std::llround((old_origin.x() - origin_.x()) / s_.cell_m);
    const long long dy = std::llround((old_origin.y() - origin_.y()) / s_.cell_m);
    for (std::size_t k = 0; k < n_before; ++k) {
      const long long ix = before[k].idx % old_w + dx, iy = before[k].idx / old_w + dy;
      before[k].idx = static_cast<std::uint32_t>(iy * width_ + ix);
    }
    refresh();
    st.grew = true;
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (!usable(i)) continue;
    ++st.points;
    const Vec3f& p = pc.points[i];
    const float fx = (p.x() - ox) * inv, fy = (p.y() - oy) * inv;
    if (!(fx >= guard && fy >= guard && fx < static_cast<float>(w) - guard &&
          fy < static_cast<float>(h) - guard)) {
      grow_for_rest(i);
      --st.points, --i;  // this point again, in the grown grid
      continue;
    }
    const std::uint32_t idx = static_cast<std::uint32_t>(fy) * w + static_cast<std::uint32_t>(fx);
    GridCell& c = cells[idx];
    before[n_before] = {idx, c.z_min_mm, c.flags};  // kept only on the cell's first touch
    n_before += !(c.flags & kTouched);
    c.flags |= kTouched | kExplored;
    const std::int16_t zmm = to_mm(p.z());
    c.z_min_mm = std::min(c.z_min_mm, zmm);
    c.z_max_mm = std::max(c.z_max_mm, zmm);
    const float b = (p.z() - z0) * inv_bin;
    if (b >= 0.0f && b < static_cast<float>(kBins)) c.bins |= 1ull << static_cast<int>(b);
  }
  return n_before;
}

// Re-reads the touched cells; a change of a cell's ground marks the cells within two (and the
// cells a slope baseline away) for a recheck. Touched cells lie the guard band inside the grid, so
// the offsets need no bounds checks; marked cells are then swept in memory order.
void NavGrid::reclassify(std::size_t touched, InsertStats& st) {
  const std::uint32_t w = static_cast<std::uint32_t>(width_),
                      h = static_cast<std::uint32_t>(height_);
  GridCell* cells = cells_.data();
  const std::int64_t sw = width_, sk = slope_cells_;
  // The 5 x 5 block (a step's higher side is judged by its own neighbours, recheck) and the
  // cells a slope baseline away.
  std::int64_t around[29];
  int n_around = 0;
  for (std::int64_t dy = -2; dy <= 2; ++dy)
    for (std::int64_t dx = -2; dx <= 2; ++dx) around[n_around++] = dy * sw + dx;
  for (const std::int64_t d : {sk, -sk, sk * sw, -sk * sw}) around[n_around++] = d;
  constexpr std::uint16_t kShape =
      kExplored | kGround | kHasFloor | kLowObstacle;  // what neighbours read
  std::uint32_t x_lo = w, x_hi = 0, y_lo = h, y_hi = 0;
  for (std::size_t k = 0; k < touched; ++k) {
    const Before& b = before_[k];
    GridCell& c = cells[b.idx];
    c.flags &= ~kTouched;
    st.cells_newly_explored += !(b.flags & kExplored);
    classify(c);
    const bool was_low = b.flags & kLowObstacle, is_low = c.flags & kLowObstacle;
    if (was_low != is_low)
      stamp_near(static_cast<int>(b.idx % w), static_cast<int>(b.idx / w), is_low ? 1 : -1);
    if (b.z_min_mm != c.z_min_mm || ((b.flags ^ c.flags) & kShape)) {
      for (const std::int64_t d : around) cells[b.idx + d].flags |= kRecheck;
      const std::uint32_t ix = b.idx % w, iy = b.idx / w;
      x_lo = std::min(x_lo, ix), x_hi = std::max(x_hi, ix), y_lo = std::min(y_lo, iy),
      y_hi = std::max(y_hi, iy);
    }
  }
  if (x_lo > x_hi) return;
  const std::uint32_t k = static_cast<std::uint32_t>(std::max<std::int64_t>(sk, 2));
  for (std::uint32_t y = y_lo - k; y <= y_hi + k; ++y)
    for (std::uint32_t i = y * w + x_lo - k, end = y * w + x_hi + k; i <= end; ++i) {
      if (!(cells[i].flags & kRecheck)) continue;
      cells[i].flags &= ~kRecheck;
      recheck(i);
      ++st.cells_rechecked;
    }
}

namespace {
// Version 3 added passage_radius_m and passage_cost (version 2 files load with their defaults).
constexpr char kMagic[16] = {'G', 'R', 'I', 'D', 'N', 'B', 'V', '-',
                             'G', 'R', 'I', 'D', 0,   0,   0,   3};
constexpr std::size_t kV2Settings = 12;

std::vector<double> settings_values(const GridSettings& s) {
  return {s.cell_m,
          s.floor_z_m,
          s.floor_tolerance_m,
          s.robot_height_m,
          s.ceiling_cutoff_m,
          s.robot_radius_m,
          s.step_max_m,
          s.slope_max_deg,
          s.slope_baseline_m,
          s.ground_max_height_m,
          s.grow_margin_m,
          static_cast<double>(s.max_cells),
          s.passage_radius_m,
          s.passage_cost};
}
}  // namespace

void NavGrid::save(const std::string& path) const {
  write_file_atomic(path, [&](std::ostream& out) {
    out.write(kMagic, 16);
    const auto v = settings_values(s_);
    const std::uint32_t n = static_cast<std::uint32_t>(v.size());
    out.write(reinterpret_cast<const char*>(&n), 4);
    out.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * 8));
    const std::int32_t wh[2] = {width_, height_};
    out.write(reinterpret_cast<const char*>(wh), 8);
    out.write(reinterpret_cast<const char*>(origin_.data()), 16);
    out.write(reinterpret_cast<const char*>(cells_.data()),
              static_cast<std::streamsize>(cells_.size() * sizeof(GridCell)));
    out.write(reinterpret_cast<const char*>(near_.data()),
              static_cast<std::streamsize>(near_.size() * 2));
  });
}

NavGrid NavGrid::load(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(path, "no such file");
  const auto size = std::filesystem::file_size(path, ec);
  std::ifstream in(path, std::ios::binary);
  char magic[16];
  if (!in.read(magic, 16) || std::memcmp(magic, kMagic, 12) != 0)
    throw Error(path, "not a gridnbv grid file");
  const bool v2 = std::memcmp(magic, kMagic, 15) == 0 && magic[15] == 2;
  if (!v2 && std::memcmp(magic, kMagic, 16) != 0)
    throw Error(path, "unsupported grid file version");
  std::uint32_t n = 0;
  in.read(reinterpret_cast<char*>(&n), 4);
  if (!in || n != (v2 ? kV2Settings : settings_values(GridSettings{}).size()))
    throw Error(path, "bad settings block");
  std::vector<double> v(n);
  in.read(reinterpret_cast<char*>(v.data()), n * 8);
  GridSettings s;
  double* fields[] = {
      &s.cell_m,           &s.floor_z_m,           &s.floor_tolerance_m, &s.robot_height_m,
      &s.ceiling_cutoff_m, &s.robot_radius_m,      &s.step_max_m,        &s.slope_max_deg,
      &s.slope_baseline_m, &s.ground_max_height_m, &s.grow_margin_m};
  for (std::size_t k = 0; k < 11; ++k) *fields[k] = v[k];
  if (!(v[11] >= 1 && v[11] < 1e15)) throw Error(path, "bad max_cells");
  s.max_cells = static_cast<std::uint64_t>(v[11]);
  if (!v2)
    s.passage_radius_m = v[12], s.passage_cost = v[13];
  else  // a version 2 grid's inflation may be smaller than the default passage radius
    s.passage_radius_m = std::min(s.passage_radius_m, s.robot_radius_m);
  try {
    s.validate();
  } catch (const Error& e) {
    throw Error(path, e.what());
  }
  std::int32_t wh[2];
  double origin[2];
  in.read(reinterpret_cast<char*>(wh), 8);
  in.read(reinterpret_cast<char*>(origin), 16);
  if (!in || wh[0] < 0 || wh[1] < 0 || !std::isfinite(origin[0]) || !std::isfinite(origin[1]))
    throw Error(path, "bad grid header");
  const std::uint64_t cells = static_cast<std::uint64_t>(wh[0]) * static_cast<std::uint64_t>(wh[1]);
  const std::uint64_t header = 16 + 4 + n * 8 + 8 + 16;
  constexpr std::uint64_t per_cell = sizeof(GridCell) + 2;
  if (size < header || (size - header) != cells * per_cell)
    throw Error(path, "truncated or oversized: " + std::to_string(wh[0]) + " x " +
                          std::to_string(wh[1]) + " cells need " +
                          std::to_string(cells * per_cell) + " bytes");
  NavGrid g(s);
  g.width_ = wh[0];
  g.height_ = wh[1];
  g.origin_ = Vec2(origin[0], origin[1]);
  g.cells_.resize(cells);
  g.near_.resize(cells);
  in.read(reinterpret_cast<char*>(g.cells_.data()),
          static_cast<std::streamsize>(cells * sizeof(GridCell)));
  in.read(reinterpret_cast<char*>(g.near_.data()), static_cast<std::streamsize>(cells * 2));
  if (!in) throw Error(path, "truncated cell data");
  g.restamp_tight();
  return g;
}

std::size_t NavGrid::count_explored() const {
  return static_cast<std::size_t>(std::count_if(
      cells_.begin(), cells_.end(), [](const GridCell& c) { return (c.flags & kExplored) != 0; }));
}

}  // namespace gridnbv
