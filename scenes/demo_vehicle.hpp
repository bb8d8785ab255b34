// SPDX-License-Identifier: MIT
// The built-in demo vehicle (SPEC §5 example), shared by the CLI, the benchmarks and the tests,
// so that a figure measured in one place means the same vehicle everywhere.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "reference/owned_config.hpp"
#include "sams/types.hpp"
#include "scenes/demo_json.hpp"  // generated in the build tree

namespace sams::scenes {

/// The demo vehicle of scenes/demo.json (through the header generated from it, scenes/CMakeLists.txt).
struct DemoVehicle : reference::OwnedConfig {
  DemoVehicle() {
    namespace j = demo_json;
    const auto f = [](double x) { return static_cast<float>(x); };  // as the CLI reads the file
    for (const auto& p : j::kShape) shape.push_back({f(p[0]), f(p[1])});
    for (const auto& m : j::kBraking) braking.push_back({f(m[0]), f(m[1])});
    latency = f(j::kLatency);
    arc_segments = j::kArcSegments;
    has_scanner = j::kHasScanner;
    const double* s = j::kScanner;
    scanner = ScannerConfig{f(s[0]), f(s[1]), f(s[2]), f(s[3]), f(s[4]), j::kScannerSectors, f(s[5])};
    has_physics = j::kHasPhysics;
    mass = f(j::kMass);
    for (std::int32_t k = 0; k < j::kBrakeCount; ++k) {
      const double* b = j::kBrakes[k];
      brakes.push_back(Brake{{f(b[0]), f(b[1])}, static_cast<BrakeKind>(static_cast<int>(b[2])), f(b[3])});
    }
    inertia = f(j::kInertia);
    centroid = {f(j::kCentroid[0]), f(j::kCentroid[1])};
  }
};

/// The demo vehicle with its footprint replaced by a regular n-gon of the same circumradius
/// (D = |(0.45, 0.3)|) centred at the origin, the scanner at the centre: the benchmark scene
/// for cycle time against n (paper Fig. 25).
inline DemoVehicle demo_with_regular_polygon(std::int32_t n) {
  DemoVehicle v;
  v.shape.clear();
  const double radius = std::hypot(0.45, 0.3);
  for (std::int32_t i = 0; i < n; ++i) {
    const double a = 2.0 * 3.14159265358979323846 * (i + 0.5) / n;
    v.shape.push_back({static_cast<float>(radius * std::cos(a)), static_cast<float>(radius * std::sin(a))});
  }
  // The centre is inside the polygon for n >= 3; a point or a segment carries it on a vertex.
  v.scanner.x = n >= 3 ? 0.0f : v.shape[0].x;
  v.scanner.y = n >= 3 ? 0.0f : v.shape[0].y;
  return v;
}

/// The demo's bench velocity box: 2 m/s and 0.5 rad/s with +/-2 % on each wheel of a differential
/// drive with track b = 0.5 m (paper §6.5): v (1 +/- e) and w +/- 2 e v / b, a curve at speed.
inline VelocityBox demo_velocity_box() { return VelocityBox{1.96f, 2.04f, 0.34f, 0.66f}; }

}  // namespace sams::scenes
