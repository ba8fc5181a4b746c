#include "gridnbv/mission/mission_folder.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>

#include "gridnbv/core/error.hpp"
#include "gridnbv/mission/report_json.hpp"

namespace gridnbv {

namespace fs = std::filesystem;

namespace {

constexpr const char* kLock = ".lock";

// What a mission writes (docs/exploration.md); a folder holding one of them holds another run.
// Other files (a runner's log.txt) are no run's and stay.
constexpr const char* kOutputs[] = {"checkpoint.json",
                                    "summary.json",
                                    "events.jsonl",
                                    "trajectory.csv",
                                    "model.ply",
                                    "map.yaml",
                                    "map.pgm",
                                    "grid.gnbv",
                                    "coverage.png",
                                    "model_error.png",
                                    "regions.json",
                                    "regions.png",
                                    "regions_color.png",
                                    "steps",
                                    "explore.gif",
                                    "trajectory.tum",
                                    "trajectory_truth.tum",
                                    "octomap.bt",
                                    "images"};

std::string other_run(const fs::path& dir) {
  std::error_code ec;
  for (const char* name : kOutputs)
    if (fs::exists(dir / name, ec)) return name;
  return "";
}

void clear(const fs::path& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename() != kLock) fs::remove_all(e.path(), ec);
  if (ec) throw Error(dir.string(), "cannot clear (--force): " + ec.message());
}

}  // namespace

MissionFolder::MissionFolder(const std::string& dir, FolderUse use) : dir_(dir) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_, ec)) throw Error(dir_, "cannot create the output folder");
  lock_fd_ = ::open(file(kLock).c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0) throw Error(dir_, "cannot create its lock file");
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw Error(dir_, "another mission is writing to this folder (its .lock is held)");
  }
  try {
    prepare(use);
  } catch (...) {
    ::close(lock_fd_);  // a constructor that throws runs no destructor
    throw;
  }
}

void MissionFolder::prepare(FolderUse use) {
  remove_stale_temp_files(dir_);
  switch (use) {
    case FolderUse::kNew:
      if (const std::string found = other_run(dir_); !found.empty())
        throw Error(dir_, "the output folder holds another run's files (" + found +
                              "): give --force to clear it, --resume to continue an "
                              "interrupted mission, or another --out");
      break;
    case FolderUse::kForce:
      clear(dir_);
      break;
    case FolderUse::kResume:
      break;
  }
}

MissionFolder::~MissionFolder() {
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the flock
}

std::string MissionFolder::file(const std::string& name) const {
  return (fs::path(dir_) / name).string();
}

LiveLog::LiveLog(const MissionFolder& folder)
    : events_(folder.file("events.jsonl"), std::ios::trunc),
      trajectory_(folder.file("trajectory.csv"), std::ios::trunc) {
  if (!events_ || !trajectory_) throw Error(folder.dir(), "cannot write events.jsonl");
  trajectory_ << kTrajectoryHeader;
}

void LiveLog::append(const ExplorationResult& r) {
  for (; events_written_ < r.events.size(); ++events_written_)
    events_ << event_line(r.events[events_written_]);
  for (; rows_written_ < r.trajectory.size(); ++rows_written_)
    trajectory_ << trajectory_row(r, rows_written_);
  events_.flush();
  trajectory_.flush();
}

void remove_stale_temp_files(const std::string& dir) {
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const auto k = name.rfind(".tmp.");
    if (k == std::string::npos || !e.is_regular_file(ec)) continue;
    const std::string pid = name.substr(k + 5);
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    const long p = std::atol(pid.c_str());
    if (p > 0 && ::kill(static_cast<pid_t>(p), 0) != 0 && errno == ESRCH) fs::remove(e.path(), ec);
  }
}

}  // namespace gridnbv
