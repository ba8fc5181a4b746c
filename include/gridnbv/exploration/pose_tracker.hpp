#pragma once
#include <functional>
#include <memory>
#include <optional>

#include "gridnbv/exploration/exploration_settings.hpp"
#include "gridnbv/exploration/robot.hpp"

namespace gridnbv {

// Where the robot is, from its pose source: registration of every depth image against the earlier
// ones and a pose graph (Sec. I; the robot's odometry frame follows the graph), odometry alone, or
// a simulator's ground truth (the robot's frame is set to it after every move).
class PoseTracker {
 public:
  // Throws Error for ground truth on a robot that has none.
  PoseTracker(Robot& robot, PoseSource source, const LocalizerSettings& registration);
  ~PoseTracker();

  PoseSource source() const { return source_; }
  bool registers() const { return localizer_ != nullptr; }
  // Ground truth: the robot knows where it is while it drives.
  bool knows_pose_while_driving() const { return source_ == PoseSource::kGroundTruth; }
  Pose2 estimate() const;
  // A new depth image: registered (and the robot's frame corrected) when the source is
  // registration; nothing otherwise.
  std::optional<LocalizeResult> localize(const DepthImage& image);
  // Ground truth: the robot's frame is set to it (after a move).
  void sync();
  // Every image's pose in the graph (registration only).
  const std::vector<Pose2>& graph_poses() const;
  LocalizerStats stats() const;
  // The mission is over: registration's per-image memory is freed (poses and stats stay).
  void release_images();
  // Where registration gets an earlier image back (ScanLocalizer::set_image_source).
  void set_image_source(std::function<DepthImage(std::size_t)> source);

 private:
  Robot& robot_;
  PoseSource source_;
  std::unique_ptr<ScanLocalizer> localizer_;
};

}  // namespace gridnbv
