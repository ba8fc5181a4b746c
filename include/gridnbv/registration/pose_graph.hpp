#pragma once
#include <vector>

#include "gridnbv/core/types.hpp"

namespace gridnbv {

// A planar pose graph (the robot drives on a floor): one node per depth image, the base pose
// T_world_base as x, y, yaw; edges are measured relative poses T_i_j (node j seen from node i)
// with a 3x3 information matrix over (x, y, yaw). Optimised with Ceres Solver (Sec. I's loop
// closing; beyond the paper, any loops, nested or not, in one graph).
struct PoseEdge {
  int i = 0, j = 0;
  Pose2 T_i_j;
  Eigen::Matrix3d information = Eigen::Matrix3d::Identity();
  bool loop = false;  // a registration (true) or an odometry edge (false); for reports
};

struct PoseGraphSettings {
  int max_iterations = 50;
  double huber_loss = 1.0;  // robust loss on the whitened residual (1: one sigma); 0: none
};

struct PoseGraphResult {
  bool converged = false;
  int iterations = 0;
  double initial_cost = 0.0, final_cost = 0.0;
  double max_change_m = 0.0;  // largest node translation by the optimisation
};

class PoseGraph {
 public:
  int add_node(const Pose2& initial);  // returns its index; node 0 is held fixed (the map frame)
  void add_edge(const PoseEdge& e);
  PoseGraphResult optimize(const PoseGraphSettings& s = {});
  const std::vector<Pose2>& nodes() const { return nodes_; }
  const std::vector<PoseEdge>& edges() const { return edges_; }
  Pose2 node(int i) const { return nodes_.at(static_cast<std::size_t>(i)); }

 private:
  std::vector<Pose2> nodes_;
  std::vector<PoseEdge> edges_;
};

// T_i_j of two planar poses, and the composition a * b.
Pose2 relative_pose(const Pose2& T_w_i, const Pose2& T_w_j);
Pose2 compose(const Pose2& a, const Pose2& b);

}  // namespace gridnbv
