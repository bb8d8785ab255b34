// SPDX-License-Identifier: MIT
// `sams zone`: one cycle of the core on a vehicle file and a velocity box (SPEC §5).
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>

#include "cli_common.hpp"
#include "commands.hpp"
#include "config_json.hpp"
#include "sams/pipeline.hpp"
#include "svg.hpp"

namespace sams::cli {
namespace {

constexpr std::array kOptions{
    kConfigOption,
    kSpeedOption,
    kTurnRateOption,
    OptionSpec{"svg", "FILE", "also draw the case into an SVG file", false},
};

void append_pair(std::string* out, float a, float b) {
  *out += "[" + format_float(a) + ", " + format_float(b) + "]";
}

void append_points(std::string* out, std::span<const Vec2> points) {
  *out += "[";
  for (std::size_t i = 0; i < points.size(); ++i) {
    *out += i == 0 ? "" : ", ";
    append_pair(out, points[i].x, points[i].y);
  }
  *out += "]";
}

// A safe zone holds only finite numbers; a non-finite one would be a core bug, never printed.
bool all_finite(const Zone& z, std::span<const Vec2> points, std::span<const Vec2> hull) {
  bool ok = std::isfinite(z.box.s_min) && std::isfinite(z.box.s_max) && std::isfinite(z.box.alpha_min) &&
            std::isfinite(z.box.alpha_max) && std::isfinite(z.radius.q) && std::isfinite(z.radius.q_a) &&
            std::isfinite(z.radius.q_b) && std::isfinite(z.radius.q_num);
  for (const auto span : {points, hull}) {
    for (const Vec2& p : span) {
      ok = ok && std::isfinite(p.x) && std::isfinite(p.y);
    }
  }
  return ok;
}

constexpr std::string_view kSummary =
    "Computes the braking safety zone of the vehicle for the velocity box (steps 1*-3*) and\n"
    "prints {\"status\": \"safe\", \"s\", \"alpha\", \"points\", \"buffer_radius\", \"buffer_parts\",\n"
    "\"hull\", \"scan\" (with a scanner)}. Exit 0 only when safe; 2 on any bad input.";

}  // namespace

/// The command once its options are read.
static int zone_main(const ParsedOptions& opt) {
  VelocityBox velocity;
  VehicleFile file;
  if (auto f = load_case(opt, &file, &velocity)) return report(*f);
  // Vehicle (~100 kB) and ZoneStorage (~1.5 MB) are too large for the stack.
  const auto vehicle = std::make_unique<Vehicle>();
  Diagnostic d;
  if (prepare_vehicle(file.view(), vehicle.get(), &d) != Status::safe) {
    return report(core_failure(d));
  }
  const auto storage = std::make_unique<ZoneStorage>();
  const ZoneBuffers buffers = storage->buffers();
  Zone zone;
  if (compute_zone(*vehicle, velocity, buffers, &zone, &d) != Status::safe) {
    return report(core_failure(d));
  }
  const auto points = std::span<const Vec2>(buffers.points).first(static_cast<std::size_t>(zone.point_count));
  const auto hull = std::span<const Vec2>(buffers.hull).first(static_cast<std::size_t>(zone.hull_count));
  const auto scan = std::span<const std::int32_t>(buffers.scan).first(static_cast<std::size_t>(zone.scan_count));
  if (!all_finite(zone, points, hull)) {
    return report(Failure{status::kOutputNotFinite,
                          "output_not_finite: the core returned safe with a non-finite output (a core bug)."},
                  kExitInternal);
  }
  if (const std::string* svg = opt.get("svg")) {
    const ZoneDrawing drawing{&file, "sams zone --config " + *opt.get("config") + " --v " + *opt.get("v") +
                                         " --w " + *opt.get("w"),
                              zone.box, zone.radius.q, points, hull, scan};
    if (auto f = write_zone_svg(*svg, drawing)) {
      return report(*f);
    }
  }
  std::string out = "{\"status\": \"safe\", \"s\": ";
  append_pair(&out, zone.box.s_min, zone.box.s_max);
  out += ", \"alpha\": ";
  append_pair(&out, zone.box.alpha_min, zone.box.alpha_max);
  out += ", \"points\": ";
  append_points(&out, points);
  out += ", \"buffer_radius\": " + format_float(zone.radius.q);
  out += ", \"buffer_parts\": {\"q_a\": " + format_float(zone.radius.q_a) + ", \"q_b\": " +
         format_float(zone.radius.q_b) + ", \"q_num\": " + format_float(zone.radius.q_num) + "}";
  out += ", \"hull\": ";
  append_points(&out, hull);
  if (vehicle->has_scanner) {
    out += ", \"scan\": [";
    for (std::size_t j = 0; j < scan.size(); ++j) {
      out += (j == 0 ? "" : ", ") + std::to_string(scan[j]);
    }
    out += "]";
  }
  out += "}\n";
  std::fputs(out.c_str(), stdout);
  return kExitOk;
}

int run_zone(Args args) { return run_command("zone", args, kOptions, kSummary, zone_main); }

}  // namespace sams::cli
