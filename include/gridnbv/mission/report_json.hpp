#pragma once
#include <nlohmann/json.hpp>
#include <span>

#include "gridnbv/eval/model_error.hpp"
#include "gridnbv/mission/replay_mission.hpp"
#include "gridnbv/mission/simulated_mission.hpp"

namespace gridnbv {

// The schema of summary.json (docs/exploration.md).
nlohmann::json summary_json(const MissionReport& r);
// A replayed mission's summary.json: no coverage, model error or ATE (no ground truth), a replay
// section instead.
nlohmann::json replay_summary_json(const ReplayReport& r);
// When the floor coverage first reached 90, 95 and 99 % (the image, mission time and path then;
// null if never) and the mission time from 99 % to the end: summary.json's `milestones`.
nlohmann::json milestones_json(std::span<const CoveragePoint> curve, double mission_time_s);
// A model's error as summary.json and `gridnbv evaluate --json` write it.
nlohmann::json model_error_json(const ModelErrorResult& r, const EvalSettings& s);
nlohmann::json error_stats_json(const ErrorStats& s);

// trajectory.csv: per image the estimate when it was taken, after the last graph update, and the
// truth; events.jsonl: the mission log, one JSON object a line. Written atomically.
void write_trajectory_csv(const std::string& path, const ExplorationResult& r);
// The same poses in the TUM format (`t x y z qx qy qz qw`, one image a line; evo, rpg tools):
// base_link in the map frame at the mission clock of each image, z = 0 (planar poses).
void write_trajectory_tum(const std::string& path, std::span<const double> t_s,
                          std::span<const Pose2> poses);
void write_events_jsonl(const std::string& path, const ExplorationResult& r);
// Their header and lines, for the files appended while a mission runs.
extern const char* const kTrajectoryHeader;
std::string trajectory_row(const ExplorationResult& r, std::size_t i);
std::string event_line(const MissionEvent& e);

}  // namespace gridnbv
