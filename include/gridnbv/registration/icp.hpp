#pragma once
#include <memory>
#include <string>
#include <vector>

#include "gridnbv/core/enum_names.hpp"
#include "gridnbv/core/point_cloud.hpp"

namespace gridnbv {

// The transform step: linearised point-to-plane least squares, or the paper's SVD of point pairs.
enum class IcpMethod { kPointToPlane, kPointToPoint };
// Correspondences after the silhouette iterations (IcpSettings::association).
enum class IcpAssociation { kNearest, kProjective, kRefineProjective };

inline std::span<const EnumName<IcpMethod>> names_of(IcpMethod) {
  static constexpr EnumName<IcpMethod> kNames[] = {{IcpMethod::kPointToPlane, "point_to_plane"},
                                                   {IcpMethod::kPointToPoint, "point_to_point"}};
  return kNames;
}
inline std::span<const EnumName<IcpAssociation>> names_of(IcpAssociation) {
  static constexpr EnumName<IcpAssociation> kNames[] = {
      {IcpAssociation::kNearest, "nearest"},
      {IcpAssociation::kProjective, "projective"},
      {IcpAssociation::kRefineProjective, "refine_projective"}};
  return kNames;
}
inline const char* to_string(IcpMethod m) { return enum_name(m); }
inline const char* to_string(IcpAssociation a) { return enum_name(a); }

// ICP for RoSi depth images (Sec. I, docs/registration.md): the dense centre thinned to constant
// resolution, only the silhouettes in the first iterations, more detail later, outliers rejected
// by a shrinking distance threshold; correspondences from a k-d tree (nanoflann), the transform by
// SVD (point_to_point) or by linearised point-to-plane least squares (point_to_plane, the default).
struct IcpSettings {
  IcpMethod method = IcpMethod::kPointToPlane;
  // Correspondences after the silhouette iterations: nearest searches the k-d tree; projective
  // (beyond the paper) looks a source point up in the target depth image's own line/beam grid,
  // O(1); refine_projective (the default): the k-d tree while the threshold shrinks and until
  // an update at min_correspondence_m is small (forgiving of the guess), projective from there,
  // where the pose is close and most searches are (a pixel lookup also refuses points hidden from
  // the target's sensor). Projective lookups need a target with image structure (its line/beam
  // geometry is recovered from the image and checked); recorded clouds without it, and the
  // silhouettes, always use the k-d tree.
  IcpAssociation association = IcpAssociation::kRefineProjective;
  double target_resolution_m = 0.1;   // the target (reference) image thinned to this (centroids)
  double source_resolution_m = 0.15;  // the source image's sample thinned to this
  double silhouette_jump_m = 0.3;     // a range jump to a neighbour beyond this (+ 5% of the
                                      // range) makes the nearer point a silhouette
  int silhouette_iterations = 6;      // first iterations: silhouettes only
  // Every n-th sample point until an update at min_correspondence_m is small (the coarse phase,
  // where refine_projective searches the k-d tree), then the whole sample: the coarse phase
  // finds the basin, the fine one the accuracy, and the final figures come from the whole sample.
  // 1: the whole sample throughout.
  int coarse_sample_stride = 4;
  int max_iterations = 40;
  double max_correspondence_m = 1.0;  // first iteration's threshold; it shrinks each iteration
  double min_correspondence_m = 0.1;  // ... down to this
  double shrink = 0.7;
  double normal_radius_m = 0.5;  // neighbours a normal is fitted to
  // A window is a plane (has a normal) when its smallest covariance eigenvalue is at most this
  // share of the middle one. Strict, because a window across a door jamb's corner passes a looser
  // test with a normal tilted between the two faces, and biases the one fix a corridor image has
  // along the corridor.
  double normal_planarity = 0.05;
  // An update smaller than both ends the iterations (looser limits cost the missions' accuracy).
  double converged_translation_m = 1e-4;
  double converged_rotation_deg = 5e-3;
  // Acceptance: a result failing any of these is reported, never silently accepted.
  int min_inliers = 100;
  double min_overlap = 0.25;  // share of the source sample with a match (IcpResult::overlap)
  double max_rms_m = 0.05;
  double max_correction_m = 1.5;  // further from the initial guess: diverged
  double max_correction_deg = 30.0;
  // A translation direction whose information is below this share of the strongest (along a
  // corridor) keeps the initial guess; the result reports it (weak_directions) and its
  // information carries nothing there, so a pose graph takes that direction from odometry.
  double weak_constraint = 0.008;
  // Both images see a surface from its front: a correspondence onto a target plane whose back
  // faces the source's sensor (the view more than asin(margin) behind the plane) is the other face
  // of a thin wall and is refused. Without the test a room seen through two doors pulled two
  // images one wall's thickness (15 cm) apart, confidently. It applies once the correspondence
  // threshold is down to back_face_below_m: before that, a guess some degrees off turns grazing
  // views behind their planes (a 20 deg start failed to converge when applied throughout).
  double back_face_margin = 0.1;
  double back_face_below_m = 0.5;
  void validate() const;  // throws Error("registration", ...)
};

// A depth image prepared for registration, in its own (sensor) frame. Build once per image: it
// serves as target (points, normals, k-d tree) and as source (sample, silhouettes).
class ScanFeatures {
 public:
  enum class Role { kBoth, kSource, kTarget };  // a source needs no normals and no k-d tree
  // `lines` and `beams`: the image's size when the cloud holds its returns only (its last lines
  // or beams may have none); 0: taken from the cloud.
  ScanFeatures(const PointCloud& cloud, const IcpSettings& s, Role role = Role::kBoth,
               int lines = 0, int beams = 0);
  ~ScanFeatures();
  ScanFeatures(ScanFeatures&&) noexcept;
  ScanFeatures& operator=(ScanFeatures&&) noexcept;

  const std::vector<Vec3f>& points() const { return points_; }    // thinned to target resolution
  const std::vector<Vec3f>& normals() const { return normals_; }  // unit, or zero (no plane fits)
  const std::vector<Vec3f>& sample() const { return sample_; }    // thinned to source resolution
  const std::vector<Vec3f>& silhouettes() const { return silhouettes_; }
  bool has_structure() const { return structured_; }
  bool is_target() const {
    return role_ != Role::kSource;
  }  // line/beam/range known: silhouettes found
  bool projective() const {
    return proj_.valid;
  }  // a target whose line/beam geometry was recovered
  // The nearest target point to q: index, or -1 if none within max_dist_m. A `hint` (a target
  // point near q, such as q's match in the previous iteration) bounds the search by its distance:
  // the same answer, found faster.
  int nearest(const Vec3f& q, float max_dist_m, float* dist2 = nullptr, int hint = -1) const;
  // The target point of the depth image pixel q (target frame) falls on, if within max_dist_m:
  // index, or -1. Needs projective().
  int projected(const Vec3f& q, float max_dist_m, float* dist2 = nullptr) const;

 private:
  struct Tree;
  std::vector<Vec3f> points_, normals_, sample_, silhouettes_;
  bool structured_ = false;
  Role role_ = Role::kBoth;
  std::unique_ptr<Tree> tree_;
  // A RoSi image's geometry (Sec. I): line l is the scan plane turned by phi0 + l * phi_step about
  // the optical axis, beam b at alpha0 + b * alpha_step in it; each pixel's thinned point.
  struct Projection {
    bool valid = false;
    int lines = 0, beams = 0;
    float phi0 = 0, phi_step = 0, alpha0 = 0, alpha_step = 0;
  } proj_;
  // Per pixel its thinned point, 0xFFFF: none (130 KB for a 64,800-beam image); with more than
  // 65,534 points pixel_point32_ instead (-1: none).
  std::vector<std::uint16_t> pixel_point_;
  std::vector<std::int32_t> pixel_point32_;
  int point_at_pixel(std::size_t px) const {
    if (!pixel_point32_.empty()) return pixel_point32_[px];
    const std::uint16_t k = pixel_point_[px];
    return k == 0xFFFF ? -1 : k;
  }
  void recover_projection(const PointCloud& cloud, int lines, int beams,
                          const std::vector<std::uint32_t>& raw_of,
                          const std::vector<std::uint32_t>& cube_of);
  int pixel_of(const Vec3f& q) const;  // line * beams + beam, or -1 outside the image
  void image_normals(const PointCloud& cloud, int lines, int beams,
                     const std::vector<std::size_t>& kept, const std::vector<std::uint32_t>& raw_of,
                     float r2, float inv_planarity);
  void cloud_normals(float r2, float inv_planarity);
};

// Silhouettes of a depth image (indices into `cloud`): returns whose range differs from a
// neighbour in the image (beam +-1 in its line, the same beam in lines +-1) by more than the jump,
// or whose neighbour is a no-return, and which are the nearer of the two (the occluding contour;
// the far side of a jump is a shadow's edge and moves with the viewpoint). Needs line, beam, range.
std::vector<std::size_t> find_silhouettes(const PointCloud& cloud, double jump_m);

// Constant point resolution (Sec. I): one point per occupied cube of `resolution_m`, the first of
// the input in it (indices, in input order); `centroids`, if given, receives each cube's centroid,
// `cube_of` each input point's cube (an index into the result).
std::vector<std::size_t> thin_to_resolution(const std::vector<Vec3f>& points, double resolution_m,
                                            std::vector<Vec3f>* centroids = nullptr,
                                            std::vector<std::uint32_t>* cube_of = nullptr);

struct IcpResult {
  Iso3 T_target_source = Iso3::Identity();
  bool converged = false;  // the updates became small before max_iterations
  bool accepted = false;   // converged and every acceptance test passed
  std::string failure;     // why not accepted ("" when accepted)
  int iterations = 0;
  std::size_t inliers = 0;
  double overlap =
      0.0;             // share of the source sample with a target point within min_correspondence_m
  double rms_m = 0.0;  // of the inlier residuals (point-to-plane: along the normals)
  double constraint = 0.0;  // weakest / strongest eigenvalue of the translation information
  int weak_directions =
      0;  // translation directions below weak_constraint, kept at the initial guess
  // Information of the estimate (inverse covariance) in the order tx ty tz rx ry rz, for a pose
  // graph: the point-to-plane normal equations over the residual variance.
  Eigen::Matrix<double, 6, 6> information = Eigen::Matrix<double, 6, 6>::Zero();
};

IcpResult register_scans(const ScanFeatures& source, const ScanFeatures& target,
                         const Iso3& T_target_source_init, const IcpSettings& s);

}  // namespace gridnbv
