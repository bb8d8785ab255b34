// SPDX-License-Identifier: MIT
// `sams simulate`: the paper's §6.2 braking simulator on a simulator vehicle file, or on a zone
// vehicle file with `physics` (SPEC §5): the simulated stop from (V, W) without latency, the
// straight braking table the simulator measures, and BM(V, W) of the float32 core from that table
// with latency 0.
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
#include "reference/sim_from_config.hpp"
#include "reference/simulator.hpp"
#include "sams/vehicle.hpp"

#include <nlohmann/json.hpp>

namespace sams::cli {
namespace {

constexpr std::array kOptions{
    OptionSpec{"vehicle", "FILE", "simulator vehicle file (JSON, SPEC §5), e.g. scenes/sim_demo.json, or a zone vehicle file with physics", true},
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

/// A zone vehicle file: it has "braking" or "physics", which a simulator file never has (a
/// simulator file with a stray zone field such as "latency" stays one, refused for that field). A
/// file that is no JSON object is left to the simulator's reader, which names the problem.
bool is_zone_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    return false;
  }
  std::string text;
  char chunk[65536];
  std::size_t got = 0;
  while ((got = std::fread(chunk, 1, sizeof chunk, f)) > 0 && text.size() <= kMaxFileBytes) {
    text.append(chunk, got);
  }
  std::fclose(f);
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  return j.is_object() && (j.contains("braking") || j.contains("physics"));
}

/// The simulator's vehicle of a zone vehicle file: read and judged as `sams zone` reads and judges
/// it (the core's domain, physics included), then mapped by sim::sim_vehicle_of.
std::optional<Failure> load_zone_vehicle(const std::string& path, sim::SimVehicle* out) {
  VehicleFile file;
  if (auto f = load_vehicle_file(path, &file)) {
    return f;
  }
  if (!file.has_physics) {
    const char* st = status::kFieldMissing;
    return Failure{st, std::string(st) + ": " + json_string(path) +
                           ": the vehicle configuration has no field \"physics\", which sams simulate needs for a zone "
                           "vehicle file (the mass and the brakes)."};
  }
  Diagnostic why;
  if (validate_vehicle(file.view(), &why) != Status::safe) {
    return core_failure(why);
  }
  *out = sim::sim_vehicle_of(file.view());
  return std::nullopt;
}

constexpr std::string_view kSummary =
    "Brakes the simulator vehicle (paper §6.2: curvature kept, A2; torques about the instantaneous\n"
    "centre (0, V/W); brakes coulomb F = c, proportional F = c w, power F = c / max(w, 0.01 m/s),\n"
    "viscous F = c w^2 at the brake point's speed w) and prints\n"
    "{\"stop\": [s, alpha], \"table\": [[v, s], ...], \"bm\": [s, alpha]}: the simulated stop without\n"
    "latency (double, 17 digits), the straight braking table measured in the simulator at the --table\n"
    "speeds (float32 as given to the core: s rounded up), and BM(V, W) of the float32 core\n"
    "(sams::braking_model) from that table with latency 0 (9 digits). V and W are rounded to float32\n"
    "for both. A zone vehicle file with physics is braked with its mass, brakes, inertia and centroid\n"
    "(v_max = its table's last speed), after the checks of `sams zone`.\n"
    "Exit 0 on success, 2 on bad input (also when the core rejects the table or (V, W)).";

}  // namespace

/// The command once its options are read.
static int simulate_main(const ParsedOptions& opt) {
  float v = 0, w = 0;
  if (auto f = parse_float(*opt.get("v"), "--v", &v)) return report(*f);
  if (auto f = parse_float(*opt.get("w"), "--w", &w)) return report(*f);
  sim::SimVehicle vehicle;
  const std::string& path = *opt.get("vehicle");
  if (is_zone_file(path)) {
    if (auto f = load_zone_vehicle(path, &vehicle)) return report(*f);
  } else if (auto e = sim::load_vehicle_file(path, &vehicle)) {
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

int run_simulate(Args args) { return run_command("simulate", args, kOptions, kSummary, simulate_main); }

}  // namespace sams::cli
