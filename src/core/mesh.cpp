#include "gridnbv/core/mesh.hpp"

#include <numbers>

namespace gridnbv {

Bounds3 TriangleMesh::bounds() const {
  Bounds3 b;
  for (const auto& v : vertices) b.extend(v.cast<double>());
  return b;
}

double TriangleMesh::surface_area() const {
  double a = 0.0;
  for (const auto& t : triangles) {
    const Vec3 p0 = vertices[t[0]].cast<double>();
    a +=
        0.5 * (vertices[t[1]].cast<double>() - p0).cross(vertices[t[2]].cast<double>() - p0).norm();
  }
  return a;
}

void TriangleMesh::add_triangle(const Vec3f& a, const Vec3f& b, const Vec3f& c) {
  const int i = static_cast<int>(vertices.size());
  vertices.push_back(a);
  vertices.push_back(b);
  vertices.push_back(c);
  triangles.emplace_back(i, i + 1, i + 2);
}

void TriangleMesh::add_quad(const Vec3f& a, const Vec3f& b, const Vec3f& c, const Vec3f& d) {
  const int i = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), {a, b, c, d});
  triangles.emplace_back(i, i + 1, i + 2);
  triangles.emplace_back(i, i + 2, i + 3);
}

void TriangleMesh::add_box(const Iso3& T, const Vec3& h) {
  auto c = [&](double sx, double sy, double sz) -> Vec3f {
    return (T * Vec3(sx * h.x(), sy * h.y(), sz * h.z())).cast<float>();
  };
  // Corners named by sign: n = -, p = +, in x, y, z order.
  const Vec3f nnn = c(-1, -1, -1), pnn = c(1, -1, -1), ppn = c(1, 1, -1), npn = c(-1, 1, -1);
  const Vec3f nnp = c(-1, -1, 1), pnp = c(1, -1, 1), ppp = c(1, 1, 1), npp = c(-1, 1, 1);
  add_quad(nnp, pnp, ppp, npp);  // +z
  add_quad(nnn, npn, ppn, pnn);  // -z
  add_quad(pnn, ppn, ppp, pnp);  // +x
  add_quad(nnn, nnp, npp, npn);  // -x
  add_quad(npn, npp, ppp, ppn);  // +y
  add_quad(nnn, pnn, pnp, nnp);  // -y
}

void TriangleMesh::add_aabb(const Vec3& min, const Vec3& max) {
  Iso3 T = Iso3::Identity();
  T.translation() = 0.5 * (min + max);
  add_box(T, 0.5 * (max - min));
}

void TriangleMesh::add_cylinder(const Iso3& T, double r, double length, int segments) {
  const double hz = 0.5 * length;
  auto p = [&](double ang, double z) -> Vec3f {
    return (T * Vec3(r * std::cos(ang), r * std::sin(ang), z)).cast<float>();
  };
  const Vec3f top = (T * Vec3(0, 0, hz)).cast<float>();
  const Vec3f bottom = (T * Vec3(0, 0, -hz)).cast<float>();
  for (int i = 0; i < segments; ++i) {
    const double a0 = 2.0 * std::numbers::pi * i / segments;
    const double a1 = 2.0 * std::numbers::pi * (i + 1) / segments;
    add_quad(p(a0, -hz), p(a1, -hz), p(a1, hz), p(a0, hz));
    add_triangle(top, p(a0, hz), p(a1, hz));
    add_triangle(bottom, p(a1, -hz), p(a0, -hz));
  }
}

void TriangleMesh::append(const TriangleMesh& other, const Eigen::Affine3d& T) {
  const int off = static_cast<int>(vertices.size());
  const Eigen::Affine3f Tf = T.cast<float>();
  vertices.reserve(vertices.size() + other.vertices.size());
  for (const auto& v : other.vertices) vertices.push_back(Tf * v);
  const bool flip = T.linear().determinant() < 0;
  for (const auto& t : other.triangles)
    triangles.emplace_back(t[0] + off, flip ? t[2] + off : t[1] + off,
                           flip ? t[1] + off : t[2] + off);
}

}  // namespace gridnbv
