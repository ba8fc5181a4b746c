#include "gridnbv/render/segment_image.hpp"

#include <string>

#include "gridnbv/render/canvas.hpp"

namespace gridnbv {

namespace {

// A shade per region, stable for its id (a hash, so neighbours rarely look alike).
Rgb region_color(const SegmentRegion& r) {
  std::uint32_t h = static_cast<std::uint32_t>(r.id) * 2654435761u;
  const auto v = [&](int shift, int lo, int span) {
    return static_cast<std::uint8_t>(lo + static_cast<int>((h >> shift) % span));
  };
  switch (r.type) {
    case RegionType::kFloor:
      return {v(0, 40, 60), v(8, 110, 80), v(16, 200, 55)};
    case RegionType::kHall:
      return {v(0, 60, 70), v(8, 180, 70), v(16, 60, 70)};
    default:
      return {v(0, 190, 65), v(8, 120, 110), v(16, 40, 90)};
  }
}

}  // namespace

ImageRgb render_segmentation(const Segmentation& seg, const std::vector<std::uint8_t>& occupied) {
  ImageRgb img(seg.width, seg.height, {150, 150, 150});
  for (int y = 0; y < seg.height; ++y)
    for (int x = 0; x < seg.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * seg.width + x;
      if (const int l = seg.label[i])
        img.set(x, y, region_color(seg.regions[l - 1]));
      else if (i < occupied.size() && occupied[i])
        img.set(x, y, {0, 0, 0});
    }
  const int text = seg.width >= 1500 ? 2 : 1;
  for (const auto& d : seg.doors) {
    const int r = std::max(2, static_cast<int>(0.5 * d.width_m / seg.cell_m));
    draw_disc(img, static_cast<int>(d.center_px.x()), static_cast<int>(d.center_px.y()), r,
              {220, 20, 20});
  }
  for (const auto& r : seg.regions) {
    const std::string id = std::to_string(r.id);
    const int x = static_cast<int>(r.centroid_px.x()) - 3 * text * static_cast<int>(id.size());
    const int y = static_cast<int>(r.centroid_px.y()) - 4 * text;
    draw_text(img, x, y, id, {0, 0, 0}, text);
  }
  return img;
}

}  // namespace gridnbv
