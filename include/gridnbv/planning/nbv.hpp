#pragma once
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "gridnbv/grid/regions.hpp"
#include "gridnbv/planning/path.hpp"

namespace gridnbv {

// The rating of view poses on the grid (Sec. III-A, Fig. 2, Fig. 3). From every reachable,
// drivable cell of a candidate lattice and for K headings, a horizontal scan is simulated: beams
// over the field of view are followed through the grid until they reach an isWall or a
// !isExplored cell (or max range). With at least min_wall_hits and min_unexplored_hits, the
// quality is wall_weight * sum(w(d) over wall hits) + unexplored_weight * sum(w(d) over
// unexplored hits), w the piecewise-linear weight of Fig. 2; on a floor it is divided by
// (1 + floor_travel_weight_per_m * path length) against oscillations.
struct NbvSettings {
  double candidate_step_m =
      0.25;                    // lattice of candidate positions (global, stable as the grid grows)
  int headings = 8;            // K headings, 360/K apart
  double fov_deg = 180.0;      // horizontal field of view of the simulated scan
  double beam_step_deg = 1.5;  // angular step; 360/K must be a multiple of it
  double max_range_m = 8.0;
  // Fig. 2: (distance m, weight) breakpoints, linear between, constant beyond the ends.
  std::vector<std::array<double, 2>> distance_weight = {
      {0.0, 0.0}, {1.0, 1.0}, {3.5, 1.0}, {8.0, 0.2}};
  double wall_weight = 0.5;        // the wish for overlap with known walls (registration)
  double unexplored_weight = 1.0;  // the wish for new area
  int min_wall_hits = 20;          // fewer: the view cannot be registered
  int min_unexplored_hits = 10;    // fewer: the view brings nothing new
  // Beyond the paper: a low obstacle reaching the scan plane (max >= scan height) stops a beam as
  // a known surface, as it would stop the real laser.
  bool obstacles_stop_beams = true;
  double scan_height_m = 0.8;              // height of the horizontal scan plane above the floor
  double floor_travel_weight_per_m = 0.1;  // Sec. III-A: travel is weighed on a floor
  double room_travel_weight_per_m = 0.05;  // beyond the paper, a little in rooms too (less zig-zag)
  std::size_t max_ranked = 50;             // views kept in the ranked list
  int threads = 0;                         // 0: all hardware threads

  void validate() const;  // throws Error("planner", ...)
  double weight_at(double d) const;
};

struct ViewCandidate {
  Eigen::Vector2i cell = Eigen::Vector2i::Zero();
  Vec2 position = Vec2::Zero();
  double heading = 0.0;  // radians
  int heading_index = 0;
  double quality = 0.0;
  double raw_quality = 0.0;  // before the travel weighting
  double path_length_m = 0.0;
  int wall_hits = 0;
  int unexplored_hits = 0;
};

// The simulated beams of one view, for pictures and explanation.
struct SimulatedBeam {
  double angle = 0.0;
  double range_m = 0.0;
  enum Kind : std::uint8_t { kNone, kWall, kUnexplored } kind = kNone;
};

struct NbvResult {
  std::vector<ViewCandidate> ranked;  // best first, quality > 0 only
  // Quality layer: per lattice candidate, the best quality over the headings (-1: not a
  // candidate or unreachable) and that heading.
  int lattice_step_cells = 5;
  std::vector<Eigen::Vector2i> lattice_cells;
  std::vector<float> lattice_quality;
  std::vector<std::int8_t> lattice_heading;
  std::size_t candidates = 0;   // drivable lattice cells
  std::size_t reachable = 0;    // ... of them reachable
  std::size_t unreachable = 0;  // drivable but cut off: reported, not rated
  bool has_view() const { return !ranked.empty(); }
};

// Restricts the candidates (e.g. to the region the robot is in); empty: all.
using CandidateFilter = std::function<bool(const Eigen::Vector2i&)>;

// Rates every candidate (fast path: one polar ray profile per candidate, shared by all K headings
// through prefix sums, over a one-byte-per-cell copy of what stops a beam, candidates in parallel).
NbvResult rate_views(const NavGrid& grid, const PathField& paths, RegionType region,
                     const NbvSettings& s = {}, const CandidateFilter& allow = {});
// The plain reference: every heading's beams traced on their own through the grid's own
// accessors, one thread. Same ranking; for tests.
NbvResult rate_views_reference(const NavGrid& grid, const PathField& paths, RegionType region,
                               const NbvSettings& s = {}, const CandidateFilter& allow = {});
// The beams of one view, as rate_views traces them.
std::vector<SimulatedBeam> simulate_view(const NavGrid& grid, const Vec2& position, double heading,
                                         const NbvSettings& s = {});

// One full decision (Sec. III): reachability from the robot, the rating, and the path to the best
// view in straight segments. `path.reachable` is false (with the reason) when there is no view.
struct NbvDecision {
  NbvResult rating;
  PathResult path;
  std::size_t cells_reached = 0;
};
NbvDecision decide_next_view(const NavGrid& grid, const Pose2& robot, RegionType region,
                             const NbvSettings& s = {}, const CandidateFilter& allow = {});

}  // namespace gridnbv
