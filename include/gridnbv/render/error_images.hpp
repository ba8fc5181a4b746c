#pragma once
#include <memory>
#include <vector>

#include "gridnbv/core/image.hpp"
#include "gridnbv/eval/model_error.hpp"

namespace gridnbv {

// Histogram of signed distances with mu, sigma and the scale written on it.
ImageRgb render_error_histogram(const std::vector<float>& signed_m, const ErrorStats& st,
                                const EvalSettings& s);
// The model from above, each pixel coloured by its worst point's signed distance (blue: behind
// the surface, white: on it, red: in front), rooms outlined; with `stats`, their figures above.
ImageRgb render_error_top_view(const PointCloud& model, const std::vector<float>& signed_m,
                               const World& world, const EvalSettings& s,
                               const ErrorStats* stats = nullptr);

// The same picture drawn from parts of a model (ModelEvaluator's), over bounds known in advance.
class ErrorTopView {
 public:
  // `bounds`: the world's and the model's points'.
  ErrorTopView(const Bounds3& bounds, const World& world, const EvalSettings& s);
  ~ErrorTopView();
  void add(const std::vector<Vec3f>& points, const std::vector<float>& signed_m);
  // With `stats`, the figures they summarise above the picture.
  ImageRgb image(const ErrorStats* stats) const;

 private:
  struct View;
  std::unique_ptr<View> v_;
  EvalSettings s_;
};

}  // namespace gridnbv
