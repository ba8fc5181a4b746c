#include "gridnbv/core/raster_distance.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>

namespace gridnbv {

namespace {

// One row or column: d[i] = min_j (f[j] + (i - j)²), in place (v, z: scratch).
void distance_1d(float* f, int n, int stride, std::vector<float>& g, std::vector<int>& v,
                 std::vector<float>& z) {
  constexpr float inf = std::numeric_limits<float>::infinity();
  g.resize(n), v.resize(n), z.resize(n + 1);
  for (int i = 0; i < n; ++i) g[i] = f[static_cast<std::ptrdiff_t>(i) * stride];
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (g[q] == inf) continue;
    while (true) {
      if (k < 0) {
        v[0] = q, z[0] = -inf, z[1] = inf, k = 0;
        break;
      }
      const float s =
          ((g[q] + float(q) * q) - (g[v[k]] + float(v[k]) * v[k])) / (2.0f * (q - v[k]));
      if (s <= z[k]) {
        --k;
        continue;
      }
      ++k, v[k] = q, z[k] = s, z[k + 1] = inf;
      break;
    }
  }
  for (int q = 0, j = 0; q < n; ++q) {
    if (k < 0) {
      f[static_cast<std::ptrdiff_t>(q) * stride] = inf;
      continue;
    }
    while (z[j + 1] < q) ++j;
    const float d = float(q - v[j]);
    f[static_cast<std::ptrdiff_t>(q) * stride] = d * d + g[v[j]];
  }
}

}  // namespace

std::vector<float> euclidean_distance_sq(const std::vector<std::uint8_t>& seed, int w, int h) {
  std::vector<float> d(seed.size(), std::numeric_limits<float>::infinity());
  for (std::size_t i = 0; i < d.size(); ++i)
    if (seed[i]) d[i] = 0.0f;
  std::vector<float> g, z;
  std::vector<int> v;
  for (int c = 0; c < w; ++c) distance_1d(d.data() + c, h, w, g, v, z);
  for (int r = 0; r < h; ++r)
    distance_1d(d.data() + static_cast<std::size_t>(r) * w, w, 1, g, v, z);
  return d;
}

std::vector<int> chamfer_distance(const std::vector<std::uint8_t>& seed, int w, int h) {
  const int inf = std::numeric_limits<int>::max() / 2;
  std::vector<int> d(seed.size(), inf);
  for (std::size_t i = 0; i < d.size(); ++i)
    if (seed[i]) d[i] = 0;
  auto relax = [&](int c, int r, int dc, int dr, int cost) {
    const int cc = c + dc, rr = r + dr;
    if (cc < 0 || rr < 0 || cc >= w || rr >= h) return;
    int& a = d[static_cast<std::size_t>(r) * w + c];
    a = std::min(a, d[static_cast<std::size_t>(rr) * w + cc] + cost);
  };
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c)
      relax(c, r, -1, 0, 3), relax(c, r, 0, -1, 3), relax(c, r, -1, -1, 4), relax(c, r, 1, -1, 4);
  for (int r = h - 1; r >= 0; --r)
    for (int c = w - 1; c >= 0; --c)
      relax(c, r, 1, 0, 3), relax(c, r, 0, 1, 3), relax(c, r, 1, 1, 4), relax(c, r, -1, 1, 4);
  return d;
}

std::vector<int> geodesic_distance(const std::vector<std::uint8_t>& seed,
                                   const std::vector<std::uint8_t>& passable, int w, int h,
                                   int limit) {
  const int far = std::numeric_limits<int>::max() / 2;
  std::vector<int> d(seed.size(), far);
  using Item = std::pair<int, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
  for (std::size_t i = 0; i < seed.size(); ++i)
    if (seed[i]) d[i] = 0;
  // Only seeds beside a non-seed can lower a distance: a wide seeded area (a plan's outside)
  // stays out of the queue.
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      if (!seed[i]) continue;
      bool edge = false;
      for (int dy = -1; dy <= 1 && !edge; ++dy)
        for (int dx = -1; dx <= 1 && !edge; ++dx) {
          const int nx = x + dx, ny = y + dy;
          edge = nx >= 0 && ny >= 0 && nx < w && ny < h &&
                 !seed[static_cast<std::size_t>(ny) * w + nx];
        }
      if (edge) q.push({0, i});
    }
  while (!q.empty()) {
    const auto [di, i] = q.top();
    q.pop();
    if (di > d[i] || (di > 0 && !passable[i])) continue;  // entered, not passed
    const int x = static_cast<int>(i % w), y = static_cast<int>(i / w);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        const std::size_t j = static_cast<std::size_t>(ny) * w + nx;
        const int nd = di + (dx != 0 && dy != 0 ? 4 : 3);
        if (nd > limit || nd >= d[j]) continue;
        d[j] = nd;
        q.push({nd, j});
      }
  }
  return d;
}

}  // namespace gridnbv
