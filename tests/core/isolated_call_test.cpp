#include "gridnbv/core/isolated_call.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cstring>
#include <vector>

#include "gridnbv/core/error.hpp"

namespace gridnbv {
namespace {

std::string error_of(const std::function<std::string()>& work, const IsolationLimits& l = {},
                     std::uint64_t max_bytes = 1 << 20) {
  try {
    call_isolated("in.dae", work, l, max_bytes);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(IsolatedCall, ReturnsTheChildsAnswer) {
  const std::string big(3 << 20, 'x');  // more than a pipe holds at once
  EXPECT_EQ(call_isolated(
                "in", [&] { return big; }, {}, big.size()),
            big);
  EXPECT_EQ(call_isolated(
                "in", [] { return std::string(); }, {}, 0),
            "");
}

TEST(IsolatedCall, PassesTheChildsErrorOn) {
  EXPECT_EQ(error_of([]() -> std::string { throw Error("in.dae", "line 3: bad count"); }),
            "in.dae: line 3: bad count");
}

TEST(IsolatedCall, ACrashIsAnErrorNamingTheInput) {
  const std::string e = error_of([]() -> std::string {
    ::raise(SIGSEGV);
    return "";
  });
  EXPECT_EQ(e.rfind("in.dae: the reader crashed on it (signal 11", 0), 0u) << e;
  EXPECT_NE(error_of([]() -> std::string { ::_exit(7); }).find("exit status 7"), std::string::npos);
}

TEST(IsolatedCall, StopsAReaderThatHangs) {
  IsolationLimits l;
  l.timeout_s = 0.3;
  l.timeout_setting = "limits.t";
  const std::string e = error_of(
      []() -> std::string {
        for (;;) ::pause();
      },
      l);
  EXPECT_NE(e.find("did not finish within 0.3"), std::string::npos) << e;
  EXPECT_NE(e.find("(limits.t)"), std::string::npos) << e;
}

TEST(IsolatedCall, StopsAReaderThatAllocatesWithoutBound) {
  IsolationLimits l;
  l.memory_mb = 64;
  l.timeout_s = 60;
  const std::string e = error_of(
      []() -> std::string {
        std::vector<std::vector<char>> hog;
        for (;;) {
          hog.emplace_back(16 << 20);
          std::memset(hog.back().data(), 1, hog.back().size());
        }
      },
      l);
  EXPECT_EQ(e.rfind("in.dae: the reader", 0), 0u) << e;
  EXPECT_NE(e.find("memory"), std::string::npos) << e;
}

TEST(IsolatedCall, RefusesAnAnswerBeyondItsBound) {
  const std::string e = error_of([] { return std::string(200000, 'x'); }, {}, 100000);
  EXPECT_NE(e.find("exceeds 100000 bytes"), std::string::npos) << e;
}

TEST(IsolatedCall, RefusesImpossibleLimits) {
  IsolationLimits l;
  l.timeout_s = 0;
  EXPECT_NE(error_of([] { return std::string(); }, l).find("must be > 0"), std::string::npos);
}

}  // namespace
}  // namespace gridnbv
