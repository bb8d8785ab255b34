// SPDX-License-Identifier: MIT
// `sams evidence [--config FILE] [--tier fast|nightly] [--out DIR] [--from DIR]`: the certification
// evidence bundle. The orchestration (running ctest, the properties, the survey, gcovr, composing the
// page) is reports/evidence.py; this subcommand hands it the repository and build folders this
// binary was built from, so the one command works from any working directory.
#include <unistd.h>

#include <cstdio>
#include <string>
#include <vector>

#include "commands.hpp"

namespace sams::cli {

int run_evidence(std::span<const std::string_view> args) {
  for (const std::string_view a : args) {
    if (a == "--help" || a == "-h") {
      std::printf(
          "usage: sams evidence [--config FILE] [--tier fast|nightly] [--out DIR] [--from DIR]\n\n"
          "Builds the certification evidence bundle (index.html, evidence.json, junit.xml, coverage,\n"
          "cases/) in reports/out/<UTC time>/ (or DIR) for the vehicle FILE (default scenes/demo.json):\n"
          "the tests, the property suite at the tier, the float32-vs-MPFR survey, the oracle margins,\n"
          "physics (BM-3), availability (AV-1), the benchmark, the last nightly fuzz summary and the\n"
          "coverage of core/. Exit 0 when every requirement that ran passed, 1 when one failed.\n"
          "--from DIR: the properties, fuzz summary and mutation report of a sharded night, from the\n"
          "shard results in DIR (merged or not), with their seeds and shard counts.\n");
      return 0;
    }
  }
  std::vector<std::string> argv_storage = {"python3", SAMS_SOURCE_DIR "/reports/evidence.py", "--build",
                                           SAMS_BINARY_DIR};
  for (const std::string_view a : args) argv_storage.emplace_back(a);
  std::vector<char*> argv;
  for (std::string& s : argv_storage) argv.push_back(s.data());
  argv.push_back(nullptr);
  execvp("python3", argv.data());
  std::perror("sams evidence: cannot run python3");
  return 2;
}

}  // namespace sams::cli
