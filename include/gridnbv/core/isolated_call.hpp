#pragma once
// Third-party readers that are not safe on hostile input (Assimp, docs/limits.md) run in a child
// process: a crash, a hang or an allocation without bound ends the child, not the caller.
#include <cstdint>
#include <functional>
#include <string>

namespace gridnbv {

struct IsolationLimits {
  std::uint64_t memory_mb = 8192;  // the child's resident memory; above it the child is killed
  double timeout_s = 600.0;        // wall-clock time until its answer is complete
  // The settings that raise them, named in the errors ("limits.mesh_reader_memory_mb").
  std::string memory_setting, timeout_setting;
};

// Runs `work` in a forked child and returns the bytes it returned, at most `max_bytes` of them.
// Throws Error(source, ...) with the child's Error message if it threw one, or saying that the
// reader crashed (the signal), ran out of memory or time, or answered more than `max_bytes`.
// `work` must not start threads of the caller's pools (OpenMP): the child has only its own.
std::string call_isolated(const std::string& source, const std::function<std::string()>& work,
                          const IsolationLimits& limits, std::uint64_t max_bytes);

}  // namespace gridnbv
