#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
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
// The same model handed over a slab of x at a time (each at most a few million points, ordered by
// cube), so that a model of any size is evaluated without being held whole.
void merge_model_slabs(const CloudVisitor& clouds, double resolution_m,
                       const std::function<void(const PointCloud&)>& slab);
// ... with, per merged point, the first cloud of the visit (0, 1, ...) that has a point in its
// cube (the image that first saw it).
using MergedSlabFn =
    std::function<void(const PointCloud& slab, std::span<const std::uint32_t> first_cloud)>;
void merge_model_slabs(const CloudVisitor& clouds, double resolution_m, const MergedSlabFn& slab);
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

// ErrorStats of distances added one at a time: exact up to kExactValues values; beyond, the
// median and p95 come from a histogram of 0.05 mm bins over +-2 m (values beyond kept exactly),
// within 0.05 mm of the exact ones, in 320 KB whatever the model's size. (One per room of the
// world: the exact values stay few, 256 KB, so that a building's rooms do not add up.)
class ErrorAccumulator {
 public:
  static constexpr std::size_t kExactValues = std::size_t{1} << 16;
  explicit ErrorAccumulator(double within_m) : within_m_(within_m) {}
  void add(float signed_m);
  std::size_t size() const { return n_; }
  ErrorStats stats() const;

 private:
  void to_histogram();
  void bin(float v);
  double value_at(std::size_t rank) const;      // of the signed distances, in sorted order
  double abs_value_at(std::size_t rank) const;  // of |distance|
  double within_m_;
  std::size_t n_ = 0, within_ = 0;
  double sum_ = 0, sum2_ = 0, max_abs_ = 0;
  std::vector<float> exact_;              // all values while there are few
  std::vector<std::uint32_t> histogram_;  // then: counts per bin
  std::vector<float> below_, above_;      // and the values beyond the histogram, sorted at need
};

struct RegionError {
  std::string name;                // a ground-truth room, or "outside rooms"
  std::optional<RegionType> type;  // none outside rooms
  ErrorStats stats;
};

struct ModelErrorResult {
  ErrorStats all;
  std::vector<RegionError> regions;  // where the world has rooms; by the points' x, y
  std::vector<float> distances;      // per model point, signed (evaluate_model only)
};

// A model's error from its points added a part at a time (merge_model_slabs): the statistics of
// evaluate_model without holding the model or its distances.
class ModelEvaluator {
 public:
  ModelEvaluator(const World& world, const SurfaceDistance& surface, const EvalSettings& s,
                 std::string name = "model");
  // The signed distances of these world-frame points, added to the statistics. Throws
  // Error(name, ...) for a non-finite point.
  std::vector<float> add(const std::vector<Vec3f>& points);
  std::size_t points() const { return all_.size(); }
  // Throws Error(name, ...) for an empty model, or one that does not lie in the world's frame
  // and units (most points outside the world's bounds).
  ModelErrorResult finish() const;

 private:
  const World& world_;
  const SurfaceDistance& surface_;
  EvalSettings s_;
  std::string name_;
  ErrorAccumulator all_;
  std::vector<ErrorAccumulator> rooms_;  // per room of the world, and last: outside rooms
  Bounds3 world_bounds_;                 // the mesh's, read once
  std::size_t inside_ = 0;               // within 1 m of them
  Bounds3 bounds_;                       // the model's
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
