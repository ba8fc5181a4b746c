#pragma once
// Worker threads for a parallel stage (docs/limits.md).
#include <algorithm>
#include <thread>

namespace gridnbv {

// `requested` > 0 is clamped to the machine's hardware threads (more only oversubscribe, and
// OpenMP runtimes crash on absurd team sizes); 0 or less means all of them.
inline int worker_threads(int requested) {
  const int machine = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return requested > 0 ? std::min(requested, machine) : machine;
}

}  // namespace gridnbv
