// SPDX-License-Identifier: MIT
// What every subcommand shares: option parsing, the error report, float formatting.
#pragma once

#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "config_json.hpp"

namespace sams::cli {

/// Exit statuses (SPEC §5): 0 success, 1 a check failed, 2 bad input, 3 internal error.
inline constexpr int kExitOk = 0;
inline constexpr int kExitCheckFailed = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitInternal = 3;

/// The arguments of a subcommand (after its name).
using Args = std::span<const std::string_view>;

/// A subcommand: `run` gets the arguments after its name and returns the exit status.
struct Command {
  std::string_view name;
  std::string_view summary;
  int (*run)(std::span<const std::string_view> args);
};

/// One "--name VALUE" option (VALUE may also be attached as --name=VALUE and may start with '-',
/// so that --w -0.1:0.1 works).
struct OptionSpec {
  std::string_view name;  ///< without the leading "--"
  std::string_view value_name;
  std::string_view help;
  bool required = false;
};

/// The options that name one input of the core: the vehicle file and the velocity box (zone, compare).
inline constexpr OptionSpec kConfigOption{"config", "FILE", "vehicle configuration (JSON, docs/requirements.md §5), e.g. scenes/demo.json", true};
inline constexpr OptionSpec kSpeedOption{"v", "VMIN:VMAX", "speed interval in m/s, e.g. 1.9:2.1", true};
inline constexpr OptionSpec kTurnRateOption{"w", "WMIN:WMAX", "turn-rate interval in rad/s, e.g. -0.1:0.1", true};

struct ParsedOptions {
  bool help = false;
  std::map<std::string, std::string, std::less<>> values;

  [[nodiscard]] const std::string* get(std::string_view name) const {
    const auto it = values.find(name);
    return it == values.end() ? nullptr : &it->second;
  }
};

/// Parses `args` against `specs`; -h/--help anywhere sets `help` and skips the other checks.
[[nodiscard]] std::optional<Failure> parse_options(std::string_view command, std::span<const std::string_view> args,
                                                   std::span<const OptionSpec> specs, ParsedOptions* out);

/// Prints "usage: sams COMMAND OPTIONS" and the option table to stdout.
void print_usage(std::string_view command, std::string_view summary, std::span<const OptionSpec> specs);

/// A command's start: parses `args` against `specs`; a bad option is reported (exit 2), --help
/// prints the usage with `summary` (exit 0). Returns the exit status when the command is done.
[[nodiscard]] std::optional<int> parse_command(std::string_view command, std::span<const std::string_view> args,
                                               std::span<const OptionSpec> specs, std::string_view summary,
                                               ParsedOptions* out);

/// A command of options (zone, compare, bench, simulate, export): parse_command, then `body` on
/// the options unless --help or a bad option has ended it. Returns the exit status.
int run_command(std::string_view command, std::span<const std::string_view> args, std::span<const OptionSpec> specs,
                std::string_view summary, int (*body)(const ParsedOptions&));

/// load_case of the --config, --v and --w options.
[[nodiscard]] std::optional<Failure> load_case(const ParsedOptions& options, VehicleFile* file, VelocityBox* velocity);

/// Parses a decimal integer in [lo, hi] given to `option`.
[[nodiscard]] std::optional<Failure> parse_int(std::string_view text, std::string_view option, long long lo,
                                               long long hi, long long* out);

/// Prints {"status": ..., "message": ...} on stdout and the message as one line on stderr;
/// returns kExitBadInput (or `exit_status`).
int report(const Failure& failure, int exit_status = kExitBadInput);

/// Shortest text that reads back as the same float32: "%.9g" (never nan/inf: callers check).
[[nodiscard]] std::string format_float(float v);

/// A JSON string literal (UTF-8 errors replaced).
[[nodiscard]] std::string json_string(std::string_view s);

}  // namespace sams::cli
