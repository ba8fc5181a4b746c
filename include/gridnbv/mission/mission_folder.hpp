#pragma once
// A mission's output folder (docs/exploration.md, "Interruption and resume"): one mission at a
// time, never mixed with another run's files, and its logs appended as it runs.
#include <fstream>
#include <string>

#include "gridnbv/exploration/exploration_result.hpp"

namespace gridnbv {

enum class FolderUse {
  kNew,     // refuse a folder that holds files (another run's, or anything else)
  kForce,   // clear it first
  kResume,  // continue the mission whose checkpoint.json is there
};

// Holds `dir` for one mission: an advisory lock (dir/.lock, released when this object goes,
// also by a crash) keeps a second mission out, and temp files of writers that were killed are
// removed. Throws Error naming the folder.
class MissionFolder {
 public:
  MissionFolder(const std::string& dir, FolderUse use);
  ~MissionFolder();
  MissionFolder(const MissionFolder&) = delete;
  MissionFolder& operator=(const MissionFolder&) = delete;
  const std::string& dir() const { return dir_; }
  std::string file(const std::string& name) const;

 private:
  void prepare(FolderUse use);
  std::string dir_;
  int lock_fd_ = -1;
};

// events.jsonl and trajectory.csv as the mission runs: the lines of each new image appended and
// flushed, so that a mission killed outright leaves its log up to the last image. The final
// files (with the optimised poses) replace them atomically at the end.
class LiveLog {
 public:
  explicit LiveLog(const MissionFolder& folder);
  void append(const ExplorationResult& so_far);

 private:
  std::ofstream events_, trajectory_;
  std::size_t events_written_ = 0, rows_written_ = 0;
};

// Removes NAME.tmp.PID files (io/atomic_file.hpp) in `dir` whose writer is no longer running.
void remove_stale_temp_files(const std::string& dir);

}  // namespace gridnbv
