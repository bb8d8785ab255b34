// SPDX-License-Identifier: MIT
#include "cli_common.hpp"

#include <charconv>
#include <cstdio>

#include <nlohmann/json.hpp>

namespace sams::cli {

namespace {

Failure failure(const char* status, std::string_view command, const std::string& text) {
  return Failure{status, std::string(status) + ": sams " + std::string(command) + ": " + text + "; see 'sams " +
                             std::string(command) + " --help'."};
}

}  // namespace

std::optional<Failure> parse_options(std::string_view command, std::span<const std::string_view> args,
                                     std::span<const OptionSpec> specs, ParsedOptions* out) {
  for (const std::string_view a : args) {
    if (a == "-h" || a == "--help") {
      out->help = true;
      return std::nullopt;
    }
  }
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view arg = args[i];
    if (arg.size() < 3 || arg.substr(0, 2) != "--") {
      return failure(status::kOptionUnknown, command, "unexpected argument " + json_string(arg));
    }
    std::string_view name = arg.substr(2);
    std::optional<std::string_view> value;
    if (const auto eq = name.find('='); eq != std::string_view::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    const OptionSpec* spec = nullptr;
    for (const OptionSpec& s : specs) {
      spec = s.name == name ? &s : spec;
    }
    if (spec == nullptr) {
      return failure(status::kOptionUnknown, command, "unknown option --" + std::string(name));
    }
    if (!value) {
      if (i + 1 == args.size()) {
        return failure(status::kOptionValueMissing, command,
                       "option --" + std::string(name) + " needs a value " + std::string(spec->value_name));
      }
      value = args[++i];
    }
    // A repeated option would silently override the first: refuse, as for duplicate JSON keys.
    if (!out->values.emplace(std::string(name), std::string(*value)).second) {
      return failure(status::kOptionRepeated, command, "option --" + std::string(name) + " is given twice");
    }
  }
  for (const OptionSpec& s : specs) {
    if (s.required && out->get(s.name) == nullptr) {
      return failure(status::kOptionMissing, command, "option --" + std::string(s.name) + " is required");
    }
  }
  return std::nullopt;
}

void print_usage(std::string_view command, std::string_view summary, std::span<const OptionSpec> specs) {
  std::string line = "usage: sams " + std::string(command);
  for (const OptionSpec& s : specs) {
    const std::string opt = "--" + std::string(s.name) + " " + std::string(s.value_name);
    line += s.required ? " " + opt : " [" + opt + "]";
  }
  std::printf("%s\n\n%.*s\n\noptions:\n", line.c_str(), static_cast<int>(summary.size()), summary.data());
  for (const OptionSpec& s : specs) {
    const std::string opt = "--" + std::string(s.name) + " " + std::string(s.value_name);
    std::printf("  %-22s %.*s\n", opt.c_str(), static_cast<int>(s.help.size()), s.help.data());
  }
  std::printf("  %-22s %s\n", "-h, --help", "print this help and exit");
}

std::optional<Failure> parse_int(std::string_view text, std::string_view option, long long lo, long long hi,
                                 long long* out) {
  long long v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc{} || ptr != text.data() + text.size() || text.empty() || v < lo || v > hi) {
    return Failure{status::kArgumentInvalid, std::string(status::kArgumentInvalid) + ": " + std::string(option) +
                                                 " = " + json_string(text) + " must be an integer in [" +
                                                 std::to_string(lo) + ", " + std::to_string(hi) + "]."};
  }
  *out = v;
  return std::nullopt;
}

int report(const Failure& f, int exit_status) {
  std::string line = f.message;
  for (char& c : line) {
    c = (c == '\n' || c == '\r') ? ' ' : c;  // the contract is one line on stderr
  }
  std::printf("{\"status\": %s, \"message\": %s}\n", json_string(f.status).c_str(), json_string(line).c_str());
  std::fprintf(stderr, "%s\n", line.c_str());
  return exit_status;
}

std::string format_float(float v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", static_cast<double>(v));
  return buffer;
}

std::string json_string(std::string_view s) {
  return nlohmann::json(std::string(s)).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::optional<int> parse_command(std::string_view command, std::span<const std::string_view> args,
                                 std::span<const OptionSpec> specs, std::string_view summary, ParsedOptions* out) {
  if (auto f = parse_options(command, args, specs, out)) return report(*f);
  if (out->help) {
    print_usage(command, summary, specs);
    return kExitOk;
  }
  return std::nullopt;
}

int run_command(std::string_view command, std::span<const std::string_view> args, std::span<const OptionSpec> specs,
                std::string_view summary, int (*body)(const ParsedOptions&)) {
  ParsedOptions options;
  if (const auto done = parse_command(command, args, specs, summary, &options)) return *done;
  return body(options);
}

std::optional<Failure> load_case(const ParsedOptions& options, VehicleFile* file, VelocityBox* velocity) {
  return load_case(std::string(*options.get("config")), *options.get("v"), *options.get("w"), file, velocity);
}

}  // namespace sams::cli
