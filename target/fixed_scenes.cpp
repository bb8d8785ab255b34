// SPDX-License-Identifier: MIT
// The fixed-scene program, the same source on host and target: prepares each scene's vehicle,
// runs one cycle and prints every output (braking box, q and its parts, W, conv(W), all d_j) as
// one line `<scene> <output> <value>`, floats as hex floats; lines starting with '#' carry the
// machine's figures (instructions, painted stack) and are not compared.
#include <cstdint>
#include <span>
#include <utility>

#include "board.hpp"
#include "hexfloat.hpp"
#include "sams/pipeline.hpp"
#include "target_scenes.hpp"

namespace sams::target {
namespace {

// Sized by the build's capacities (sams/capacity.hpp; the target images: an 8-point, 540-sector
// vehicle with L = 8), which every scene must fit.
static_assert(kSceneMaxPoints <= kMaxZonePoints && kSceneMaxSectors <= kMaxSectors);
Vehicle g_vehicle;
ZoneStorage g_storage;
Zone g_zone;

struct PrepareCall {
  const VehicleConfig* config;
  Status status;
};

struct ZoneCall {
  const VelocityBox* velocity;
  Status status;
};

void put_label(TextSink& out, const char* scene, const char* what) {
  out.put(scene);
  out.put(' ');
  out.put(what);
}

void put_value(TextSink& out, const char* scene, const char* what, float value) {
  put_label(out, scene, what);
  out.put(' ');
  out.put_float(value);
  out.put('\n');
}

/// Prints `<scene> <call> <status>`; true when the call returned safe.
bool put_status(TextSink& out, const char* scene, const char* call, Status status) {
  put_label(out, scene, call);
  out.put(status_name(status));
  out.put('\n');
  return status == Status::safe;
}

void put_points(TextSink& out, const char* scene, const char* what, std::span<const Vec2> points) {
  put_label(out, scene, what);
  out.put(".count ");
  out.put_int(static_cast<std::int64_t>(points.size()));
  out.put('\n');
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (int axis = 0; axis < 2; ++axis) {
      put_label(out, scene, what);
      out.put('[');
      out.put_int(static_cast<std::int64_t>(i));
      out.put(axis == 0 ? "].x " : "].y ");
      out.put_float(axis == 0 ? points[i].x : points[i].y);
      out.put('\n');
    }
  }
}

/// Instructions of fn() less the cost of reading the counter twice.
template <class Fn>
std::uint64_t instructions_of(Fn&& fn) {
  const std::uint64_t t0 = board_instructions();
  const std::uint64_t t1 = board_instructions();
  fn();
  const std::uint64_t t2 = board_instructions();
  return (t2 - t1) - (t1 - t0);
}

/// Each step of the cycle alone, on the cycle's own intermediate results (bench/bench_zone.cpp's
/// per-step benchmarks, on the target): step 1*, step 2*, hull, step 3*. 0 when a step fails.
struct StepCosts {
  std::uint64_t step[4]{};
};

StepCosts step_costs(const VelocityBox& velocity, const Zone& zone) {
  StepCosts c;
  const auto buffers = g_storage.buffers();
  bool ok = true;
  BrakingBox box;
  c.step[0] = instructions_of([&] { ok = braking_model_interval(g_vehicle, velocity, &box) == Status::safe && ok; });
  std::int32_t count = 0;
  BufferRadius radius;
  c.step[1] = instructions_of(
      [&] { ok = safety_zone_interval(g_vehicle, box, buffers.points, &count, &radius) == Status::safe && ok; });
  const std::span<const Vec2> points(buffers.points.data(), static_cast<std::size_t>(count));
  std::int32_t hull_count = 0;
  c.step[2] = instructions_of(
      [&] { ok = convex_hull(points, buffers.scratch, buffers.hull, &hull_count) == Status::safe && ok; });
  const std::span<const Vec2> hull(buffers.hull.data(), static_cast<std::size_t>(hull_count));
  c.step[3] = instructions_of(
      [&] { ok = sampling(g_vehicle.scanner, hull, radius.q, buffers.sampling, buffers.scan) == Status::safe && ok; });
  // The steps must reproduce the cycle, or their costs are of something else.
  if (!ok || count != zone.point_count || hull_count != zone.hull_count) return StepCosts{};
  return c;
}

void put_figure(TextSink& out, const char* scene, const char* what, std::uint64_t value) {
  out.put("# figure ");
  out.put(scene);
  out.put(' ');
  out.put(what);
  out.put(' ');
  out.put_int(static_cast<std::int64_t>(value));
  out.put('\n');
}

}  // namespace
}  // namespace sams::target

// The two measured calls, by name, so that the stack bound (target/stack_bound.py) can be taken
// for exactly the frames the painted measurement sees.
extern "C" [[gnu::noinline]] void sams_target_run_prepare(void* arg) {
  using namespace sams::target;
  auto* call = static_cast<PrepareCall*>(arg);
  call->status = sams::prepare_vehicle(*call->config, &g_vehicle);
}

extern "C" [[gnu::noinline]] void sams_target_run_zone(void* arg) {
  using namespace sams::target;
  auto* call = static_cast<ZoneCall*>(arg);
  call->status = sams::compute_zone(g_vehicle, *call->velocity, g_storage.buffers(), &g_zone);
}

namespace sams::target {

/// Runs every scene; 0 when every call returned safe and repeated cycles agreed.
int run_fixed_scenes() {
  TextSink out(board_write);
  int failures = 0;
  out.put("# machine ");
  out.put(board_name());
  out.put("\n# sizeof Vehicle ");
  out.put_int(static_cast<std::int64_t>(sizeof(Vehicle)));
  out.put(" ZoneStorage ");
  out.put_int(static_cast<std::int64_t>(sizeof g_storage));
  // Step 3*'s path on this build (sampling_filter_impl.hpp): what the instructions and bytes buy.
  out.put("\n# scan_path ");
  out.put(detail::kScanPath == detail::ScanPath::float_filter ? "float_filter"
          : detail::kScanPath == detail::ScanPath::wide_streamed ? "wide_streamed"
                                                                 : "wide");
  out.put('\n');
  // Where those bytes are: the arrays sized by the capacities (capacity.hpp), the rest together.
  const std::int64_t rays = static_cast<std::int64_t>(sizeof g_vehicle.scanner.rays);
  const std::int64_t rays_f = kScanRaysInFloat<float> ? static_cast<std::int64_t>(sizeof g_vehicle.scanner.rays_f) : 0;
  const std::int64_t physics = static_cast<std::int64_t>(sizeof g_vehicle.physics);
  const std::pair<const char*, std::int64_t> parts[] = {
      {"Vehicle.scanner.rays", rays},
      {"Vehicle.scanner.rays_f", rays_f},
      {"Vehicle.physics", physics},
      {"Vehicle.rest", static_cast<std::int64_t>(sizeof(Vehicle)) - rays - rays_f - physics},
      {"ZoneStorage.points", static_cast<std::int64_t>(sizeof g_storage.points)},
      {"ZoneStorage.scratch", static_cast<std::int64_t>(sizeof g_storage.scratch)},
      {"ZoneStorage.hull", static_cast<std::int64_t>(sizeof g_storage.hull)},
      {"ZoneStorage.sampling", static_cast<std::int64_t>(sizeof g_storage.sampling)},
      {"ZoneStorage.scan", static_cast<std::int64_t>(sizeof g_storage.scan)},
  };
  out.put("# bytes");
  for (const auto& [part, bytes] : parts) {
    out.put(' ');
    out.put(part);
    out.put(' ');
    out.put_int(bytes);
  }
  out.put('\n');
  for (const FixedScene& scene : kScenes) {
    const char* name = scene.name;
    VehicleConfig config;
    config.shape = std::span<const Vec2>(scene.shape, static_cast<std::size_t>(scene.shape_count));
    config.braking = std::span<const BrakingMeasurement>(scene.braking, static_cast<std::size_t>(scene.braking_count));
    config.latency = scene.latency;
    config.arc_segments = scene.arc_segments;
    config.has_scanner = scene.has_scanner;
    config.scanner = scene.scanner;
    PrepareCall prepare{&config, Status::safe};
    const std::uint32_t prepare_stack = board_measure_stack(sams_target_run_prepare, &prepare);
    if (!put_status(out, name, "prepare ", prepare.status)) {
      ++failures;
      continue;
    }
    ZoneCall zone{&scene.velocity, Status::safe};
    const std::uint32_t zone_stack = board_measure_stack(sams_target_run_zone, &zone);
    // Instructions of one cycle: the same call again.
    const std::uint64_t cycle = instructions_of([&] { sams_target_run_zone(&zone); });
    if (!put_status(out, name, "compute ", zone.status)) {
      ++failures;
      continue;
    }
    const Zone& z = g_zone;
    put_value(out, name, "box.s_min", z.box.s_min);
    put_value(out, name, "box.s_max", z.box.s_max);
    put_value(out, name, "box.alpha_min", z.box.alpha_min);
    put_value(out, name, "box.alpha_max", z.box.alpha_max);
    put_value(out, name, "q.q_a", z.radius.q_a);
    put_value(out, name, "q.q_b", z.radius.q_b);
    put_value(out, name, "q.q_num", z.radius.q_num);
    put_value(out, name, "q", z.radius.q);
    put_points(out, name, "W", std::span<const Vec2>(g_storage.points.data(), static_cast<std::size_t>(z.point_count)));
    put_points(out, name, "hull", std::span<const Vec2>(g_storage.hull.data(), static_cast<std::size_t>(z.hull_count)));
    put_label(out, name, "d.count ");
    out.put_int(z.scan_count);
    out.put('\n');
    for (std::int32_t j = 0; j < z.scan_count; ++j) {
      put_label(out, name, "d[");
      out.put_int(j);
      out.put("] ");
      out.put_int(g_storage.scan[static_cast<std::size_t>(j)]);
      out.put('\n');
    }
    put_figure(out, name, "instructions_per_cycle", cycle);
    // After the outputs are printed: the steps rewrite the same buffers with the same values.
    const StepCosts steps = step_costs(scene.velocity, z);
    const char* step_names[4] = {"instructions_step1_braking_box", "instructions_step2_zone_points",
                                 "instructions_hull", "instructions_step3_scan"};
    for (int i = 0; i < 4; ++i) put_figure(out, name, step_names[i], steps.step[i]);
    put_figure(out, name, "painted_stack_prepare_vehicle", prepare_stack);
    put_figure(out, name, "painted_stack_compute_zone", zone_stack);
  }
  out.put(failures == 0 ? "# done ok\n" : "# done FAILED\n");
  out.flush();
  return failures == 0 ? 0 : 1;
}

}  // namespace sams::target
