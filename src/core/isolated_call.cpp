#include "gridnbv/core/isolated_call.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <new>

#include "gridnbv/core/error.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define GRIDNBV_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GRIDNBV_ASAN 1
#endif
#endif
#ifdef GRIDNBV_ASAN
#include <sanitizer/common_interface_defs.h>
#endif

namespace gridnbv {

namespace {

constexpr char kAnswer = 'A', kError = 'E';
constexpr int kPollMs = 10;

std::string setting(const std::string& name) { return name.empty() ? "" : " (" + name + ")"; }

// Pages of a process from /proc/PID/statm: field 0 is its address space, field 1 resident.
std::uint64_t statm_pages(pid_t pid, int field) {
  char path[64];
  std::snprintf(path, sizeof path, "/proc/%d/statm", static_cast<int>(pid));
  std::FILE* f = std::fopen(path, "r");
  if (!f) return 0;
  unsigned long long v[2] = {0, 0};
  const int n = std::fscanf(f, "%llu %llu", &v[0], &v[1]);
  std::fclose(f);
  return n == 2 ? v[field] : 0;
}

void write_all(int fd, const std::string& s) {
  for (std::size_t done = 0; done < s.size();) {
    const ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // the caller gave up on us
    done += static_cast<std::size_t>(n);
  }
}

// The child: crash signals end it plainly (no crash handler it inherited, libFuzzer's say, may
// report the caller's input), its address space is bounded where no sanitizer has reserved it, and
// the answer goes down the pipe. _exit: the caller's atexit handlers are not the child's.
[[noreturn]] void run_child(int fd, const std::string& source,
                            const std::function<std::string()>& work, const IsolationLimits& l) {
  for (const int sig : {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT}) ::signal(sig, SIG_DFL);
#ifdef GRIDNBV_ASAN
  __sanitizer_set_death_callback(nullptr);
#else
  const std::uint64_t page = static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
  const rlim_t as = statm_pages(::getpid(), 0) * page + l.memory_mb * 2 * (1ull << 20);
  const rlimit r{as, as};
  ::setrlimit(RLIMIT_AS, &r);
#endif
  std::string out;
  try {
    out = kAnswer + work();
  } catch (const Error& e) {
    out = kError + std::string(e.what());
  } catch (const std::bad_alloc&) {
    out = std::string(1, kError) +
          Error(source, "the reader ran out of memory" + setting(l.memory_setting)).what();
  } catch (const std::exception& e) {
    out = std::string(1, kError) +
          Error(source, std::string("the reader failed: ") + e.what()).what();
  } catch (...) {
    out = std::string(1, kError) + Error(source, "the reader failed").what();
  }
  write_all(fd, out);
  ::close(fd);
  ::_exit(0);
}

// Kills and reaps the child on every way out of call_isolated.
struct Child {
  pid_t pid = -1;
  int status = 0;
  bool reaped = false;
  bool exited() {
    if (reaped) return true;
    const pid_t w = ::waitpid(pid, &status, WNOHANG);
    reaped = w == pid || (w < 0 && errno != EINTR);
    return reaped;
  }
  ~Child() {
    if (pid <= 0 || reaped) return;
    ::kill(pid, SIGKILL);
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
};

std::string why_child_failed(int status) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    return "the reader crashed on it (signal " + std::to_string(sig) + ", " + strsignal(sig) +
           "): the file is malformed or not supported";
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
    return "the reader failed on it (exit status " + std::to_string(WEXITSTATUS(status)) +
           "): the file is malformed or not supported";
  return "the reader ended without an answer";
}

}  // namespace

std::string call_isolated(const std::string& source, const std::function<std::string()>& work,
                          const IsolationLimits& l, std::uint64_t max_bytes) {
  if (l.memory_mb == 0 || !(l.timeout_s > 0) || !std::isfinite(l.timeout_s))
    throw Error(source, "the reader's memory and time limits must be > 0");
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    throw Error(source, std::string("cannot start its reader: ") + std::strerror(errno));
  std::fflush(nullptr);  // the child must not write the caller's buffered output again
  Child child;
  child.pid = ::fork();
  if (child.pid < 0) {
    const int e = errno;
    ::close(fds[0]), ::close(fds[1]);
    throw Error(source, std::string("cannot start its reader: ") + std::strerror(e));
  }
  if (child.pid == 0) {
    ::close(fds[0]);
    run_child(fds[1], source, work, l);
  }
  ::close(fds[1]);
  const int fd = fds[0];
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};

  const auto t0 = std::chrono::steady_clock::now();
  const std::uint64_t page = static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
  const std::uint64_t max_resident = l.memory_mb * (1ull << 20) / page;
  std::string got;
  char buf[1 << 16];
  for (bool open = true; open || !child.exited();) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (s > l.timeout_s)
      throw Error(source, "the reader did not finish within " + std::to_string(l.timeout_s) + " s" +
                              setting(l.timeout_setting));
    if (statm_pages(child.pid, 1) > max_resident)
      throw Error(source, "the reader needs more memory than " + std::to_string(l.memory_mb) +
                              " MB" + setting(l.memory_setting));
    if (!open) {
      ::usleep(kPollMs * 1000);
      continue;
    }
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, kPollMs);
    if (ready <= 0) continue;  // a timeout, or EINTR (a signal for the caller: it decides later)
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      open = false;
      continue;
    }
    if (got.size() + static_cast<std::size_t>(n) > max_bytes + 1)
      throw Error(source, "the reader's answer exceeds " + std::to_string(max_bytes) + " bytes");
    got.append(buf, static_cast<std::size_t>(n));
  }
  const bool clean = WIFEXITED(child.status) && WEXITSTATUS(child.status) == 0;
  if (!clean || got.empty()) throw Error(source, why_child_failed(child.status));
  if (got[0] == kError) throw Error("", got.substr(1));
  if (got[0] != kAnswer) throw Error(source, "the reader answered garbage");
  got.erase(0, 1);
  return got;
}

}  // namespace gridnbv
