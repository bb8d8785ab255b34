// SPDX-License-Identifier: MIT
// Replays fuzz inputs without libFuzzer (built by g++ with ASan + UBSan): every argument is a
// file or a directory of files (recursively; *.md and *.txt notes are skipped), each passed once
// to LLVMFuzzerTestOneInput in a child process, so that one failing input (a finding aborts)
// does not hide the others. Prints every failure and a summary; exits 1 when any input failed.
// SAMS_REPLAY_NOFORK=1 runs everything in this process (for a debugger).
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

/// 0 when the input passed; otherwise the exit status or signal.
int replay(const std::filesystem::path& file, bool fork_each) {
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
  for (const auto& file : files) {
    if (const int st = replay(file, fork_each); st != 0) failed.emplace_back(file, st);
  }
  std::printf("replayed %zu inputs, %zu failed\n", files.size(), failed.size());
  for (const auto& [file, st] : failed) std::printf("FAILED %s (status %d)\n", file.c_str(), st);
  return failed.empty() ? 0 : 1;
}
