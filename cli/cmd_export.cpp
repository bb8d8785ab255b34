// SPDX-License-Identifier: MIT
// `sams export`: one zone per (v band x w band), computed by the core, written as a Nav2
// collision-monitor parameter file (a VelocityPolygon whose sub-polygons contain their band's
// zone, EXP-1) or as scanner field sets (the step-3* scan per band, CSV).
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "export_bands.hpp"
#include "export_polygon.hpp"

namespace sams::cli {
namespace {

constexpr std::array kOptions{
    OptionSpec{"format", "nav2|csv", "nav2: collision-monitor parameter YAML; csv: the scan per band (field sets)", true},
    kConfigOption,
    OptionSpec{"v-bands", "A:B,B:C,...", "speed bands in m/s, e.g. 0:0.5,0.5:1", true},
    OptionSpec{"w-bands", "C:D,D:E,...", "turn-rate bands in rad/s, e.g. -1:-0.2,-0.2:0.2,0.2:1", true},
    OptionSpec{"max-excess", "M", "nav2: the largest distance of a polygon from its zone, in m (default 0.01)", false},
    OptionSpec{"out", "FILE", "write to FILE instead of standard output", false},
};

constexpr std::string_view kSummary =
    "Computes the zone of every (v band x w band) with the core and writes them for the tools an\n"
    "AGV runs: --format nav2 a Nav2 collision monitor parameter file whose velocity_polygon\n"
    "sub-polygons each contain their band's zone A(W; q) within --max-excess (EXP-1); --format csv\n"
    "the laser-scan form per band (sector angles in the scanner frame, distances in m).\n"
    "Exit 0 on success; 2 on bad input or a band outside the domain (named).\n"
    "Test hook: SAMS_EXPORT_BREAK=chords writes the hull of W instead (the arcs replaced by chords, q\n"
    "ignored), so that the tests can show the EXP-1 judge failing on a broken exporter.";

// Exactly the float the core used: Nav2 reads a double, and %.17g of a float reads back as that float.
std::string exact(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// 12 significant digits: the exporter's margin (1e-9 of the scale) covers this rounding.
std::string coordinate(long double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", static_cast<double>(v));
  return buf;
}

std::string band_name(std::size_t iv, std::size_t iw) {
  return "v" + std::to_string(iv) + "_w" + std::to_string(iw);
}

struct Bands {
  std::vector<Band> v, w;
};

std::optional<Failure> write_nav2(const BandZones& zones, const Bands& bands, double max_excess, bool break_chords,
                                  const std::string& command, std::string* out) {
  std::string names;
  std::string subs;
  long double largest = 0;
  for (std::size_t iv = 0; iv < bands.v.size(); ++iv) {
    for (std::size_t iw = 0; iw < bands.w.size(); ++iw) {
      BandZone zone;
      if (auto f = zones.zone(bands.v[iv], bands.w[iw], &zone)) {
        return f;
      }
      ExportPolygon poly;
      if (auto bad = outward_polygon(zone.hull, zone.q, max_excess, &poly)) {
        return Failure{status::kArgumentInvalid, std::string(status::kArgumentInvalid) + ": " + *bad + "."};
      }
      if (break_chords) {
        poly.points.clear();
        for (const Vec2& p : zone.hull) {
          poly.points.push_back(oracle::P2{p.x, p.y});
        }
      }
      largest = std::max(largest, poly.excess);
      const std::string name = band_name(iv, iw);
      names += (names.empty() ? "\"" : ", \"") + name + "\"";
      subs += "      " + name + ":  # v " + bands.v[iv].text + " m/s, w " + bands.w[iw].text + " rad/s, q = " +
              format_float(zone.q) + " m\n        points: \"[";
      for (std::size_t i = 0; i < poly.points.size(); ++i) {
        subs += (i == 0 ? "[" : ", [") + coordinate(poly.points[i].x) + ", " + coordinate(poly.points[i].y) + "]";
      }
      subs += "]\"\n";
      subs += "        linear_min: " + exact(bands.v[iv].lo) + "\n        linear_max: " + exact(bands.v[iv].hi) +
              "\n        theta_min: " + exact(bands.w[iw].lo) + "\n        theta_max: " + exact(bands.w[iw].hi) + "\n";
    }
  }
  *out = "# Written by: " + command + "\n"
         "# Each sub-polygon contains the SAMS safety zone A(W; q) of its velocity band (EXP-1), in the\n"
         "# vehicle frame C0 (x forward, y left, origin at the reference point), and lies within " +
         coordinate(largest) + " m of it.\n"
         "# Nav2 uses the first sub-polygon whose band holds the commanded (x, tw); a velocity outside\n"
         "# every band gets no polygon, so cover the whole range the robot can command.\n"
         "collision_monitor:\n"
         "  ros__parameters:\n"
         "    base_frame_id: \"base_footprint\"\n"
         "    odom_frame_id: \"odom\"\n"
         "    cmd_vel_in_topic: \"cmd_vel_smoothed\"\n"
         "    cmd_vel_out_topic: \"cmd_vel\"\n"
         "    state_topic: \"collision_monitor_state\"\n"
         "    polygons: [\"SamsZone\"]\n"
         "    SamsZone:\n"
         "      type: \"velocity_polygon\"\n"
         "      action_type: \"stop\"\n"
         "      min_points: 1\n"
         "      visualize: True\n"
         "      enabled: True\n"
         "      polygon_pub_topic: \"sams_zone\"\n"
         "      holonomic: false\n"
         "      velocity_polygons: [" + names + "]\n" + subs +
         "    observation_sources: [\"scan\"]\n"
         "    scan:\n"
         "      type: \"scan\"\n"
         "      topic: \"scan\"\n";
  return std::nullopt;
}

std::optional<Failure> write_csv(const BandZones& zones, const Bands& bands, std::string* out) {
  const Vehicle& vehicle = zones.vehicle();
  if (!vehicle.has_scanner) {
    return Failure{status::kArgumentInvalid, std::string(status::kArgumentInvalid) +
                                                 ": --format csv needs a scanner in the vehicle file (it writes the scan)."};
  }
  const ScannerConfig& s = vehicle.scanner.config;
  const double delta = (static_cast<double>(s.fov_max) - static_cast<double>(s.fov_min)) / s.sectors;
  *out = "band,v_min,v_max,w_min,w_max,sector,angle_start,angle_end,d,distance\n";
  for (std::size_t iv = 0; iv < bands.v.size(); ++iv) {
    for (std::size_t iw = 0; iw < bands.w.size(); ++iw) {
      BandZone zone;
      if (auto f = zones.zone(bands.v[iv], bands.w[iw], &zone)) {
        return f;
      }
      const std::string head = band_name(iv, iw) + "," + exact(bands.v[iv].lo) + "," + exact(bands.v[iv].hi) + "," +
                               exact(bands.w[iw].lo) + "," + exact(bands.w[iw].hi) + ",";
      for (std::size_t j = 0; j < zone.scan.size(); ++j) {
        const double a0 = static_cast<double>(s.fov_min) + static_cast<double>(j) * delta;
        *out += head + std::to_string(j) + "," + coordinate(a0) + "," + coordinate(a0 + delta) + "," + std::to_string(zone.scan[j]) + "," +
                coordinate(static_cast<long double>(zone.scan[j]) * static_cast<long double>(s.unit)) + "\n";
      }
    }
  }
  return std::nullopt;
}

}  // namespace

/// The command once its options are read.
static int export_main(const ParsedOptions& opt) {
  const std::string& format = *opt.get("format");
  if (format != "nav2" && format != "csv") {
    return report(Failure{status::kArgumentInvalid, std::string(status::kArgumentInvalid) + ": --format = " +
                                                        json_string(format) + " must be nav2 or csv."});
  }
  double max_excess = 0.01;
  if (const std::string* text = opt.get("max-excess")) {
    float value = 0;
    float unused = 0;
    // One number, read as the lower end of "M:M" so that the float32 rules of the intervals apply.
    if (auto f = parse_interval(*text + ":" + *text, "--max-excess", &value, &unused)) {
      return report(*f);
    }
    max_excess = value;
    if (!(max_excess >= kMinExportExcess)) {
      return report(Failure{status::kArgumentInvalid, std::string(status::kArgumentInvalid) +
                                                          ": --max-excess = " + *text + " must be at least 1e-6 m."});
    }
  }
  const char* hook = std::getenv("SAMS_EXPORT_BREAK");
  const bool break_chords = hook != nullptr && *hook != '\0';
  if (break_chords && std::string_view(hook) != "chords") {
    return report(Failure{status::kArgumentInvalid, std::string(status::kArgumentInvalid) + ": SAMS_EXPORT_BREAK = " +
                                                        json_string(hook) + " is not a test hook (known: chords)."});
  }
  Bands bands;
  if (auto f = parse_bands(*opt.get("v-bands"), "--v-bands", &bands.v)) {
    return report(*f);
  }
  if (auto f = parse_bands(*opt.get("w-bands"), "--w-bands", &bands.w)) {
    return report(*f);
  }
  VehicleFile file;
  if (auto f = load_vehicle_file(*opt.get("config"), &file)) {
    return report(*f);
  }
  BandZones zones;
  if (auto f = zones.prepare(file)) {
    return report(*f);
  }
  std::string command = "sams export --format " + format + " --config " + *opt.get("config") + " --v-bands " +
                        *opt.get("v-bands") + " --w-bands " + *opt.get("w-bands");
  if (const std::string* text = opt.get("max-excess")) {
    command += " --max-excess " + *text;
  }
  std::string text;
  if (auto f = format == "nav2" ? write_nav2(zones, bands, max_excess, break_chords, command, &text) : write_csv(zones, bands, &text)) {
    return report(*f);
  }
  if (const std::string* path = opt.get("out")) {
    std::ofstream file_out(*path, std::ios::binary);
    file_out << text;
    file_out.close();
    if (!file_out) {
      return report(Failure{status::kOutputUnwritable,
                            std::string(status::kOutputUnwritable) + ": --out " + json_string(*path) + " could not be written."});
    }
    return kExitOk;
  }
  std::fputs(text.c_str(), stdout);
  return kExitOk;
}

int run_export(Args args) { return run_command("export", args, kOptions, kSummary, export_main); }

}  // namespace sams::cli
