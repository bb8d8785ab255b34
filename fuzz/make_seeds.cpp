// SPDX-License-Identifier: MIT
// Writes the seed corpora: the demo vehicle on the paper's kinds of motion, and inputs at the
// edges of SPEC §3 (one ulp inside each limit), in the binary record of fuzz_input.hpp; for
// config_json, vehicle files (scenes/demo.json and variants). Existing files of the same name
// are overwritten with the same content; nothing else in corpus/ is touched.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "fuzz/fuzz_input.hpp"
#include "scenes/demo_vehicle.hpp"

namespace {

void write(const std::filesystem::path& dir, const std::string& name, const std::vector<std::uint8_t>& bytes) {
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                                     static_cast<std::streamsize>(bytes.size()));
}

}  // namespace

int main(int argc, char** argv) {
  using namespace sams;
  const std::filesystem::path root = argc > 1 ? argv[1] : "corpus";
  struct Case {
    const char* name;
    VelocityBox box;
  };
  const Case boxes[] = {
      {"straight", {1.9f, 2.1f, -0.05f, 0.05f}}, {"curve", scenes::demo_velocity_box()},
      {"spin", {-0.02f, 0.02f, 1.0f, 1.2f}},     {"reverse", {-1.0f, -0.8f, -0.1f, 0.1f}},
      {"standstill", {0.0f, 0.0f, 0.0f, 0.0f}},  {"wide", {-2.0f, 2.5f, -1.5f, 1.5f}},
  };
  for (const Case& c : boxes) {
    scenes::DemoVehicle demo;
    const auto bytes = fuzz::encode_zone(demo.config(), c.box);
    write(root / "braking", std::string("demo_") + c.name, bytes);
    write(root / "sampling", std::string("demo_") + c.name, bytes);
    write(root / "zone_diff", std::string("demo_") + c.name, bytes);
    write(root / "zone_diff_mpfr", std::string("demo_") + c.name, bytes);
  }
  // Domain edges: v_m = 30 with u = 1.5 v_m just inside; latency 10; L = 5 and 64; one and
  // sixteen measurements; a scanner on a footprint corner; the full circle of view.
  {
    scenes::DemoVehicle demo;
    demo.braking = {{30.0f, 120.0f}};
    demo.latency = 10.0f;
    const auto bytes = fuzz::encode_zone(demo.config(), {29.0f, 30.0f, -0.5f, 0.5f});
    write(root / "braking", "edge_fast_one_measurement", bytes);
  }
  {
    scenes::DemoVehicle demo;
    demo.braking.clear();
    for (int j = 1; j <= 16; ++j) {
      const float v = 0.25f * static_cast<float>(j);
      demo.braking.push_back({v, 0.2f * v * v + 0.05f * v});
    }
    demo.arc_segments = 64;
    const auto bytes = fuzz::encode_zone(demo.config(), {-1.0f, 4.0f, -2.0f, 2.0f});
    write(root / "braking", "edge_sixteen_measurements", bytes);
    write(root / "zone_diff", "edge_sixteen_measurements", bytes);
    write(root / "zone_diff_mpfr", "edge_sixteen_measurements", bytes);
  }
  {
    scenes::DemoVehicle demo;
    demo.arc_segments = 5;
    demo.scanner = {0.45f, 0.3f, 0.7f, -3.14159265f, 3.14159265f, 4096, 1e-6f};
    const auto bytes = fuzz::encode_zone(demo.config(), {0.5f, 0.6f, 0.8f, 1.0f});
    write(root / "sampling", "edge_corner_scanner_full_circle", bytes);
    write(root / "zone_diff", "edge_corner_scanner_full_circle", bytes);
    write(root / "zone_diff_mpfr", "edge_corner_scanner_full_circle", bytes);
  }
  // Zone seeds beyond the demo: a regular 64-gon at L = 64 (the largest zone), a one-point and a
  // two-point footprint, u just inside 1.5 v_m, |alpha| / L near pi/2, heading range near 2 pi,
  // a short buffer (flags bit 1) for the capacity rules.
  {
    scenes::DemoVehicle big = scenes::demo_with_regular_polygon(64);
    big.arc_segments = 64;
    const auto bytes = fuzz::encode_zone(big.config(), scenes::demo_velocity_box());
    write(root / "zone_diff", "edge_64_points_64_segments", bytes);
    write(root / "sampling", "edge_64_points_64_segments", bytes);
  }
  for (const int n : {1, 2}) {
    scenes::DemoVehicle small = scenes::demo_with_regular_polygon(n);
    const auto bytes = fuzz::encode_zone(small.config(), {0.5f, 1.0f, -0.5f, 0.5f});
    write(root / "zone_diff", "edge_footprint_" + std::to_string(n) + "_points", bytes);
    write(root / "sampling", "edge_footprint_" + std::to_string(n) + "_points", bytes);
  }
  {
    scenes::DemoVehicle demo;  // v_m = 2.5, D = 0.5408: u = 3.74 <= 3.75 at v = 3.7, w = 1
    const auto bytes = fuzz::encode_zone(demo.config(), {3.6f, 3.7f, 0.5f, 1.0f});
    write(root / "zone_diff", "edge_u_near_extrapolation_limit", bytes);
  }
  {
    scenes::DemoVehicle demo;  // spin at the turn-rate limit: alpha ~ 5.5 rad, L = 5
    demo.arc_segments = 5;
    demo.latency = 0.0f;
    const auto bytes = fuzz::encode_zone(demo.config(), {0.0f, 0.0f, 5.5f, 6.5f});
    write(root / "zone_diff", "edge_fast_spin_few_segments", bytes);
  }
  {
    scenes::DemoVehicle demo;  // a heading range close to one turn: alpha = +-3.08 rad
    demo.latency = 0.75f;
    const auto bytes = fuzz::encode_zone(demo.config(), {0.0f, 0.0f, -2.9f, 2.9f});
    write(root / "zone_diff", "edge_heading_range_near_one_turn", bytes);
  }
  {
    scenes::DemoVehicle demo;
    auto bytes = fuzz::encode_zone(demo.config(), scenes::demo_velocity_box());
    bytes[fuzz::Layout::kFlags] = 1 | 2 | (2 << 2);  // scanner, one buffer short: the hull
    write(root / "zone_diff", "capacity_hull_one_short", bytes);
  }
  // Sampling: the scanner position modes of fuzz_sampling.cpp (flags bits 1-2), N and unit at
  // their limits.
  {
    scenes::DemoVehicle demo;
    const struct {
      const char* name;
      std::uint8_t mode;
      std::int32_t sectors;
      float unit;
      float fov0, fov1;
    } scans[] = {{"mode_corner", 1, 540, 0.001f, -2.35619449f, 2.35619449f},
                 {"mode_mean", 2, 540, 0.001f, -2.35619449f, 2.35619449f},
                 {"mode_midpoint", 3, 720, 0.001f, -3.14159265f, 3.14159265f},
                 {"one_sector", 0, 1, 0.001f, -2.35619449f, 2.35619449f},
                 {"unit_one_metre", 0, 4096, 1.0f, -1.0f, 1.0f},
                 {"unit_micrometre", 1, 256, 1e-6f, -0.5f, 0.5f}};
    for (const auto& sc : scans) {
      demo.scanner.sectors = sc.sectors;
      demo.scanner.unit = sc.unit;
      demo.scanner.fov_min = sc.fov0;
      demo.scanner.fov_max = sc.fov1;
      auto bytes = fuzz::encode_zone(demo.config(), scenes::demo_velocity_box());
      bytes[fuzz::Layout::kFlags] = static_cast<std::uint8_t>(1 | (sc.mode << 1));
      bytes[fuzz::Layout::kScanner] = 1;      // mode 1/3: footprint point 1
      bytes[fuzz::Layout::kScanner + 4] = 2;  // mode 3: and point 2
      write(root / "sampling", std::string("scan_") + sc.name, bytes);
    }
  }
  // config_json: the demo file and variants (no scanner, arc_segments omitted, exponents, the
  // largest table, a scanner on a corner, a minimal vehicle, two rejected files, and physics).
  {
    const char* demo_json =
        "{\n  \"shape\": [[0.45, 0.3], [-0.25, 0.3], [-0.25, -0.3], [0.45, -0.3]],\n"
        "  \"braking\": [[1.25, 0.30], [2.5, 1.05]],\n  \"latency\": 0.1,\n  \"arc_segments\": 8,\n"
        "  \"scanner\": {\"pose\": [0.4, 0.0, 0.0], \"fov\": [-2.35619449, 2.35619449], \"sectors\": 540, "
        "\"unit\": 0.001}\n}\n";
    const std::pair<const char*, std::string> files[] = {
        {"demo.json", demo_json},
        {"no_scanner.json", R"({"shape": [[0.45, 0.3], [-0.25, 0.3], [-0.25, -0.3], [0.45, -0.3]], "braking": [[1.25, 0.30], [2.5, 1.05]], "latency": 0.1, "arc_segments": 8})"},
        {"default_segments.json", R"({"shape": [[0.45, 0.3], [-0.25, 0.3], [-0.25, -0.3], [0.45, -0.3]], "braking": [[1.25, 0.30], [2.5, 1.05]], "latency": 0.1})"},
        {"exponents.json", R"({"shape": [[4.5e-1, 3E-1], [-2.5e-1, 3.0e-1], [-0.25e0, -0.3]], "braking": [[1.25e0, 3e-1], [25e-1, 1.05]], "latency": 1e-1, "arc_segments": 5, "scanner": {"pose": [4.5e-1, 3e-1, 0.7], "fov": [-3.14159265, 3.14159265], "sectors": 4096, "unit": 1e-6}})"},
        {"sixteen_measurements.json", R"({"shape": [[1, 1], [-1, 1], [-1, -1], [1, -1]], "braking": [[0.25, 0.0125], [0.5, 0.05], [0.75, 0.1125], [1, 0.2], [1.25, 0.3125], [1.5, 0.45], [1.75, 0.6125], [2, 0.8], [2.25, 1.0125], [2.5, 1.25], [2.75, 1.5125], [3, 1.8], [3.25, 2.1125], [3.5, 2.45], [3.75, 2.8125], [4, 3.2]], "latency": 10, "arc_segments": 64})"},
        {"minimal.json", R"({"shape": [[0, 0]], "braking": [[30, 1000]], "latency": 0, "scanner": {"pose": [0, 0, -3.14159265], "fov": [-1e-3, 1e-3], "sectors": 1, "unit": 1}})"},
        {"rejected_concave.json", R"({"shape": [[1, 0]], "braking": [[1, 1], [2, 1.5]], "latency": 0.1})"},
        {"rejected_scanner_outside.json", R"({"shape": [[1, 1], [-1, 1], [-1, -1]], "braking": [[1, 1]], "latency": 0.1, "scanner": {"pose": [1, -1, 0], "fov": [-1, 1], "sectors": 10, "unit": 0.01}})"},
        // physics: the demo AGV with default moments; every kind, explicit moments and the paper's BM.
        {"physics_demo.json", R"({"shape": [[0.45, 0.3], [-0.25, 0.3], [-0.25, -0.3], [0.45, -0.3]], "braking": [[1.25, 0.30], [2.5, 1.05]], "latency": 0.1, "physics": {"mass": 80.0, "brakes": [{"at": [0.0, 0.25], "kind": "coulomb", "c": 120.0}, {"at": [0.0, -0.25], "kind": "coulomb", "c": 120.0}]}})"},
        {"physics_kinds.json", R"({"shape": [[0.45, 0.3], [-0.25, 0.3], [-0.25, -0.3], [0.45, -0.3]], "braking": [[1.25, 0.30], [2.5, 1.05]], "latency": 0.1, "braking_model": "paper", "physics": {"mass": 80.0, "inertia": 12.5, "centroid": [0.05, -0.02], "brakes": [{"at": [0.1, 0.25], "kind": "proportional", "c": 40}, {"at": [0.0, -0.25], "kind": "power", "c": 200}, {"at": [-0.2, 0], "kind": "viscous", "c": 3}]}})"},
    };
    for (const auto& [name, text] : files) {
      write(root / "config_json", name, std::vector<std::uint8_t>(text.begin(), text.end()));
    }
  }
  // Hull seeds: a square with interior, collinear and duplicate points; one point; two points.
  {
    const std::vector<Vec2> pts = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5f, 0.5f}, {0.5f, 0}, {1, 1}, {0, 0}};
    std::vector<std::uint8_t> bytes(2 + 8 * pts.size());
    bytes[0] = static_cast<std::uint8_t>(pts.size());
    std::memcpy(bytes.data() + 2, pts.data(), 8 * pts.size());
    write(root / "hull", "square_interior_collinear_duplicates", bytes);
    bytes.resize(2 + 8);
    bytes[0] = 1;
    write(root / "hull", "one_point", bytes);
  }
  std::printf("seeds written under %s\n", root.c_str());
  return 0;
}
