// SPDX-License-Identifier: MIT
// `sams simulate`: the paper's §6.2 braking simulator on a simulator vehicle file (SPEC §5):
// the simulated stop from (V, W) without latency, the straight braking table the simulator
// measures, and BM(V, W) of the float32 core from that table with latency 0.
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"
#include "config_json.hpp"
#include "reference/simulator.hpp"

namespace sams::cli {
namespace {

constexpr std::array kOptions{
    OptionSpec{"vehicle", "FILE", "simulator vehicle file (JSON, SPEC §5), e.g. scenes/sim_demo.json", true},
    OptionSpec{"v", "V", "speed in m/s at which braking starts, e.g. 2.0", true},
    OptionSpec{"w", "W", "turn rate in rad/s at which braking starts, e.g. 0.5", true},
    OptionSpec{"table", "V1,V2,...", "speeds of the measured straight braking table (default v_max/2,v_max)", false},
};

std::string format_double(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

/// One decimal number, finite and within the float32 range; rounded to float32.
std::optional<Failure> parse_float(std::string_view text, const std::string& option, float* out) {
  double v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec == std::errc::invalid_argument || ptr != text.data() + text.size()) {
    return Failure{status::kArgumentInvalid, std::string(status::kArgumentInvalid) + ": " + option + " = " +
                                                 json_string(text) + " is not a decimal number."};
  }
  if (ec == std::errc::result_out_of_range || !std::isfinite(v) || std::fabs(v) > std::numeric_limits<float>::max()) {
    return Failure{status::kArgumentNotFloat32, std::string(status::kArgumentNotFloat32) + ": " + option + " = " +
                                                    json_string(text) + " is beyond the float32 range of +/-3.40282347e+38."};
  }
  *out = static_cast<float>(v);
  return std::nullopt;
}

Failure sim_failure(sim::SimStatus st, const std::string& what) {
  const std::string name = sim::sim_status_name(st);
  std::string why;
  switch (st) {
    case sim::SimStatus::never_stops:
      why = "no coulomb, proportional or power brake has a lever about the centre of rotation, so the vehicle "
            "never comes to rest (viscous braking alone gives a logarithmically diverging distance)";
      break;
    case sim::SimStatus::not_converged: why = "step halving did not reach 1e-10 m within 2^22 steps"; break;
    default: why = "the vehicle cannot be simulated"; break;
  }
  return Failure{name, name + ": sams simulate: " + what + ": " + why + "."};
}

constexpr std::string_view kSummary =
    "Brakes the simulator vehicle (paper §6.2: curvature kept, A2; torques about the instantaneous\n"
    "centre (0, V/W); brakes coulomb F = c, proportional F = c w, power F = c / max(w, 0.01 m/s),\n"
    "viscous F = c w^2 at the brake point's speed w) and prints\n"
    "{\"stop\": [s, alpha], \"table\": [[v, s], ...], \"bm\": [s, alpha]}: the simulated stop without\n"
    "latency (double, 17 digits), the straight braking table measured in the simulator at the --table\n"
    "speeds (float32 as given to the core: s rounded up), and BM(V, W) of the float32 core\n"
    "(sams::braking_model) from that table with latency 0 (9 digits). V and W are rounded to float32\n"
    "for both. Exit 0 on success, 2 on bad input (also when the core rejects the table or (V, W)).";

}  // namespace

int run_simulate(std::span<const std::string_view> args) {
  ParsedOptions opt;
  if (const auto done = parse_command("simulate", args, kOptions, kSummary, &opt)) {
    return *done;
  }
  float v = 0, w = 0;
  if (auto f = parse_float(*opt.get("v"), "--v", &v)) return report(*f);
  if (auto f = parse_float(*opt.get("w"), "--w", &w)) return report(*f);
  sim::SimVehicle vehicle;
  if (auto e = sim::load_vehicle_file(*opt.get("vehicle"), &vehicle)) {
    return report(Failure{e->status, e->message});
  }
  std::vector<double> speeds = sim::default_table_speeds(vehicle);
  if (const std::string* table = opt.get("table")) {
    speeds.clear();
    std::string_view rest = *table;
    while (true) {
      const std::size_t comma = rest.find(',');
      float speed = 0;
      const std::string which = "--table entry " + std::to_string(speeds.size());
      if (auto f = parse_float(rest.substr(0, comma), which, &speed)) return report(*f);
      speeds.push_back(speed);
      if (comma == std::string_view::npos) break;
      rest.remove_prefix(comma + 1);
    }
    if (speeds.size() > static_cast<std::size_t>(kMaxMeasurements)) {
      return report(Failure{status_name(Status::braking_table_too_large),
                            std::string(status_name(Status::braking_table_too_large)) + ": --table has " +
                                std::to_string(speeds.size()) + " speeds; the core takes at most " +
                                std::to_string(kMaxMeasurements) + "."});
    }
    for (std::size_t j = 0; j < speeds.size(); ++j) {
      // A test track cannot brake from a standstill or backwards: the core would reject the table
      // anyway (braking_speed_not_positive / braking_speeds_not_increasing), but only after the
      // simulator had been asked to measure it.
      if (!(speeds[j] > 0)) {
        Diagnostic d{Status::braking_speed_not_positive, "braking", static_cast<std::int32_t>(j), "v", speeds[j], 0.0};
        return report(core_failure(d));
      }
    }
  }
  const sim::MeasuredTable table = sim::measure_table(vehicle, speeds);
  if (table.status != sim::SimStatus::ok) {
    return report(sim_failure(table.status, "measuring the straight braking table"));
  }
  const sim::CoreBm bm = sim::core_braking_model(vehicle, table.core, v, w);
  if (bm.status != Status::safe) {
    return report(core_failure(bm.diagnostic));
  }
  const sim::StopResult stop = sim::simulate_stop(vehicle, v, w);
  if (stop.status != sim::SimStatus::ok) {
    return report(sim_failure(stop.status, "braking from (" + format_float(v) + ", " + format_float(w) + ")"));
  }
  std::string out = "{\"stop\": [" + format_double(stop.s) + ", " + format_double(stop.alpha) + "], \"table\": [";
  for (std::size_t j = 0; j < table.core.size(); ++j) {
    out += (j ? ", [" : "[") + format_float(table.core[j].v) + ", " + format_float(table.core[j].s) + "]";
  }
  out += "], \"bm\": [" + format_float(bm.point.s) + ", " + format_float(bm.point.alpha) + "]}\n";
  std::fputs(out.c_str(), stdout);
  return kExitOk;
}

}  // namespace sams::cli
