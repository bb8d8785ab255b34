// SPDX-License-Identifier: MIT
// Replays fuzz inputs without libFuzzer (built by g++ with ASan + UBSan): every argument is a
// file or a directory of files (recursively; *.md and *.txt notes are skipped), each passed once
// to LLVMFuzzerTestOneInput in a child process, so that one failing input (a finding aborts)
// does not hide the others. Prints every failure and a summary; exits 1 when any input failed.
// As libFuzzer's -timeout, an input that runs longer than SAMS_REPLAY_TIMEOUT seconds (default
// 10; 0 turns it off) fails: its child is ended by SIGALRM (status 142) and, as libFuzzer does,
// the replay stops there (the rest would most likely hang alike, 10 s each). Every input of the
// corpus takes milliseconds, so only a loop that never ends reaches the limit.
// SAMS_REPLAY_NOFORK=1 runs everything in this process (for a debugger; no time limit).
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

void run(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

unsigned replay_timeout() {
  const char* env = std::getenv("SAMS_REPLAY_TIMEOUT");
  if (env == nullptr || *env == '\0') return 10;
  return static_cast<unsigned>(std::strtoul(env, nullptr, 10));
}

/// 0 when the input passed; otherwise the exit status or signal. `timeout` seconds per child.
int replay(const std::filesystem::path& file, bool fork_each, unsigned timeout) {
  std::fprintf(stderr, "replay %s\n", file.c_str());
  if (!fork_each) {
    run(file);
    return 0;
  }
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) {
    std::perror("fork");
    std::exit(2);
  }
  if (pid == 0) {
    alarm(timeout);  // the default action of SIGALRM ends the child
    run(file);
    std::fflush(nullptr);
    _exit(0);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) {
    std::perror("waitpid");
    std::exit(2);
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM) {
    std::fprintf(stderr, "TIMEOUT %s: still running after %u s (a loop that never ends?)\n", file.c_str(), timeout);
  }
  return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const char* nofork = std::getenv("SAMS_REPLAY_NOFORK");
  const bool fork_each = nofork == nullptr || std::string(nofork) != "1";
  std::vector<std::filesystem::path> files;
  for (int i = 1; i < argc; ++i) {
    const std::filesystem::path path(argv[i]);
    if (std::filesystem::is_directory(path)) {
      for (const auto& entry : std::filesystem::recursive_directory_iterator(path)) {
        const auto ext = entry.path().extension();
        if (entry.is_regular_file() && ext != ".md" && ext != ".txt") files.push_back(entry.path());
      }
    } else if (std::filesystem::exists(path)) {
      files.push_back(path);
    }
  }
  std::sort(files.begin(), files.end());
  std::vector<std::pair<std::filesystem::path, int>> failed;
  const unsigned timeout = replay_timeout();
  std::size_t replayed = 0;
  for (const auto& file : files) {
    ++replayed;
    if (const int st = replay(file, fork_each, timeout); st != 0) {
      failed.emplace_back(file, st);
      if (st == 128 + SIGALRM) break;
    }
  }
  if (replayed < files.size()) {
    std::printf("stopped at a timeout: %zu of %zu inputs not replayed\n", files.size() - replayed, files.size());
  }
  std::printf("replayed %zu inputs, %zu failed\n", replayed, failed.size());
  for (const auto& [file, st] : failed) std::printf("FAILED %s (status %d)\n", file.c_str(), st);
  return failed.empty() ? 0 : 1;
}
