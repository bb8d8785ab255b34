// SPDX-License-Identifier: MIT
// The demo zone through the C++ API of an installed core: the vehicle of scenes/demo.json and
// the velocity box {1.96, 2.04, 0.34, 0.66}. Prints the fields of `sams zone` that describe the
// zone (status, s, alpha, points, buffer_radius, scan) in its format, so that the two outputs
// can be compared as text: %.9g gives each float32 its own text, so equal text is equal bits.
#include <cstdio>
#include <cstring>
#include <span>

#include <sams/pipeline.hpp>
#include <sams/sams.h>  // sams_version(): the linked library's version
#include <sams/version.h>

namespace {

constexpr sams::Vec2 kShape[] = {{0.45f, 0.3f}, {-0.25f, 0.3f}, {-0.25f, -0.3f}, {0.45f, -0.3f}};
constexpr sams::BrakingMeasurement kBraking[] = {{1.25f, 0.30f}, {2.5f, 1.05f}};
// The demo AGV's physics (scenes/demo.json): step 1 is BM*.
constexpr sams::Brake kBrakes[] = {{{0.0f, 0.25f}, sams::BrakeKind::coulomb, 120.0f},
                                   {{0.0f, -0.25f}, sams::BrakeKind::coulomb, 120.0f}};
constexpr std::int32_t kArcSegments = 8;
constexpr std::int32_t kSectors = 540;

// Buffers sized for this vehicle rather than the worst case: K zone points, N sectors.
constexpr std::int32_t kZonePoints = sams::zone_point_count(4, kArcSegments);
sams::Vehicle vehicle;  // about 100 kB: static, not on the stack
sams::ZoneStorageT<float, kZonePoints, kSectors> storage;

void print_float(float x) { std::printf("%.9g", static_cast<double>(x)); }

// "[a, b]", the format of every pair in `sams zone`.
void print_pair(float a, float b) {
  std::printf("[");
  print_float(a);
  std::printf(", ");
  print_float(b);
  std::printf("]");
}

void print_zone(const sams::Zone& zone, const sams::ZoneBuffers& buffers) {
  std::printf("{\"status\": \"%s\", \"s\": ", sams::status_name(sams::Status::safe));
  print_pair(zone.box.s_min, zone.box.s_max);
  std::printf(", \"alpha\": ");
  print_pair(zone.box.alpha_min, zone.box.alpha_max);
  std::printf(", \"points\": [");
  const char* separator = "";
  for (const sams::Vec2& p : buffers.points.first(static_cast<std::size_t>(zone.point_count))) {
    std::printf("%s", separator);
    print_pair(p.x, p.y);
    separator = ", ";
  }
  std::printf("], \"buffer_radius\": ");
  print_float(zone.radius.q);
  std::printf(", \"scan\": [");
  separator = "";
  for (const std::int32_t d : buffers.scan.first(static_cast<std::size_t>(zone.scan_count))) {
    std::printf("%s%d", separator, static_cast<int>(d));
    separator = ", ";
  }
  std::printf("]}\n");
}

int fail(const sams::Diagnostic& why) {
  char sentence[256];
  sams::describe(why, sentence, sizeof sentence);
  std::fprintf(stderr, "%s\n", sentence);
  return 1;
}

}  // namespace

int main() {
  if (std::strcmp(sams_version(), SAMS_VERSION_STRING) != 0) {
    std::fprintf(stderr, "library %s, header %s\n", sams_version(), SAMS_VERSION_STRING);
    return 1;
  }
  sams::VehicleConfig config;
  config.shape = kShape;
  config.braking = kBraking;
  config.latency = 0.1f;
  config.arc_segments = kArcSegments;
  config.has_scanner = true;
  config.scanner = sams::ScannerConfig{0.4f, 0.0f, 0.0f, -2.35619449f, 2.35619449f, kSectors, 0.001f};
  config.has_physics = true;
  config.physics.mass = 80.0f;
  config.physics.brakes = kBrakes;
  config.physics.inertia = 6.4666667f;
  config.physics.centroid = {0.1f, 0.0f};
  sams::Diagnostic why;
  if (sams::prepare_vehicle(config, &vehicle, &why) != sams::Status::safe) {
    return fail(why);
  }
  sams::Zone zone;
  const sams::ZoneBuffers buffers = storage.buffers();
  if (sams::compute_zone(vehicle, {1.96f, 2.04f, 0.34f, 0.66f}, buffers, &zone, &why) != sams::Status::safe) {
    return fail(why);
  }
  print_zone(zone, buffers);
  return 0;
}
