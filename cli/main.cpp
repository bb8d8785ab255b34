// SPDX-License-Identifier: MIT
// `sams COMMAND ...`: dispatch to the subcommands. No exception leaves main.
#include <array>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"

namespace {

using sams::cli::Command;
using sams::cli::Failure;

// A new subcommand is one line here plus its cmd_*.cpp.
constexpr std::array kCommands{
    Command{"zone", "compute the safety zone of one velocity box (SPEC §5)", sams::cli::run_zone},
    Command{"bench", "time full cycles of the demo vehicle with a regular n-gon footprint", sams::cli::run_bench},
    Command{"compare", "float32 core vs the MPFR reference on one input (NUM-1, NUM-2)", sams::cli::run_compare},
    Command{"replay", "re-run a saved counterexample through every check", sams::cli::run_replay},
    Command{"evidence", "the certification evidence bundle (reports/out/<UTC time>/)", sams::cli::run_evidence},
    Command{"simulate", "the paper's §6.2 braking simulator: stop, measured table and BM (SPEC §5)", sams::cli::run_simulate},
    Command{"export", "zones per velocity band as Nav2 velocity polygons or scanner field sets (EXP-1)", sams::cli::run_export},
};

void print_help() {
  std::printf("usage: sams COMMAND [OPTIONS]\n\n"
              "SAMS safety zone of an automated guided vehicle (Taeubig et al. 2012).\n\ncommands:\n");
  for (const Command& c : kCommands) {
    std::printf("  %-10.*s %.*s\n", static_cast<int>(c.name.size()), c.name.data(),
                static_cast<int>(c.summary.size()), c.summary.data());
  }
  std::printf("\n'sams COMMAND --help' shows a command's options. Exit status: 0 success, 1 a check failed,\n"
              "2 bad input (JSON {\"status\", \"message\"} on stdout, one sentence on stderr), 3 internal error.\n");
}

int dispatch(const std::vector<std::string_view>& args) {
  if (args.empty()) {
    return sams::cli::report(Failure{sams::cli::status::kCommandMissing,
                                     "command_missing: no command given; see 'sams --help'."});
  }
  if (args[0] == "-h" || args[0] == "--help" || args[0] == "help") {
    print_help();
    return sams::cli::kExitOk;
  }
  for (const Command& c : kCommands) {
    if (c.name == args[0]) {
      return c.run(std::span(args).subspan(1));
    }
  }
  const std::string name = sams::cli::json_string(args[0]);
  return sams::cli::report(Failure{sams::cli::status::kCommandUnknown,
                                   "command_unknown: " + name + " is not a sams command; see 'sams --help'."});
}

}  // namespace

int main(int argc, char** argv) {
  int exit_status = sams::cli::kExitInternal;
  try {
    const std::vector<std::string_view> args(argv + 1, argv + argc);
    exit_status = dispatch(args);
  } catch (const std::exception& e) {
    exit_status = sams::cli::report(
        Failure{sams::cli::status::kInternalError, std::string("internal_error: ") + e.what() + "."},
        sams::cli::kExitInternal);
  } catch (...) {
    exit_status = sams::cli::report(
        Failure{sams::cli::status::kInternalError, "internal_error: an unknown exception was thrown."},
        sams::cli::kExitInternal);
  }
  if (std::fflush(stdout) != 0) {
    std::fprintf(stderr, "output_unwritable: sams could not write its standard output.\n");
    return sams::cli::kExitInternal;
  }
  return exit_status;
}
