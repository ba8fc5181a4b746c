#pragma once
#include "gridnbv/core/image.hpp"
#include "gridnbv/core/point_cloud.hpp"
#include "gridnbv/world/world.hpp"

namespace gridnbv {

// A top view: x to the right, y up, `m_per_px` per pixel over `bounds` (xy).
struct TopView {
  Vec2 min = Vec2::Zero();
  double m_per_px = 0.05;
  ImageRgb img;

  TopView(const Bounds3& bounds, double m_per_px, double margin_m = 0.5);
  bool to_px(const Vec2& p, int& x, int& y) const;
  // Returned points coloured by height (blue low, red high), highest on top; points above z_cut
  // (the ceiling) are left out so the rooms stay visible.
  void draw_cloud(const PointCloud& world_cloud, double z_min, double z_max, double z_cut);
  // Ground-truth room outlines and doors in grey.
  void draw_world(const World& world);
  void draw_pose(const Pose2& p, Rgb c);
};

}  // namespace gridnbv
