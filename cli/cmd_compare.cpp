// SPDX-License-Identifier: MIT
// `sams compare`: the float32 core against the MPFR reference on one input (NUM-1, NUM-2; SPEC §5).
#include <array>
#include <cstdio>

#include "cli_common.hpp"
#include "commands.hpp"
#include "config_json.hpp"
#include "judge/num1.hpp"
#include "reference/reference.hpp"

namespace sams::cli {
namespace {

constexpr std::array kOptions{kConfigOption, kSpeedOption, kTurnRateOption};

constexpr std::string_view kSummary =
    "Runs the float32 core and the same algorithm in MPFR (30 digits) on one input and prints one\n"
    "JSON object: both statuses, the bounds, every scalar output (s_min, s_max, alpha_min, alpha_max,\n"
    "q) with its f32 and reference values and normalised error (1.0 = at the bound), the normalised\n"
    "error of every W_k ([x, y]), every d_j's distance in units from the exact scan of the float32\n"
    "zone, the worst, \"num1_holds\" and \"num2\" (the reference zone without q_num inside the float\n"
    "zone). Exit 0 when NUM-1 holds, 1 when it fails, 2 on bad input (as 'sams zone'; also when the\n"
    "core rejects the input).";

}  // namespace

/// The command once its options are read.
static int compare_main(const ParsedOptions& opt) {
  VelocityBox velocity;
  VehicleFile file;
  if (auto f = load_case(opt, &file, &velocity)) return report(*f);
  const VehicleConfig config = file.view();
  const reference::ReferenceZone<float> f32 = reference::core_zone_f32(config, velocity);
  if (f32.status != Status::safe) {
    return report(core_failure(f32.diagnostic));  // the input is outside SPEC §3: bad input, as for zone
  }
  const judge::Comparison c = judge::compare_zones(f32, reference::reference_zone_mpfr(config, velocity), config);
  const std::string out = judge::comparison_json(c) + "\n";
  std::fputs(out.c_str(), stdout);
  return c.num1_holds ? kExitOk : kExitCheckFailed;
}

int run_compare(Args args) { return run_command("compare", args, kOptions, kSummary, compare_main); }

}  // namespace sams::cli
