#pragma once
#include <span>

#include "gridnbv/core/enum_names.hpp"
#include "gridnbv/exploration/safety.hpp"
#include "gridnbv/grid/doors.hpp"
#include "gridnbv/grid/regions.hpp"
#include "gridnbv/planning/planners.hpp"
#include "gridnbv/registration/localizer.hpp"
#include "gridnbv/segmentation/segment.hpp"

namespace gridnbv {

// Where the depth images' poses come from: registration (ICP and a pose graph, Sec. I; the only
// source a real robot has), odometry alone, or the simulator's ground truth (exploration without
// localisation error, docs/registration.md).
enum class PoseSource { kRegistration, kOdometry, kGroundTruth };

inline std::span<const EnumName<PoseSource>> names_of(PoseSource) {
  static constexpr EnumName<PoseSource> kNames[] = {{PoseSource::kRegistration, "registration"},
                                                    {PoseSource::kOdometry, "odometry"},
                                                    {PoseSource::kGroundTruth, "ground_truth"}};
  return kNames;
}
inline const char* to_string(PoseSource p) { return enum_name(p); }

// The strategy of Sec. IV (config section "explorer").
struct ExplorerSettings {
  PlannerKind planner = PlannerKind::kStrand;  // the paper's (Sec. III-IV) or a baseline
  int fast_room_scan_images = 4;               // n images 360/n apart (Sec. IV)
  double intermediate_scan_m = 8.0;  // a longer drive is cut by a scan on the way (relocalisation)
  int max_steps = 400;               // every mission ends
  int stall_views = 4;  // views in a row adding less than min_gain_m2: the region is done
  double min_gain_m2 = 0.5;
  int finish_stall_views = 12;  // views in a row (not scans on the way) adding less than
                                // min_gain_m2, in any region: with no new room left, it is done
  double min_quality = 5.0;     // views rated lower are not worth the drive
  PoseSource pose_source = PoseSource::kRegistration;
  double registration_scan_m = 1.0;  // with registration: a longer drive is cut by a scan (the
                                     // odometry drifts between scans)
  double look_back_drift_m = 0.04;   // with registration: an image whose position rests on
                                     // odometry by more than this (the localiser's drift sigma:
                                     // a corridor's view ahead fixes little along it) is followed
                                     // by one turned around on the spot, which sees the doors and
                                     // the end wall passed; 0: never
  double door_clearance_m = 0.7;     // a door is approached and left this far from its centre
  double min_view_spacing_m = 0.3;   // no view closer than this to an earlier one (strand)
  void validate() const;             // throws Error("explorer", ...)
};

// All that exploration needs, and nothing of a simulator or an evaluation: a real robot's
// explorer is built from it (config/ builds one from the YAML tree).
struct ExplorationSettings {
  ExplorerSettings explorer;
  GridSettings grid;               // Sec. II
  DoorSettings doors;              // Sec. IV
  RegionTypeSettings regions;      // the region's type, Sec. IV
  PlannerSettings planners;        // Sec. III and the baselines
  LocalizerSettings registration;  // Sec. I, for pose source registration
  SegmentSettings segmentation;    // regions.rule shape: the cut and the type rules
  SafetySettings safety;           // the safety stop from the depth image (safety.hpp)
  void validate() const;
};

}  // namespace gridnbv
