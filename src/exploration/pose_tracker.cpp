#include "gridnbv/exploration/pose_tracker.hpp"

#include "gridnbv/core/error.hpp"

namespace gridnbv {

PoseTracker::PoseTracker(Robot& robot, PoseSource source, const LocalizerSettings& registration)
    : robot_(robot), source_(source) {
  if (source == PoseSource::kGroundTruth && !robot_.ground_truth())
    throw Error("explorer",
                "pose_source ground_truth needs a simulated robot; use registration on a real one");
  if (source == PoseSource::kRegistration)
    localizer_ = std::make_unique<ScanLocalizer>(registration, robot_.T_base_sensor());
}

PoseTracker::~PoseTracker() = default;

Pose2 PoseTracker::estimate() const {
  return source_ == PoseSource::kGroundTruth ? *robot_.ground_truth() : robot_.odometry();
}

std::optional<LocalizeResult> PoseTracker::localize(const DepthImage& image) {
  if (!localizer_) return std::nullopt;
  // Sec. I: the image registered against the earlier ones it overlaps; the robot's frame follows.
  LocalizeResult loc = localizer_->add(image.cloud, robot_.odometry());
  robot_.set_pose_estimate(loc.pose);
  localizer_->odometry_reset(loc.pose);  // the next increment starts from the corrected pose
  return loc;
}

void PoseTracker::sync() {
  if (source_ == PoseSource::kGroundTruth) robot_.set_pose_estimate(*robot_.ground_truth());
}

const std::vector<Pose2>& PoseTracker::graph_poses() const {
  if (!localizer_) throw Error("explorer", "internal: no pose graph without registration");
  return localizer_->poses();
}

void PoseTracker::set_image_source(std::function<DepthImage(std::size_t)> source) {
  if (localizer_) localizer_->set_image_source(std::move(source));
}

void PoseTracker::release_images() {
  if (localizer_) localizer_->release_images();
}

LocalizerStats PoseTracker::stats() const {
  return localizer_ ? localizer_->stats() : LocalizerStats{};
}

}  // namespace gridnbv
