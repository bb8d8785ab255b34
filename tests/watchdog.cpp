// SPDX-License-Identifier: MIT
// A unit test case that has not returned after SAMS_TEST_WATCHDOG_SECONDS (default 10; 0 turns
// the watchdog off, e.g. under a debugger) fails: the process writes the case's name and exits
// with status 1. A core loop that never ends is a failure of the safety function (its cycle
// would never answer), and a hung test otherwise waits for ctest's timeout without naming the
// case. Every case of tests/ takes well under a second; the limit only catches hangs.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <unistd.h>

namespace {

char g_running[512] = "(no test case)";

extern "C" void on_watchdog(int) {
  // Only async-signal-safe calls here: write and _exit.
  static const char kPrefix[] = "\n[ WATCHDOG ] test case did not return within the limit (a loop that never ends?): ";
  ssize_t ignored = write(STDERR_FILENO, kPrefix, sizeof kPrefix - 1);
  ignored = write(STDERR_FILENO, g_running, std::strlen(g_running));
  ignored = write(STDERR_FILENO, "\n", 1);
  (void)ignored;
  _exit(1);
}

unsigned watchdog_seconds() {
  const char* env = std::getenv("SAMS_TEST_WATCHDOG_SECONDS");
  if (env == nullptr || *env == '\0') return 10;
  return static_cast<unsigned>(std::strtoul(env, nullptr, 10));
}

class Watchdog : public ::testing::EmptyTestEventListener {
 public:
  explicit Watchdog(unsigned seconds) : seconds_(seconds) {}
  void OnTestStart(const ::testing::TestInfo& info) override {
    std::snprintf(g_running, sizeof g_running, "%s.%s", info.test_suite_name(), info.name());
    alarm(seconds_);
  }
  void OnTestEnd(const ::testing::TestInfo&) override { alarm(0); }

 private:
  unsigned seconds_;
};

// Registered before main: gtest_main's InitGoogleTest keeps appended listeners.
const bool kRegistered = [] {
  const unsigned seconds = watchdog_seconds();
  if (seconds == 0) return false;
  std::signal(SIGALRM, on_watchdog);
  ::testing::UnitTest::GetInstance()->listeners().Append(new Watchdog(seconds));
  return true;
}();

}  // namespace
