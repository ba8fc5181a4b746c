#include "gridnbv/registration/localizer.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cstdio>

#include "gridnbv/core/error.hpp"

namespace gridnbv {

void LocalizerSettings::validate() const {
  icp.validate();
  auto bad = [](const std::string& k, const std::string& w) {
    throw Error("config", "registration." + k + ": " + w);
  };
  if (max_references < 1 || max_references > 20) bad("max_references", "must lie in [1, 20]");
  if (!(min_reference_overlap >= 0 && min_reference_overlap <= 1))
    bad("min_reference_overlap", "must lie in [0, 1]");
  if (!(footprint_cell_m > 0.05)) bad("footprint_cell_m", "must be > 0.05");
  if (cached_images != 0 && (cached_images < max_references + 1 || cached_images > 100000))
    bad("cached_images", "must be 0 (all) or lie in [max_references + 1, 100000]");
  if (!(odom_sigma_share > 0) || !(odom_yaw_sigma_deg_per_m > 0) || !(odom_yaw_sigma_share > 0))
    bad("odom_sigma_share", "odometry sigmas must be > 0");
  if (!(min_sigma_m > 0) || !(min_sigma_deg > 0)) bad("min_sigma_m", "must be > 0");
  if (!(rebuild_change_m > 0)) bad("rebuild_change_m", "must be > 0");
  if (!(yaw_retry_deg >= 0 && yaw_retry_deg <= 90)) bad("yaw_retry_deg", "must lie in [0, 90]");
}

ScanLocalizer::ScanLocalizer(const LocalizerSettings& s, const Iso3& T_base_sensor)
    : s_(s), T_base_sensor_(T_base_sensor) {
  s_.validate();
}

std::vector<Eigen::Vector2f> ScanLocalizer::footprint_points(const ScanFeatures& f) const {
  const Eigen::Isometry3f T = T_base_sensor_.cast<float>();
  std::vector<Eigen::Vector2f> out;
  out.reserve(f.sample().size());
  for (const auto& p : f.sample()) out.push_back((T * p).head<2>());
  return out;
}

std::vector<std::uint64_t> ScanLocalizer::footprint(const std::vector<Eigen::Vector2f>& points,
                                                    const Pose2& base) const {
  const Eigen::Rotation2Df R(static_cast<float>(base.yaw));
  const Eigen::Vector2f t(static_cast<float>(base.x), static_cast<float>(base.y));
  const float inv = static_cast<float>(1.0 / s_.footprint_cell_m);
  std::vector<std::uint64_t> cells;
  cells.reserve(points.size());
  for (const auto& p : points) {
    const Eigen::Vector2f q = R * p + t;
    const auto x = static_cast<std::int64_t>(std::floor(q.x() * inv)) + (1 << 30);
    const auto y = static_cast<std::int64_t>(std::floor(q.y() * inv)) + (1 << 30);
    cells.push_back((static_cast<std::uint64_t>(x) << 32) | static_cast<std::uint64_t>(y));
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  cells.shrink_to_fit();  // kept per image
  return cells;
}

namespace {

// (x, y, yaw) information of a 6-DoF ICP estimate, never more certain than the floors.
Eigen::Matrix3d planar_information(const IcpResult& r, double min_sigma_m, double min_sigma_rad) {
  Eigen::Matrix3d info;
  const int idx[3] = {0, 1, 5};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) info(a, b) = r.information(idx[a], idx[b]);
  Eigen::Matrix3d cov = (info + 1e-9 * Eigen::Matrix3d::Identity()).inverse();
  // The floor grows along a weakly fixed direction (a corridor with a door frame in view): there
  // the fit rests on a few surfaces, and its error is their modelling error (a jamb matched a few
  // cm off), which more points on them do not average away, not the range noise the information
  // counts. sigma = min_sigma * 0.02 / share of the strongest, at least min_sigma (at a share of
  // 0.009, 2.2 cm; the square root trusted a corridor pair 6.7 cm off to 1.5 cm).
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(info.topLeftCorner<2, 2>());
  const Eigen::Vector2d ev = es.eigenvalues().cwiseMax(0.0);
  Eigen::Matrix3d floor = Eigen::Matrix3d::Zero();
  for (int k = 0; k < 2; ++k) {
    const double share = ev(1) > 0 ? ev(k) / ev(1) : 0.0;
    const double sig = min_sigma_m * std::max(1.0, 0.02 / std::max(share, 1e-6));
    const Eigen::Vector2d u = es.eigenvectors().col(k);
    floor.topLeftCorner<2, 2>() += sig * sig * u * u.transpose();
  }
  floor(2, 2) = min_sigma_rad * min_sigma_rad;
  cov += floor;
  return cov.inverse();
}

std::string fmt_deg(double rad) {
  char b[32];
  std::snprintf(b, sizeof(b), "%+.0f deg", rad2deg(rad));
  return b;
}

Pose2 planar(const Iso3& T) {
  return {T.translation().x(), T.translation().y(), std::atan2(T.linear()(1, 0), T.linear()(0, 0))};
}

}  // namespace

// The registrations must agree with each other: the largest group within 5 cm and 1 deg of
// one another's pose for the new image is kept (with one vote, it stands alone). A reference
// whose pose rests on odometry alone (none of its registrations was accepted) may be off by its
// drift (weakly registered ones are not: their neighbours hold them relative to the map): it
// agrees within that too, and has no vote while well-registered references are there. Its edge
// then corrects it (an image whose registrations all failed, left where odometry put it, was
// refused by every later image and drew its walls a few cm off into the map for good).
VoteOutcome vote_registrations(const std::vector<RegistrationVote>& v, const Pose2& predicted,
                               bool turned_guess, double sigma_m, double sigma_rad) {
  if (!(sigma_m > 0) || !(sigma_rad > 0))
    throw Error("localizer", "the prediction's uncertainty must be > 0");
  VoteOutcome out;
  out.kept.assign(v.size(), false);
  if (v.empty()) return out;
  auto agree = [](const RegistrationVote& a, const RegistrationVote& b) {
    return std::hypot(a.world.x - b.world.x, a.world.y - b.world.y) < 0.05 + a.tol_m + b.tol_m &&
           std::abs(wrap_angle(a.world.yaw - b.world.yaw)) < deg2rad(1.0) + a.tol_rad + b.tol_rad;
  };
  const bool any_anchored =
      std::any_of(v.begin(), v.end(), [](const RegistrationVote& c) { return c.tol_m == 0.0; });
  auto counts = [&](const RegistrationVote& c) { return !any_anchored || c.tol_m == 0.0; };
  // Ties go to the group nearest the prediction (a slide by a door's spacing is the usual wrong
  // one), in heading too (on position alone a registration 6.4 deg off beat one 3.7 deg off).
  std::size_t best = 0, best_n = 0;
  double best_off = 1e18;
  for (std::size_t a = 0; a < v.size(); ++a) {
    if (!counts(v[a])) continue;
    std::size_t n = 0;
    for (const auto& b : v) n += counts(b) && agree(v[a], b);
    const double off =
        std::hypot(std::hypot(v[a].world.x - predicted.x, v[a].world.y - predicted.y) / sigma_m,
                   wrap_angle(v[a].world.yaw - predicted.yaw) / sigma_rad);
    if (n > best_n || (n == best_n && off < best_off)) best = a, best_n = n, best_off = off;
  }
  // From a turned guess ICP may settle in a wrong minimum next to it (one accepted at 2.5 cm rms
  // rotated a wing of a building): two registrations must agree on it.
  if (turned_guess && best_n < 2) {
    out.refused_all = "from a turned guess one registration alone";
    return out;
  }
  // A lone well-registered reference that a reference on odometry alone contradicts beyond that
  // one's drift: one of the two registrations is wrong, and nothing says which (a 54 cm jump from
  // a reference matched at 31 % won over the image before it).
  if (any_anchored && best_n == 1 &&
      std::any_of(v.begin(), v.end(),
                  [&](const RegistrationVote& c) { return c.tol_m > 0.0 && !agree(v[best], c); })) {
    out.refused_all = "one well-registered reference against one on odometry";
    return out;
  }
  for (std::size_t n = 0; n < v.size(); ++n) out.kept[n] = agree(v[best], v[n]);
  return out;
}

struct ScanLocalizer::Step {
  // A registration that passed its own tests and the odometry gate, before the vote.
  struct Candidate {
    int j;
    Pose2 meas;
    RegistrationVote vote;  // the new image's pose it implies, and the reference's drift
    Eigen::Matrix3d info;
    double rms;
    bool full;  // no weak direction
  };
  explicit Step(ScanFeatures&& features) : f(std::move(features)) {}
  ScanFeatures f;
  LocalizeResult out;
  int k_prev = 0, k = 0;
  Pose2 inc, predicted;
  std::vector<std::uint64_t> fp;               // the new image's footprint at the prediction
  std::vector<Eigen::Vector2f> fp_points;      // its points (the sample on the floor plane)
  std::vector<std::pair<double, int>> ranked;  // references: (overlap, image), best first
  double sig_m = 0, sig_rad = 0;               // the prediction's uncertainty
  double gate_m = 0, gate_rad = 0;
  std::vector<Candidate> cands;
  bool fixed = false;  // a registration without weak directions was accepted
};

void ScanLocalizer::release_images() {
  features_.clear();
  features_.shrink_to_fit();
  footprints_.clear();
  footprints_.shrink_to_fit();
  cached_ = 0;
  released_ = true;
}

void ScanLocalizer::keep_features(ScanFeatures&& f) {
  features_.push_back(std::make_unique<ScanFeatures>(std::move(f)));
  last_used_.push_back(++use_clock_);
  ++cached_;
  evict_beyond_cache(features_.size() - 1);
}

// The least recently used features go while more than cached_images are held (never `keep`).
void ScanLocalizer::evict_beyond_cache(std::size_t keep) {
  if (!source_ || s_.cached_images == 0) return;
  while (cached_ > static_cast<std::size_t>(s_.cached_images)) {
    std::size_t oldest = features_.size();
    for (std::size_t i = 0; i < features_.size(); ++i)
      if (features_[i] && i != keep &&
          (oldest == features_.size() || last_used_[i] < last_used_[oldest]))
        oldest = i;
    if (oldest == features_.size()) return;
    features_[oldest].reset();
    --cached_;
  }
}

const ScanFeatures& ScanLocalizer::reference(std::size_t j) {
  last_used_[j] = ++use_clock_;
  if (!features_[j]) {
    // A reference only: no sample or silhouettes needed.
    const DepthImage img = source_(j);
    features_[j] = std::make_unique<ScanFeatures>(img.cloud, s_.icp, ScanFeatures::Role::kTarget,
                                                  img.lines, img.beams);
    ++cached_, ++stats_.feature_rebuilds;
    evict_beyond_cache(j);
  }
  return *features_[j];
}

LocalizeResult ScanLocalizer::add(const PointCloud& cloud, const Pose2& odom) {
  if (released_) throw Error("registration", "images added after release_images()");
  const auto t0 = std::chrono::steady_clock::now();
  ScanFeatures f(cloud, s_.icp);
  ++stats_.images;
  if (graph_.nodes().empty()) return add_first(std::move(f), odom);
  Step st(std::move(f));
  add_odometry_node(st, odom);
  rank_references(st);
  // From the odometry guess, and when every registration failed from there, from guesses turned
  // by yaw_retry_deg steps within the gate: a long drive's heading drift (2 deg per metre) or a
  // large turn leaves the guess beyond ICP's rotational basin (about 20 deg), and an image left on
  // odometry draws its walls that far off into the map.
  try_references(st, 0.0);
  const double step = deg2rad(s_.yaw_retry_deg);
  bool retried = false;
  for (int k = 1; st.cands.empty() && st.ranked.size() >= 2 && step > 0 && k * step <= st.gate_rad;
       ++k)
    for (double sign : {1.0, -1.0})
      if (st.cands.empty()) try_references(st, sign * k * step), retried = true;
  vote_and_add_edges(st, retried);
  optimize(st, t0);
  footprints_.push_back({st.fp, st.predicted, std::move(st.fp_points)});
  drift_m_.push_back(st.fixed ? 0.0 : st.sig_m);
  st.out.drift_m = drift_m_.back();
  unregistered_.push_back(st.out.registrations == 0);
  drift_rad_.push_back(
      st.fixed ? 0.0 : (st.out.registrations > 0 ? deg2rad(s_.min_sigma_deg) : st.sig_rad));
  keep_features(std::move(st.f));
  odometry_.push_back(odom);
  return st.out;
}

LocalizeResult ScanLocalizer::add_first(ScanFeatures&& f, const Pose2& odom) {
  graph_.add_node(odom);
  auto xy = footprint_points(f);
  footprints_.push_back({footprint(xy, odom), odom, std::move(xy)});
  drift_m_.push_back(0.0);
  drift_rad_.push_back(0.0);
  unregistered_.push_back(false);  // the map frame
  keep_features(std::move(f));
  odometry_.push_back(odom);
  LocalizeResult out;
  out.pose = odom;
  return out;
}

// The odometry increment from the last image, applied to its corrected pose: the new node, its
// odometry edge, and the gate. The odometry increment's uncertainty gates the registrations (3
// sigma and a margin): ICP caught in a wrong minimum (a room turned by a wall's angle) lands far
// outside it. The gate grows with the odometry driven since the last image a well-constrained
// registration fixed (a corridor's images fix only part of the pose).
void ScanLocalizer::add_odometry_node(Step& st, const Pose2& odom) {
  st.k_prev = static_cast<int>(graph_.nodes().size()) - 1;
  st.inc = relative_pose(odometry_.back(), odom);
  st.predicted = compose(graph_.node(st.k_prev), st.inc);
  st.k = graph_.add_node(st.predicted);
  const double d = std::hypot(st.inc.x, st.inc.y);
  const double sxy = std::max(s_.min_sigma_m, s_.odom_sigma_share * d);
  const double syaw =
      std::max(deg2rad(s_.min_sigma_deg), deg2rad(s_.odom_yaw_sigma_deg_per_m) * d +
                                              s_.odom_yaw_sigma_share * std::abs(st.inc.yaw));
  graph_.add_edge(
      {st.k_prev, st.k, st.inc,
       Eigen::Vector3d(1 / (sxy * sxy), 1 / (sxy * sxy), 1 / (syaw * syaw)).asDiagonal(), false});
  st.sig_m = drift_m_.back() + s_.odom_sigma_share * d;
  st.sig_rad = drift_rad_.back() + deg2rad(s_.odom_yaw_sigma_deg_per_m) * d +
               s_.odom_yaw_sigma_share * std::abs(st.inc.yaw);
  st.gate_m = 3.0 * st.sig_m + 0.15;
  st.gate_rad = 3.0 * st.sig_rad + deg2rad(2.0);
}

// References: the earlier images sharing most of the new one's footprint (overlap on the grid).
void ScanLocalizer::rank_references(Step& st) {
  st.fp_points = footprint_points(st.f);
  st.fp = footprint(st.fp_points, st.predicted);
  const double reach = 2.0 * s_.max_image_reach_m;
  for (int j = 0; j < st.k; ++j) {
    const Pose2 pj = graph_.node(j);
    if (std::hypot(pj.x - st.predicted.x, pj.y - st.predicted.y) > reach) continue;
    // Footprints are cached, and refreshed when the graph has moved their image.
    auto& c = footprints_[static_cast<std::size_t>(j)];
    if (std::hypot(pj.x - c.at.x, pj.y - c.at.y) > 0.5 * s_.footprint_cell_m ||
        std::abs(wrap_angle(pj.yaw - c.at.yaw)) > 0.02)
      c.cells = footprint(c.points, pj), c.at = pj;
    std::vector<std::uint64_t> both;
    std::set_intersection(st.fp.begin(), st.fp.end(), c.cells.begin(), c.cells.end(),
                          std::back_inserter(both));
    const double share =
        st.fp.empty() ? 0.0 : static_cast<double>(both.size()) / static_cast<double>(st.fp.size());
    if (share >= s_.min_reference_overlap) st.ranked.emplace_back(share, j);
  }
  std::sort(st.ranked.begin(), st.ranked.end(), [](const auto& a, const auto& b) {
    return a.first > b.first || (a.first == b.first && a.second > b.second);
  });
  if (st.ranked.empty()) ++stats_.no_reference;
}

void ScanLocalizer::refuse(LocalizeResult& out, const std::string& why, const std::string& note) {
  ++out.failed, ++stats_.failed;
  out.failure = why;
  out.detail += note;
}

namespace {

// One line of LocalizeResult::detail: a registration tried and its outcome.
std::string registration_line(bool first, int j, double overlap, double yaw_offset,
                              const IcpResult& r, const Iso3& T_guess) {
  const Iso3 corr = T_guess.inverse() * r.T_target_source;
  char line[384];  // the longest detail, a turned guess and a failure, is about 230
  std::snprintf(line, sizeof(line),
                "%simage %d (overlap %.0f%%%s): %s, %d it, rms %.4f m, match %.0f%%, "
                "constraint %.3f (%d weak), correction %.3f m %.2f deg",
                first ? "" : "; ", j + 1, 100 * overlap,
                yaw_offset == 0.0 ? "" : (", guess turned " + fmt_deg(yaw_offset)).c_str(),
                r.accepted ? "accepted" : r.failure.c_str(), r.iterations, r.rms_m, 100 * r.overlap,
                r.constraint, r.weak_directions, corr.translation().norm(),
                rad2deg(Eigen::AngleAxisd(corr.linear()).angle()));
  return line;
}

}  // namespace

// The new image against its best references, from the prediction turned by `yaw_offset`: the
// registrations that pass their tests and the gate become candidates.
void ScanLocalizer::try_references(Step& st, double yaw_offset) {
  const Pose2& p = st.predicted;
  const Iso3 T_w_s_pred = to_iso3({p.x, p.y, p.yaw + yaw_offset}) * T_base_sensor_;
  for (std::size_t n = 0; n < st.ranked.size() && n < static_cast<std::size_t>(s_.max_references);
       ++n) {
    const int j = st.ranked[n].second;
    const Iso3 T_w_r = to_iso3(graph_.node(j)) * T_base_sensor_;
    const Iso3 T_guess = T_w_r.inverse() * T_w_s_pred;
    const IcpResult r =
        register_scans(st.f, reference(static_cast<std::size_t>(j)), T_guess, s_.icp);
    st.out.detail +=
        registration_line(st.out.detail.empty(), j, st.ranked[n].first, yaw_offset, r, T_guess);
    if (!r.accepted) {
      refuse(st.out, r.failure, "");
      continue;
    }
    // From a turned guess only a registration fixing the whole pose counts: a corridor's view
    // through a door slid into a wrong heading from there and drove the robot into a wall.
    if (yaw_offset != 0.0 && r.weak_directions > 0) {
      refuse(st.out, "weak after a turned guess", " (weak from a turned guess: refused)");
      continue;
    }
    // The base-to-base motion the registration measured.
    const Pose2 meas = planar(T_base_sensor_ * r.T_target_source * T_base_sensor_.inverse());
    const Pose2 world = compose(graph_.node(j), meas);
    if (std::hypot(world.x - p.x, world.y - p.y) > st.gate_m ||
        std::abs(wrap_angle(world.yaw - p.yaw)) > st.gate_rad) {
      refuse(st.out, "outside the odometry gate", " (outside the odometry gate: refused)");
      continue;
    }
    const auto ju = static_cast<std::size_t>(j);
    const double loose = unregistered_[ju] ? 3.0 : 0.0;  // see vote_registrations
    st.cands.push_back({j,
                        meas,
                        {world, loose * drift_m_[ju], loose * drift_rad_[ju]},
                        planar_information(r, s_.min_sigma_m, deg2rad(s_.min_sigma_deg)),
                        r.rms_m,
                        r.weak_directions == 0});
  }
}

// The candidates' vote (vote_registrations): the winners become loop edges, the rest are refused.
void ScanLocalizer::vote_and_add_edges(Step& st, bool retried) {
  std::vector<RegistrationVote> votes;
  for (const auto& c : st.cands) votes.push_back(c.vote);
  const VoteOutcome vote =
      vote_registrations(votes, st.predicted, retried, std::max(s_.min_sigma_m, st.sig_m),
                         std::max(deg2rad(s_.min_sigma_deg), st.sig_rad));
  LocalizeResult& out = st.out;
  if (!vote.refused_all.empty()) out.detail += "; " + vote.refused_all + ": refused";
  for (std::size_t n = 0; n < st.cands.size(); ++n) {
    const Step::Candidate& c = st.cands[n];
    if (!vote.kept[n]) {
      if (!vote.refused_all.empty())
        refuse(out, vote.refused_all, "");
      else
        refuse(out, "disagrees with the other registrations",
               "; image " + std::to_string(c.j + 1) + " disagrees with the others: refused");
      continue;
    }
    graph_.add_edge({c.j, st.k, c.meas, c.info, true});
    unregistered_[static_cast<std::size_t>(c.j)] = false;  // this edge ties it to the map now
    st.fixed = st.fixed || c.full;
    ++out.registrations, ++stats_.accepted;
    stats_.rms_sum_m += c.rms;
    if (c.j != st.k_prev) ++stats_.loop_edges;
  }
}

// The graph optimised when a registration was accepted; how far earlier images moved.
void ScanLocalizer::optimize(Step& st, std::chrono::steady_clock::time_point t0) {
  using clock = std::chrono::steady_clock;
  LocalizeResult& out = st.out;
  const auto t1 = clock::now();
  const std::vector<Pose2> before = graph_.nodes();
  if (out.registrations > 0) {
    graph_.optimize(s_.graph);
    ++stats_.optimizations;
  }
  const auto t2 = clock::now();
  for (int j = 0; j < st.k; ++j)
    out.max_change_m = std::max(
        out.max_change_m, std::hypot(graph_.node(j).x - before[static_cast<std::size_t>(j)].x,
                                     graph_.node(j).y - before[static_cast<std::size_t>(j)].y));
  out.rebuild = out.max_change_m > s_.rebuild_change_m;
  out.pose = graph_.node(st.k);
  out.icp_s = std::chrono::duration<double>(t1 - t0).count();
  out.graph_s = std::chrono::duration<double>(t2 - t1).count();
  stats_.icp_s += out.icp_s;
  stats_.graph_s += out.graph_s;
}

}  // namespace gridnbv
