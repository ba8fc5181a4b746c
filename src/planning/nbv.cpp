#include "gridnbv/planning/nbv.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "gridnbv/core/error.hpp"
#include "gridnbv/core/threads.hpp"

namespace gridnbv {

namespace {
constexpr double kFixed = 1 << 20;  // weights as fixed-point integers: sums are exact in any order

int beams_per_turn(const NbvSettings& s) {
  return static_cast<int>(std::lround(360.0 / s.beam_step_deg));
}
bool multiple_of(double a, double b) { return std::abs(a / b - std::round(a / b)) < 1e-9; }

// What ends a beam in a cell: 0 nothing, 1 a known surface (wall, or an obstacle reaching the
// scan plane), 2 the unknown; 3 is void (looked into, nothing there): the beam goes on, and the
// unknown beyond a void is void too (beyond the edge of the floor the scanner saw nothing, and
// the far rays of a scan are too sparse to mark every cell). An unseen cell (a view aimed at it
// and missed: hidden in 3D) lets the beam go on to what lies beyond.
template <class CodeAt>
SimulatedBeam trace(const NavGrid& g, const Eigen::Vector2i& from, double angle, double max_range_m,
                    CodeAt code) {
  SimulatedBeam b;
  b.angle = angle;
  const double dx = std::cos(angle), dy = std::sin(angle);
  const double max_t = max_range_m / g.cell_m();  // in cells
  int x = from.x(), y = from.y();
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  // Ray from the cell centre; t in cells to the next vertical / horizontal cell border.
  const double inf = std::numeric_limits<double>::infinity();
  const double stx = std::abs(dx) > 1e-12 ? 1.0 / std::abs(dx) : inf;
  const double sty = std::abs(dy) > 1e-12 ? 1.0 / std::abs(dy) : inf;
  double tx = 0.5 * stx, ty = 0.5 * sty;
  bool in_void = false;
  while (true) {
    double t;
    if (tx < ty) {
      t = tx, x += sx, tx += stx;
    } else {
      t = ty, y += sy, ty += sty;
    }
    if (t > max_t) {
      b.range_m = max_range_m;
      return b;
    }
    const int c = g.contains(x, y) ? code(x, y) : 2;
    if (c == 3) {
      in_void = true;
      continue;
    }
    if (c == 2 && in_void) {
      b.range_m = max_range_m;
      return b;
    }
    if (c) {
      b.kind = c == 1 ? SimulatedBeam::kWall : SimulatedBeam::kUnexplored;
      b.range_m = t * g.cell_m();
      return b;
    }
  }
}

int code_of(const NavGrid& g, int x, int y, const NbvSettings& s) {
  const GridCell& c = g.cell(x, y);
  if (!(c.flags & kExplored)) return (c.flags & kVoid) ? 3 : (c.flags & kUnseen) ? 0 : 2;
  if (c.flags & kWall) return 1;
  if (s.obstacles_stop_beams && (c.flags & kLowObstacle) &&
      c.z_max_mm * 1e-3 >= g.settings().floor_z_m + s.scan_height_m)
    return 1;
  return 0;
}

struct Lattice {
  int step = 5;
  std::vector<Eigen::Vector2i> cells;
};

Lattice lattice_of(const NavGrid& g, const NbvSettings& s, const CandidateFilter& allow) {
  Lattice l;
  l.step = std::max(1, static_cast<int>(std::lround(s.candidate_step_m / g.cell_m())));
  const long long ox = std::llround(g.origin().x() / g.cell_m()),
                  oy = std::llround(g.origin().y() / g.cell_m());
  auto first = [&](long long o) { return static_cast<int>(((-o) % l.step + l.step) % l.step); };
  for (int y = first(oy); y < g.height(); y += l.step)
    for (int x = first(ox); x < g.width(); x += l.step)
      if (g.is_drivable(x, y) && (!allow || allow({x, y}))) l.cells.emplace_back(x, y);
  return l;
}

struct Scores {
  std::int64_t wall = 0, unexplored = 0;
  int n_wall = 0, n_unexplored = 0;
};

double quality_of(const Scores& sc, const NbvSettings& s) {
  if (sc.n_wall < s.min_wall_hits || sc.n_unexplored < s.min_unexplored_hits) return 0.0;
  return (s.wall_weight * static_cast<double>(sc.wall) +
          s.unexplored_weight * static_cast<double>(sc.unexplored)) /
         kFixed;
}

void add_beam(Scores& sc, const SimulatedBeam& b, const NbvSettings& s) {
  if (b.kind == SimulatedBeam::kNone) return;
  const std::int64_t w = std::llround(s.weight_at(b.range_m) * kFixed);
  if (b.kind == SimulatedBeam::kWall)
    sc.wall += w, ++sc.n_wall;
  else
    sc.unexplored += w, ++sc.n_unexplored;
}

// Fills a candidate's entry from its per-heading scores; returns the best.
ViewCandidate best_heading(const NavGrid& g, const Eigen::Vector2i& cell,
                           const std::vector<Scores>& per_heading, double path_len,
                           RegionType region, const NbvSettings& s) {
  ViewCandidate v;
  v.cell = cell;
  v.position = g.cell_center(cell.x(), cell.y());
  v.path_length_m = path_len;
  const double travel =
      region != RegionType::kRoom ? s.floor_travel_weight_per_m : s.room_travel_weight_per_m;
  v.raw_quality = -1.0;
  for (int k = 0; k < static_cast<int>(per_heading.size()); ++k) {
    const double q = quality_of(per_heading[k], s);
    if (q > v.raw_quality) {
      v.raw_quality = q;
      v.heading_index = k;
      v.wall_hits = per_heading[k].n_wall;
      v.unexplored_hits = per_heading[k].n_unexplored;
    }
  }
  v.heading = wrap_angle(2.0 * std::numbers::pi * v.heading_index / s.headings);
  v.quality = v.raw_quality / (1.0 + travel * path_len);
  return v;
}

NbvResult finish(const NavGrid& g, const Lattice& lat, std::vector<ViewCandidate>&& all,
                 std::vector<char>&& rated, const NbvSettings& s) {
  NbvResult r;
  r.lattice_step_cells = lat.step;
  r.lattice_cells = lat.cells;
  r.candidates = lat.cells.size();
  r.lattice_quality.assign(lat.cells.size(), -1.0f);
  r.lattice_heading.assign(lat.cells.size(), -1);
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (!rated[i]) {
      ++r.unreachable;
      continue;
    }
    ++r.reachable;
    r.lattice_quality[i] = static_cast<float>(all[i].quality);
    r.lattice_heading[i] = static_cast<std::int8_t>(all[i].heading_index);
    if (all[i].quality > 0) order.push_back(i);
  }
  // Best first; ties by position in the lattice (deterministic).
  const std::size_t keep = std::min(order.size(), s.max_ranked);
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(keep), order.end(),
                    [&](std::size_t a, std::size_t b) {
                      return all[a].quality != all[b].quality ? all[a].quality > all[b].quality
                                                              : a < b;
                    });
  for (std::size_t k = 0; k < keep; ++k) r.ranked.push_back(all[order[k]]);
  (void)g;
  return r;
}

}  // namespace

void NbvSettings::validate() const {
  auto bad = [](const std::string& m) { throw Error("planner", m); };
  if (!(candidate_step_m > 0 && std::isfinite(candidate_step_m)))
    bad("candidate_step_m must be > 0");
  if (headings < 1 || headings > 360) bad("headings must lie in [1, 360]");
  if (!(beam_step_deg > 0 && beam_step_deg <= 90)) bad("beam_step_deg must lie in (0, 90]");
  if (!(fov_deg > 0 && fov_deg <= 360)) bad("fov_deg must lie in (0, 360]");
  if (!multiple_of(360.0, beam_step_deg)) bad("beam_step_deg must divide 360");
  if (!multiple_of(360.0 / headings, beam_step_deg))
    bad("360 / headings must be a multiple of beam_step_deg");
  if (!multiple_of(fov_deg / 2, beam_step_deg))
    bad("fov_deg / 2 must be a multiple of beam_step_deg");
  if (!(max_range_m > 0 && std::isfinite(max_range_m))) bad("max_range_m must be > 0");
  if (distance_weight.empty()) bad("distance_weight needs at least one breakpoint");
  for (std::size_t i = 0; i < distance_weight.size(); ++i) {
    const auto& [d, w] = distance_weight[i];
    if (!std::isfinite(d) || !std::isfinite(w) || w < 0)
      bad("distance_weight: finite distances, weights >= 0");
    if (i > 0 && !(d > distance_weight[i - 1][0])) bad("distance_weight: distances must increase");
  }
  if (!(wall_weight >= 0 && unexplored_weight >= 0))
    bad("wall_weight and unexplored_weight must be >= 0");
  if (min_wall_hits < 0 || min_unexplored_hits < 0) bad("minimum hit counts must be >= 0");
  if (!(floor_travel_weight_per_m >= 0 && room_travel_weight_per_m >= 0))
    bad("travel weights must be >= 0");
  if (!std::isfinite(scan_height_m)) bad("scan_height_m must be finite");
  if (threads < 0) bad("threads must be >= 0");
}

double NbvSettings::weight_at(double d) const {
  const auto& p = distance_weight;
  if (d <= p.front()[0]) return p.front()[1];
  for (std::size_t i = 1; i < p.size(); ++i)
    if (d <= p[i][0])
      return p[i - 1][1] + (p[i][1] - p[i - 1][1]) * (d - p[i - 1][0]) / (p[i][0] - p[i - 1][0]);
  return p.back()[1];
}

std::vector<SimulatedBeam> simulate_view(const NavGrid& g, const Vec2& position, double heading,
                                         const NbvSettings& s) {
  s.validate();
  std::vector<SimulatedBeam> out;
  const auto c = g.cell_of(position);
  if (!c) return out;
  const int half = static_cast<int>(std::lround(s.fov_deg / 2 / s.beam_step_deg));
  for (int i = -half; i <= half; ++i)
    out.push_back(trace(g, *c, heading + deg2rad(i * s.beam_step_deg), s.max_range_m,
                        [&](int x, int y) { return code_of(g, x, y, s); }));
  return out;
}

NbvResult rate_views(const NavGrid& g, const PathField& paths, RegionType region,
                     const NbvSettings& s, const CandidateFilter& allow) {
  s.validate();
  const Lattice lat = lattice_of(g, s, allow);
  // What stops a beam, one byte a cell: the beams' inner loop reads nothing else.
  std::vector<std::uint8_t> code(static_cast<std::size_t>(g.width()) * g.height());
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x)
      code[g.index(x, y)] = static_cast<std::uint8_t>(code_of(g, x, y, s));
  const int M = beams_per_turn(s);
  const int hs = static_cast<int>(std::lround(360.0 / s.headings / s.beam_step_deg));
  const int half = static_cast<int>(std::lround(s.fov_deg / 2 / s.beam_step_deg));
  const int L = std::min(2 * half + 1, M);
  std::vector<ViewCandidate> all(lat.cells.size());
  std::vector<char> rated(lat.cells.size(), 0);
  const int threads = worker_threads(s.threads);
#pragma omp parallel num_threads(threads)
  {
    // One polar profile per candidate, shared by all K headings: a heading's score is a window
    // of the profile, read from prefix sums (doubled to wrap around).
    std::vector<Scores> prefix(2 * M + 1), per_heading(s.headings);
#pragma omp for schedule(dynamic, 16)
    for (std::size_t i = 0; i < lat.cells.size(); ++i) {
      const Eigen::Vector2i& cell = lat.cells[i];
      const double len = paths.distance(cell.x(), cell.y());
      if (!std::isfinite(len)) continue;
      for (int j = 0; j < 2 * M; ++j) {
        Scores sc = prefix[j];
        if (j < M) {
          const SimulatedBeam b =
              trace(g, cell, deg2rad(j * s.beam_step_deg), s.max_range_m,
                    [&](int x, int y) { return static_cast<int>(code[g.index(x, y)]); });
          add_beam(sc, b, s);
        } else {
          const Scores& a = prefix[j - M + 1];
          const Scores& z = prefix[j - M];
          sc.wall += a.wall - z.wall, sc.unexplored += a.unexplored - z.unexplored;
          sc.n_wall += a.n_wall - z.n_wall, sc.n_unexplored += a.n_unexplored - z.n_unexplored;
        }
        prefix[j + 1] = sc;
      }
      for (int k = 0; k < s.headings; ++k) {
        const int j0 = ((k * hs - half) % M + M) % M;
        const Scores& a = prefix[j0 + L];
        const Scores& z = prefix[j0];
        per_heading[k] = {a.wall - z.wall, a.unexplored - z.unexplored, a.n_wall - z.n_wall,
                          a.n_unexplored - z.n_unexplored};
      }
      all[i] = best_heading(g, cell, per_heading, len, region, s);
      rated[i] = 1;
    }
  }
  return finish(g, lat, std::move(all), std::move(rated), s);
}

NbvResult rate_views_reference(const NavGrid& g, const PathField& paths, RegionType region,
                               const NbvSettings& s, const CandidateFilter& allow) {
  s.validate();
  const Lattice lat = lattice_of(g, s, allow);
  const int M = beams_per_turn(s);
  const int hs = static_cast<int>(std::lround(360.0 / s.headings / s.beam_step_deg));
  const int half = static_cast<int>(std::lround(s.fov_deg / 2 / s.beam_step_deg));
  const int L = std::min(2 * half + 1, M);
  std::vector<ViewCandidate> all(lat.cells.size());
  std::vector<char> rated(lat.cells.size(), 0);
  for (std::size_t i = 0; i < lat.cells.size(); ++i) {
    const Eigen::Vector2i& cell = lat.cells[i];
    const double len = paths.distance(cell.x(), cell.y());
    if (!std::isfinite(len)) continue;
    std::vector<Scores> per_heading(s.headings);
    for (int k = 0; k < s.headings; ++k)
      for (int b = 0; b < L; ++b) {
        const int j = ((k * hs - half + b) % M + M) % M;  // the same beam directions as the profile
        add_beam(per_heading[k],
                 trace(g, cell, deg2rad(j * s.beam_step_deg), s.max_range_m,
                       [&](int x, int y) { return code_of(g, x, y, s); }),
                 s);
      }
    all[i] = best_heading(g, cell, per_heading, len, region, s);
    rated[i] = 1;
  }
  return finish(g, lat, std::move(all), std::move(rated), s);
}

NbvDecision decide_next_view(const NavGrid& g, const Pose2& robot, RegionType region,
                             const NbvSettings& s, const CandidateFilter& allow) {
  NbvDecision d;
  const PathField field(g, {robot.x, robot.y});
  d.cells_reached = field.cells_reached();
  d.rating = rate_views(g, field, region, s, allow);
  if (!field.start_in_grid()) {
    d.path.reason = "the robot stands outside the grid";
  } else if (!d.rating.has_view()) {
    d.path.reason = "no reachable view sees both known walls and unexplored cells (" +
                    std::to_string(d.rating.reachable) + " reachable candidates, " +
                    std::to_string(d.rating.unreachable) + " unreachable)";
  } else {
    d.path = plan_path(g, field, d.rating.ranked.front().position);
  }
  return d;
}

}  // namespace gridnbv
