#pragma once
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "gridnbv/core/depth_image.hpp"
#include "gridnbv/registration/icp.hpp"
#include "gridnbv/registration/pose_graph.hpp"

namespace gridnbv {

// Registration as a pose source (Sec. I, Sec. IV; docs/registration.md): every new depth image is
// registered by ICP against the earlier images it overlaps most on the grid (the ring's previous
// image, the ring's first one when the ring closes, any earlier image of a place seen again), and
// all images' base poses are kept in one pose graph with odometry edges, optimised with Ceres.
struct LocalizerSettings {
  IcpSettings icp;
  int max_references = 3;              // registrations per new image
  double min_reference_overlap = 0.2;  // share of the new image's footprint a reference must share
  double footprint_cell_m = 0.5;       // the grid an image's footprint (overlap) is counted on
  // With an image source (ScanLocalizer::set_image_source) and > 0, at most this many images
  // keep their registration features; the least recently used are rebuilt from the source when
  // needed (0: every image keeps them, about 0.85 MB each).
  int cached_images = 64;
  double max_image_reach_m = 8.0;  // images further apart than twice this share nothing
  double odom_sigma_share = 0.05;  // the robot's odometry model (edges, gate; a Config's follows
                                   // the simulated robot's, follow_odometry): per metre driven ...
  double odom_yaw_sigma_deg_per_m = 2.0;
  double odom_yaw_sigma_share = 0.05;  // ... and per radian turned
  double min_sigma_m = 0.01;           // registration edges are never trusted beyond these
  double min_sigma_deg = 0.1;
  double rebuild_change_m = 0.02;  // a graph update moving a past image more: rebuild the map
  double yaw_retry_deg = 10.0;     // every registration failed: retry from guesses turned by
                                   // multiples of this, within the odometry gate; two
                                   // registrations must agree on the result; 0: never
  PoseGraphSettings graph;
  void validate() const;  // throws Error("registration", ...)
};

struct LocalizeResult {
  Pose2 pose;             // the new image's base pose, after the graph update
  int registrations = 0;  // accepted
  int failed = 0;
  std::string failure;        // the last failed registration's reason
  bool rebuild = false;       // earlier poses moved by more than rebuild_change_m
  double drift_m = 0.0;       // odometry sigma in the new pose since a registration last
                              // fixed a whole position (0: this one's did)
  double max_change_m = 0.0;  // largest move of an earlier pose in this update
  double icp_s = 0.0, graph_s = 0.0;
  std::string detail;  // one line per registration tried: reference, outcome, figures
};

struct LocalizerStats {
  int images = 0, accepted = 0, failed = 0, no_reference = 0, optimizations = 0, loop_edges = 0;
  double rms_sum_m = 0.0;  // over accepted registrations
  double icp_s = 0.0, graph_s = 0.0;
  int feature_rebuilds = 0;  // reference features rebuilt from the image source
};

// The agreement vote among a new image's accepted registrations (ScanLocalizer::add). Each
// registration implies a pose of the new image; one against a reference whose own pose rests on
// odometry alone carries that reference's drift as a tolerance (3 sigma), one against a
// well-registered reference none.
struct RegistrationVote {
  Pose2 world;                        // the new image's pose this registration implies
  double tol_m = 0.0, tol_rad = 0.0;  // 0: a well-registered reference
};
struct VoteOutcome {
  std::vector<bool> kept;   // per vote: in the winning group
  std::string refused_all;  // why every vote was refused (then `kept` is all false), or empty
};
// The largest group within 5 cm and 1 deg (plus both tolerances) of one another is kept; votes
// with a tolerance count only while no well-registered one is there; ties go to the group
// nearest `predicted`, position and heading each in units of the prediction's uncertainty
// (`sigma_m`, `sigma_rad`). Every vote is refused when the winner came from a turned guess
// (`turned_guess`) with fewer than two votes, or is a lone well-registered one that a
// registration against an odometry-only reference contradicts beyond that reference's drift.
VoteOutcome vote_registrations(const std::vector<RegistrationVote>& votes, const Pose2& predicted,
                               bool turned_guess, double sigma_m, double sigma_rad);

class ScanLocalizer {
 public:
  ScanLocalizer(const LocalizerSettings& s, const Iso3& T_base_sensor);
  // A new depth image (its points in the sensor frame) taken where odometry says `odometry`.
  LocalizeResult add(const PointCloud& sensor_cloud, const Pose2& odometry);
  // The caller moved its odometry frame so that odometry now reads `p` where it read the last
  // image's pose (Robot::set_pose_estimate): later increments are taken from there.
  void odometry_reset(const Pose2& p) {
    if (!odometry_.empty()) odometry_.back() = p;
  }
  const std::vector<Pose2>& poses() const { return graph_.nodes(); }
  const PoseGraph& graph() const { return graph_; }
  const LocalizerStats& stats() const { return stats_; }
  // Frees every image's features (the mission is over; poses, graph and stats stay). add() is
  // refused afterwards.
  void release_images();
  // Where images whose features were dropped come back from: image i's returns in its sensor
  // frame, with line, beam and range where it has them (MapModel::sensor_image). With a source
  // only cached_images images keep their features; without, every image does.
  void set_image_source(std::function<DepthImage(std::size_t)> source) {
    source_ = std::move(source);
  }

 private:
  struct Step;  // a new image on its way into the graph (localizer.cpp)
  // An image's footprint points: its sample on the floor plane (base frame), kept while its
  // features may go. (Thinned further, the references chosen change, and with them missions.)
  std::vector<Eigen::Vector2f> footprint_points(const ScanFeatures& f) const;
  std::vector<std::uint64_t> footprint(const std::vector<Eigen::Vector2f>& points,
                                       const Pose2& base) const;
  // Image j's features as a reference: cached, or rebuilt from the source.
  const ScanFeatures& reference(std::size_t j);
  void keep_features(ScanFeatures&& f);
  void evict_beyond_cache(std::size_t keep);
  LocalizeResult add_first(ScanFeatures&& f, const Pose2& odometry);
  void add_odometry_node(Step& st, const Pose2& odometry);
  void rank_references(Step& st);
  void try_references(Step& st, double yaw_offset);
  void vote_and_add_edges(Step& st, bool retried);
  void refuse(LocalizeResult& out, const std::string& why, const std::string& note);
  void optimize(Step& st, std::chrono::steady_clock::time_point t0);
  LocalizerSettings s_;
  Iso3 T_base_sensor_;
  PoseGraph graph_;
  std::vector<std::unique_ptr<ScanFeatures>> features_;  // per image; null: dropped
  std::vector<std::uint64_t> last_used_;                 // per image: when it last served
  std::uint64_t use_clock_ = 0;
  std::size_t cached_ = 0;
  std::function<DepthImage(std::size_t)> source_;
  std::vector<Pose2> odometry_;
  struct Footprint {
    std::vector<std::uint64_t> cells;
    Pose2 at;
    std::vector<Eigen::Vector2f> points;
  };
  std::vector<Footprint> footprints_;
  // Per image: odometry sigma accumulated since a registration last fixed the whole pose.
  std::vector<double> drift_m_, drift_rad_;
  // Per image: no registration of it was accepted (its pose is odometry's) until a later one's was.
  std::vector<bool> unregistered_;
  LocalizerStats stats_;
  bool released_ = false;
};

}  // namespace gridnbv
