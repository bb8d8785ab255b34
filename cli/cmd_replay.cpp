// SPDX-License-Identifier: MIT
// `sams replay FILE`: a saved counterexample (property case, reference Input or fuzz zone record)
// through every check (replay_checks.hpp); exit 1 while any check fails (SPEC §5).
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "replay_case.hpp"
#include "replay_checks.hpp"

namespace sams::cli {
namespace {

constexpr const char* kUsage =
    "usage: sams replay FILE\n\n"
    "Re-runs a saved counterexample through every check and prints one JSON object\n"
    "{\"file\", \"format\", \"status\", \"domain\", \"checks\": [{\"id\", \"verdict\", \"detail\"}, ...], \"failing\"},\n"
    "and one line per failing check on stderr. FILE is detected by content:\n"
    "  - a property case (corpus/regressions/properties/*.json): SPEC §5 fields + \"velocity\" + \"property\"\n"
    "  - a reference Input ({\"name\", \"config\", \"v\", \"w\"}, reference/inputs.hpp)\n"
    "  - a fuzz zone record (binary, fuzz/fuzz_input.hpp decode_zone), e.g. corpus/zone_diff/demo_curve\n"
    "Checks: domain (SPEC §3 restated), IN-1, OVF-1, DET-1, BM-1, BM-2, SZ-1, SZ-2, SZ-3, SC-1, HULL,\n"
    "NUM-1, NUM-2 (verdict pass, fail or not-run). Exit 0 when every check passes, 1 while one fails,\n"
    "2 when FILE is malformed.\n\n"
    "options:\n"
    "  -h, --help             print this help and exit\n\n"
    "Test hook: SAMS_REPLAY_BREAK=q_half halves q of the float32 zone before the checks (the tests use\n"
    "it to prove that replay catches a broken zone; the JSON then has \"test_hook\": \"q_half\").\n";

/// "SZ2_intervalZone..." -> "SZ-2", "HULL_..." -> "HULL".
std::string requirement_of(const std::string& property) {
  const std::string prefix = property.substr(0, property.find('_'));
  std::size_t digits = prefix.size();
  while (digits > 0 && std::isdigit(static_cast<unsigned char>(prefix[digits - 1]))) --digits;
  if (digits == 0 || digits == prefix.size()) return prefix;
  return prefix.substr(0, digits) + "-" + prefix.substr(digits);
}

nlohmann::ordered_json number(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

}  // namespace

int run_replay(std::span<const std::string_view> args) {
  for (const std::string_view a : args) {
    if (a == "-h" || a == "--help") {
      std::fputs(kUsage, stdout);
      return kExitOk;
    }
  }
  const std::string see = "; see 'sams replay --help'.";
  if (args.empty()) {
    return report(Failure{status::kOptionMissing,
                          std::string(status::kOptionMissing) + ": sams replay: a case FILE is required" + see});
  }
  if (args.size() > 1 || args[0].substr(0, 2) == "--") {
    const std::string_view extra = args.size() > 1 ? args[1] : args[0];
    return report(Failure{status::kOptionUnknown, std::string(status::kOptionUnknown) +
                                                      ": sams replay: unexpected argument " + json_string(extra) +
                                                      " (exactly one FILE)" + see});
  }
  ReplayOptions options;
  const char* hook = std::getenv("SAMS_REPLAY_BREAK");
  if (hook != nullptr && *hook != '\0') {
    if (std::string_view(hook) != "q_half") {
      return report(Failure{status::kArgumentInvalid, std::string(status::kArgumentInvalid) +
                                                          ": sams replay: SAMS_REPLAY_BREAK = " + json_string(hook) +
                                                          " is not a test hook (known: q_half)."});
    }
    options.break_q_half = true;
  }
  const std::string path(args[0]);
  ReplayCase c;
  if (auto f = load_replay_case(path, &c)) {
    return report(*f);
  }
  const ReplayResult r = run_replay_checks(c.config(), c.box, options);

  using json = nlohmann::ordered_json;
  json j;
  j["file"] = path;
  j["format"] = c.format;
  if (c.format == "property") {
    j["property"] = c.name;
    const std::string req = requirement_of(c.name);
    j["requirement"] = req;
    bool rechecked = false;
    for (const ReplayCheck& check : r.checks) rechecked = rechecked || check.id == req;
    j["requirement_rechecked"] = rechecked;
  } else if (c.format == "reference_input") {
    j["name"] = c.name;
  } else {
    j["bytes"] = c.bytes;
  }
  if (!c.note.empty()) j["note"] = c.note;
  if (options.break_q_half) j["test_hook"] = "q_half";
  j["status"] = r.status;
  if (!r.reference_status.empty()) j["reference_status"] = r.reference_status;
  j["domain"] = {{"verdict", r.domain.verdict},
                 {"broken", r.domain.broken},
                 {"borderline", r.domain.borderline},
                 {"not_evaluated", r.domain.not_evaluated}};
  json checks = json::array();
  for (const ReplayCheck& check : r.checks) {
    json e = {{"id", check.id}, {"verdict", check.verdict}, {"detail", check.detail}};
    if (check.worst) e["worst"] = number(*check.worst);
    checks.push_back(std::move(e));
  }
  j["checks"] = std::move(checks);
  const std::vector<std::string> failing = r.failing();
  j["failing"] = failing;
  const std::string out = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  std::fputs(out.c_str(), stdout);
  for (const ReplayCheck& check : r.checks) {
    if (check.verdict == "fail") {
      std::string line = "sams replay: " + path + ": " + check.id + " fails: " + check.detail + ".";
      for (char& ch : line) ch = (ch == '\n' || ch == '\r') ? ' ' : ch;
      std::fprintf(stderr, "%s\n", line.c_str());
    }
  }
  return failing.empty() ? kExitOk : kExitCheckFailed;
}

}  // namespace sams::cli
