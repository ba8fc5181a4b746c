#include <algorithm>
#include <map>

#include "gridnbv/core/error.hpp"
#include "gridnbv/segmentation/segment.hpp"

namespace gridnbv {

// As the benchmark's evaluation (ipa_room_segmentation, evaluation_segmentation.cpp): micro
// averages over rooms and segments larger than min_cells.
SegmentationScore score_segmentation(const std::vector<std::uint16_t>& segments,
                                     const std::vector<int>& truth, std::size_t min_cells) {
  if (segments.size() != truth.size())
    throw Error("segment", "the segmentation and the ground truth differ in size");
  std::map<int, std::size_t> seg_size, gt_size;
  std::map<std::pair<int, int>, std::size_t> overlap;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (segments[i]) ++seg_size[segments[i]];
    if (truth[i] > 0) ++gt_size[truth[i]];
    if (segments[i] && truth[i] > 0) ++overlap[{segments[i], truth[i]}];
  }
  std::erase_if(seg_size, [&](const auto& e) { return e.second <= min_cells; });
  std::erase_if(gt_size, [&](const auto& e) { return e.second <= min_cells; });
  std::map<int, std::size_t> seg_best, gt_best;
  for (const auto& [p, n] : overlap) {
    if (!seg_size.count(p.first) || !gt_size.count(p.second)) continue;
    seg_best[p.first] = std::max(seg_best[p.first], n);
    gt_best[p.second] = std::max(gt_best[p.second], n);
  }
  SegmentationScore s;
  s.segments = static_cast<int>(seg_size.size());
  s.rooms = static_cast<int>(gt_size.size());
  for (const auto& [id, n] : seg_size) s.precision += static_cast<double>(seg_best[id]) / n;
  for (const auto& [id, n] : gt_size) s.recall += static_cast<double>(gt_best[id]) / n;
  if (s.segments) s.precision /= s.segments;
  if (s.rooms) s.recall /= s.rooms;
  return s;
}

DoorScore score_doors(const std::vector<Vec2>& found, const std::vector<Vec2>& truth,
                      double tolerance_m) {
  struct Pair {
    double d;
    std::size_t f, t;
  };
  std::vector<Pair> pairs;
  for (std::size_t f = 0; f < found.size(); ++f)
    for (std::size_t t = 0; t < truth.size(); ++t)
      if (const double d = (found[f] - truth[t]).norm(); d <= tolerance_m)
        pairs.push_back({d, f, t});
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    return a.d != b.d ? a.d < b.d : a.f != b.f ? a.f < b.f : a.t < b.t;
  });
  std::vector<std::uint8_t> f_used(found.size(), 0), t_used(truth.size(), 0);
  DoorScore s;
  s.found = static_cast<int>(found.size());
  s.truth = static_cast<int>(truth.size());
  for (const auto& p : pairs)
    if (!f_used[p.f] && !t_used[p.t]) f_used[p.f] = t_used[p.t] = 1, ++s.matched;
  s.precision = s.found ? static_cast<double>(s.matched) / s.found : 1.0;
  s.recall = s.truth ? static_cast<double>(s.matched) / s.truth : 1.0;
  return s;
}

}  // namespace gridnbv
