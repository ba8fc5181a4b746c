#pragma once
#include <span>
#include <string>
#include <vector>

#include "gridnbv/core/enum_names.hpp"
#include "gridnbv/core/region_type.hpp"
#include "gridnbv/registration/localizer.hpp"

namespace gridnbv {

// What a mission log entry is about.
enum class EventType {
  kScan,
  kRegistration,
  kLocalization,
  kLoop,
  kIntermediate,
  kDecision,
  kRegion,
  kDoor,
  kCollision,
  kMove,    // a move the robot could not make, without a collision (its base refused, a timeout)
  kSafety,  // the safety stop held the robot short of an obstacle in its latest depth image
  kFinish
};
inline std::span<const EnumName<EventType>> names_of(EventType) {
  static constexpr EnumName<EventType> kNames[] = {{EventType::kScan, "scan"},
                                                   {EventType::kRegistration, "registration"},
                                                   {EventType::kLocalization, "localization"},
                                                   {EventType::kLoop, "loop"},
                                                   {EventType::kIntermediate, "intermediate"},
                                                   {EventType::kDecision, "decision"},
                                                   {EventType::kRegion, "region"},
                                                   {EventType::kDoor, "door"},
                                                   {EventType::kCollision, "collision"},
                                                   {EventType::kMove, "move"},
                                                   {EventType::kSafety, "safety"},
                                                   {EventType::kFinish, "finish"}};
  return kNames;
}
inline const char* to_string(EventType t) { return enum_name(t); }

struct MissionEvent {
  int step = 0;
  double time_s = 0.0;
  std::string mode;  // the explorer's mode (Sec. IV), or a baseline planner's own
  EventType type = EventType::kScan;
  std::string detail;  // human-readable
};

struct RegionRecord {
  RegionType type = RegionType::kRoom;
  Vec2 spot = Vec2::Zero();
  double no_return_share = 0.0;  // of its FastRoomScan ring
  // Rule shape: the segmented region the type was read from, after the ring (0: none found).
  double typed_area_m2 = 0.0, width_m = 0.0, elongation = 0.0;
  int neighbours = 0;
  int scans = 0;
  double area_m2 = 0.0;  // at the end: the explored region (walls and doors bound it) holding spot
};

struct ModeSpan {
  std::string mode;
  int scans = 0;
};

// What the mission leaves behind for every remaining frontier or door, so "done" is explained.
struct Leftover {
  std::string what;    // "door at (x, y)" or "frontier at (x, y), A m2"
  std::string reason;  // explored, unreachable, behind a step, no worthwhile view, ...
};

struct ExplorationResult {
  bool finished = false;
  bool interrupted = false;      // ended on request (Explorer::stop_when), not by itself
  bool recording_ended = false;  // it asked a log player for an image after its last one
  std::string finish_reason;
  std::vector<ModeSpan> modes;
  int scans = 0;
  double path_length_m = 0.0;
  double mission_time_s = 0.0;
  double compute_s = 0.0;
  int collisions = 0;
  int safety_stops = 0;  // legs the safety stop cut short (safety.hpp)
  int doors_found = 0;
  std::vector<RegionRecord> regions;
  std::vector<Leftover> leftovers;
  std::vector<MissionEvent> events;
  std::vector<Pose2> trajectory;  // the estimate at every scan, when it was taken
  std::vector<double> trajectory_t;
  std::vector<Pose2> final_poses;  // every scan's pose at the end (after the last graph update)
  std::vector<Pose2> truth;        // every scan's true pose (simulation only; else empty)
  LocalizerStats localization;     // registration statistics (pose_source registration)
  int map_rebuilds = 0;
  int decisions = 0;        // next-view decisions taken (each a rating of the candidates)
  double planning_s = 0.0;  // compute spent deciding (rating, frontier search, door search), not
                            // driving or mapping
};

}  // namespace gridnbv
