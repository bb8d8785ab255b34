// SPDX-License-Identifier: MIT
// Cycle time of the demo vehicle with a regular n-gon footprint (paper Fig. 25): the full cycle
// (steps 1*-3*) and each step alone, L = 8, 540 sectors.
#include <benchmark/benchmark.h>

#include <memory>

#include "sams/pipeline.hpp"
#include "scenes/demo_vehicle.hpp"

namespace {

struct Scene {
  sams::scenes::DemoVehicle demo;
  std::unique_ptr<sams::Vehicle> vehicle = std::make_unique<sams::Vehicle>();
  std::unique_ptr<sams::ZoneStorage> storage = std::make_unique<sams::ZoneStorage>();
  sams::Zone zone;
  sams::VelocityBox box = sams::scenes::demo_velocity_box();

  explicit Scene(std::int32_t n) : demo(sams::scenes::demo_with_regular_polygon(n)) {
    if (sams::prepare_vehicle(demo.config(), vehicle.get()) != sams::Status::safe ||
        sams::compute_zone(*vehicle, box, storage->buffers(), &zone) != sams::Status::safe) {
      std::abort();
    }
  }
};

void BM_FullCycle(benchmark::State& state) {
  Scene scene(static_cast<std::int32_t>(state.range(0)));
  for (auto _ : state) {
    sams::Status st = sams::compute_zone(*scene.vehicle, scene.box, scene.storage->buffers(), &scene.zone);
    benchmark::DoNotOptimize(st);
    benchmark::ClobberMemory();
  }
}

void BM_Step1Interval(benchmark::State& state) {
  Scene scene(static_cast<std::int32_t>(state.range(0)));
  sams::BrakingBox box;
  for (auto _ : state) {
    sams::Status st = sams::braking_model_interval(*scene.vehicle, scene.box, &box);
    benchmark::DoNotOptimize(st);
    benchmark::DoNotOptimize(box);
  }
}

void BM_Step2Interval(benchmark::State& state) {
  Scene scene(static_cast<std::int32_t>(state.range(0)));
  std::int32_t count = 0;
  sams::BufferRadius radius;
  for (auto _ : state) {
    sams::Status st = sams::safety_zone_interval(*scene.vehicle, scene.zone.box, std::span<sams::Vec2>(scene.storage->points),
                                                 &count, &radius);
    benchmark::DoNotOptimize(st);
    benchmark::ClobberMemory();
  }
}

void BM_ConvexHull(benchmark::State& state) {
  Scene scene(static_cast<std::int32_t>(state.range(0)));
  const std::span<const sams::Vec2> points(scene.storage->points.data(),
                                           static_cast<std::size_t>(scene.zone.point_count));
  std::int32_t count = 0;
  for (auto _ : state) {
    sams::Status st = sams::convex_hull(points, std::span<sams::Vec2>(scene.storage->scratch), std::span<sams::Vec2>(scene.storage->hull), &count);
    benchmark::DoNotOptimize(st);
    benchmark::ClobberMemory();
  }
}

void BM_Sampling(benchmark::State& state) {
  Scene scene(static_cast<std::int32_t>(state.range(0)));
  const std::span<const sams::Vec2> hull(scene.storage->hull.data(), static_cast<std::size_t>(scene.zone.hull_count));
  for (auto _ : state) {
    sams::Status st = sams::sampling(scene.vehicle->scanner, hull, scene.zone.radius.q,
                                     std::span<sams::SamplingVertexOf<float>>(scene.storage->sampling), std::span<std::int32_t>(scene.storage->scan));
    benchmark::DoNotOptimize(st);
    benchmark::ClobberMemory();
  }
}

}  // namespace

BENCHMARK(BM_FullCycle)->Arg(4)->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Step1Interval)->Arg(8)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Step2Interval)->Arg(8)->Arg(64)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ConvexHull)->Arg(8)->Arg(64)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Sampling)->Arg(8)->Arg(64)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
