#pragma once

namespace gridnbv {

// Model evaluation against ground truth (Sec. V-A, docs/evaluation.md).
struct EvalSettings {
  double merge_resolution_m = 0.02;  // the merged model has one point per cube of this size
  double within_m = 0.05;            // the share of points at most this far from the surface
  double histogram_range_m = 0.2;    // the histogram spans [-range, range]; beyond, end bins
  int histogram_bins = 80;
  double error_clip_m = 0.1;  // the top view's colours saturate here
  double top_view_m_per_px = 0.05;
  int threads = 0;        // distance queries; 0: all
  void validate() const;  // throws Error("evaluation", ...)
};

}  // namespace gridnbv
