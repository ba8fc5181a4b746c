#pragma once
#include <optional>
#include <string>
#include <vector>

#include "gridnbv/core/point_cloud.hpp"
#include "gridnbv/eval/eval_settings.hpp"
#include "gridnbv/eval/surface_distance.hpp"
#include "gridnbv/world/world.hpp"

namespace gridnbv {

// Sec. V-A merges the registered images "to one reduced set with equal point resolution" (the
// paper by marching intersections). Here by volumetric resampling: the returns are binned into
// cubes of merge_resolution_m and each occupied cube gives the centroid of its points. Points are
// ordered by cube, so the result does not depend on the order of the images (up to rounding).
PointCloud merge_model(const CloudVisitor& clouds, double resolution_m);
inline PointCloud merge_model(const std::vector<PointCloud>& clouds, double resolution_m) {
  return merge_model(visit_each(clouds), resolution_m);
}

struct ErrorStats {
  std::size_t points = 0;
  double mean_m = 0.0;    // mu of Sec. V-A
  double rms_m = 0.0;     // delta of Sec. V-A
  double std_m = 0.0;     // sigma = sqrt(delta^2 - mu^2) (the paper prints delta^2 - mu)
  double median_m = 0.0;  // of the signed distances
  double p95_m = 0.0;     // 95th percentile of |distance|
  double max_abs_m = 0.0;
  double within_share = 0.0;  // |distance| <= within_m
};
ErrorStats error_stats(const std::vector<float>& signed_m, double within_m);

struct RegionError {
  std::string name;                // a ground-truth room, or "outside rooms"
  std::optional<RegionType> type;  // none outside rooms
  ErrorStats stats;
};

struct ModelErrorResult {
  ErrorStats all;
  std::vector<RegionError> regions;  // where the world has rooms; by the points' x, y
  std::vector<float> distances;      // per model point, signed
};

// Signed distances of every point of `model` (world frame) to the world's surface and their
// statistics. Throws Error(name, ...) for an empty model, a non-finite point, or one that does not
// lie in the world's frame and units (most points outside the world's bounds).
ModelErrorResult evaluate_model(const PointCloud& model, const World& world,
                                const SurfaceDistance& surface, const EvalSettings& s,
                                const std::string& name = "model");

// Table I (Sec. V-A): the same model's error, shifted by each offset along `axis` (0: x, 1: y,
// 2: z).
std::vector<ErrorStats> shifted_errors(const PointCloud& model, const SurfaceDistance& surface,
                                       const std::vector<double>& offsets_m, int axis,
                                       const EvalSettings& s);

}  // namespace gridnbv
