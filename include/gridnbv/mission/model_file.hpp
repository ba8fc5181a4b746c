#pragma once
// model.ply, the mission's 3D model (docs/exploration.md, "Outputs").
#include <functional>
#include <string>

#include "gridnbv/core/point_cloud.hpp"
#include "gridnbv/eval/model_error.hpp"  // MergedSlabFn

namespace gridnbv {

// Writes `model` (every image's returns, world frame) to a binary PLY at `path`: by default the
// merged model, one point per cube of `merge_resolution_m` (merge_model_slabs, Sec. V-A: the set
// the evaluation judges); with `raw` every return. `each_merged_slab`, if given, sees the merged
// model a slab at a time (the evaluation, without merging twice). The merged points go through a
// file beside `path`, never all in memory; `path` appears whole or not at all. Throws
// Error(path, ...).
void write_model_ply(const std::string& path, const CloudVisitor& model, double merge_resolution_m,
                     bool raw, const MergedSlabFn& each_merged_slab = {});

}  // namespace gridnbv
