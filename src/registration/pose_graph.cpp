#include "gridnbv/registration/pose_graph.hpp"

#include <ceres/ceres.h>

#include "gridnbv/core/error.hpp"

namespace gridnbv {

Pose2 relative_pose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw), dx = b.x - a.x, dy = b.y - a.y;
  return {c * dx + s * dy, -s * dx + c * dy, wrap_angle(b.yaw - a.yaw)};
}

Pose2 compose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, wrap_angle(a.yaw + b.yaw)};
}

namespace {

template <class T>
T wrap(const T& a) {
  const T two_pi = T(2.0 * std::numbers::pi);
  return a - two_pi * ceres::floor((a + T(std::numbers::pi)) / two_pi);
}

// The residual of one edge: the sqrt-information times (measured^-1 * (T_w_i^-1 * T_w_j)).
struct EdgeCost {
  Pose2 m;
  Eigen::Matrix3d L;  // upper Cholesky factor of the information
  template <class T>
  bool operator()(const T* a, const T* b, T* res) const {
    const T c = ceres::cos(a[2]), s = ceres::sin(a[2]);
    const T dx = b[0] - a[0], dy = b[1] - a[1];
    const T rx = c * dx + s * dy - T(m.x), ry = -s * dx + c * dy - T(m.y);
    // The translation error in the frame of i, then the yaw error.
    Eigen::Matrix<T, 3, 1> e(rx, ry, wrap(b[2] - a[2] - T(m.yaw)));
    const Eigen::Matrix<T, 3, 1> w = L.cast<T>() * e;
    res[0] = w[0], res[1] = w[1], res[2] = w[2];
    return true;
  }
};

}  // namespace

int PoseGraph::add_node(const Pose2& p) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.yaw))
    throw Error("pose graph", "a node pose is not finite");
  nodes_.push_back(p);
  return static_cast<int>(nodes_.size()) - 1;
}

void PoseGraph::add_edge(const PoseEdge& e) {
  const int n = static_cast<int>(nodes_.size());
  if (e.i < 0 || e.j < 0 || e.i >= n || e.j >= n || e.i == e.j)
    throw Error("pose graph", "an edge names a missing node");
  if (!e.information.allFinite()) throw Error("pose graph", "an edge's information is not finite");
  edges_.push_back(e);
}

PoseGraphResult PoseGraph::optimize(const PoseGraphSettings& s) {
  PoseGraphResult r;
  if (nodes_.size() < 2 || edges_.empty()) {
    r.converged = true;
    return r;
  }
  std::vector<std::array<double, 3>> x(nodes_.size());
  for (std::size_t k = 0; k < nodes_.size(); ++k) x[k] = {nodes_[k].x, nodes_[k].y, nodes_[k].yaw};
  ceres::Problem problem;
  for (const auto& e : edges_) {
    // sqrt of the information: the whitened residual has unit covariance.
    Eigen::Matrix3d info =
        0.5 * (e.information + e.information.transpose()) + 1e-9 * Eigen::Matrix3d::Identity();
    Eigen::LLT<Eigen::Matrix3d> llt(info);
    if (llt.info() != Eigen::Success) continue;  // not positive definite: the edge carries nothing
    auto* cost =
        new ceres::AutoDiffCostFunction<EdgeCost, 3, 3, 3>(new EdgeCost{e.T_i_j, llt.matrixU()});
    ceres::LossFunction* loss = s.huber_loss > 0 ? new ceres::HuberLoss(s.huber_loss) : nullptr;
    problem.AddResidualBlock(cost, loss, x[static_cast<std::size_t>(e.i)].data(),
                             x[static_cast<std::size_t>(e.j)].data());
  }
  if (problem.HasParameterBlock(x[0].data())) problem.SetParameterBlockConstant(x[0].data());
  ceres::Solver::Options o;
  o.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  o.max_num_iterations = s.max_iterations;
  o.num_threads = 1;
  o.logging_type = ceres::SILENT;
  ceres::Solver::Summary sum;
  ceres::Solve(o, &problem, &sum);
  r.converged = sum.termination_type == ceres::CONVERGENCE;
  r.iterations = static_cast<int>(sum.iterations.size());
  r.initial_cost = sum.initial_cost;
  r.final_cost = sum.final_cost;
  for (std::size_t k = 0; k < nodes_.size(); ++k) {
    const Pose2 p{x[k][0], x[k][1], wrap_angle(x[k][2])};
    r.max_change_m = std::max(r.max_change_m, std::hypot(p.x - nodes_[k].x, p.y - nodes_[k].y));
    nodes_[k] = p;
  }
  return r;
}

}  // namespace gridnbv
