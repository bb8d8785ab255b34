// SPDX-License-Identifier: MIT
// Writes the seed corpora: the demo vehicle on the paper's kinds of motion, and inputs at the
// edges of SPEC §3 (one ulp inside each limit), in the binary record of fuzz_input.hpp.
#include <cmath>
#include <cstdio>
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
  }
  {
    scenes::DemoVehicle demo;
    demo.arc_segments = 5;
    demo.scanner = {0.45f, 0.3f, 0.7f, -3.14159265f, 3.14159265f, 4096, 1e-6f};
    const auto bytes = fuzz::encode_zone(demo.config(), {0.5f, 0.6f, 0.8f, 1.0f});
    write(root / "sampling", "edge_corner_scanner_full_circle", bytes);
    write(root / "zone_diff", "edge_corner_scanner_full_circle", bytes);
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
