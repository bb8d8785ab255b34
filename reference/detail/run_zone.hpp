// SPDX-License-Identifier: MIT
// The one template behind core_zone_f32 / reference_zone_double / reference_zone_mpfr: converts
// the float input exactly into T and runs the core's prepare_vehicle<T> and compute_zone<T>.
// Included only by the .cpp files that instantiate it (MPFR instantiations compile slowly).
#pragma once

#include <algorithm>
#include <chrono>
#include <memory>
#include <span>
#include <type_traits>
#include <vector>

#include "reference/reference.hpp"
#include "sams/pipeline.hpp"
#include "sams/vehicle.hpp"

namespace sams::reference::detail {

/// The float configuration converted to T, owning the arrays the spans of VehicleConfigT point at.
template <class T>
struct ConvertedConfig {
  std::vector<Vec2T<T>> shape;
  std::vector<BrakingMeasurementT<T>> braking;
  std::vector<BrakeT<T>> brakes;
  VehicleConfigT<T> config;

  explicit ConvertedConfig(const VehicleConfig& c) {
    shape.reserve(c.shape.size());
    for (const Vec2& p : c.shape) {
      shape.push_back({T(p.x), T(p.y)});
    }
    braking.reserve(c.braking.size());
    for (const BrakingMeasurement& b : c.braking) {
      braking.push_back({T(b.v), T(b.s)});
    }
    config.shape = shape;
    config.braking = braking;
    config.latency = T(c.latency);
    config.arc_segments = c.arc_segments;
    config.has_scanner = c.has_scanner;
    const ScannerConfig& s = c.scanner;
    config.scanner = ScannerConfigT<T>{T(s.x),       T(s.y), T(s.theta), T(s.fov_min),
                                       T(s.fov_max), s.sectors, T(s.unit)};
    const PhysicsConfig& p = c.physics;
    brakes.reserve(p.brakes.size());
    for (const Brake& b : p.brakes) {
      brakes.push_back({{T(b.at.x), T(b.at.y)}, b.kind, T(b.c)});
    }
    config.has_physics = c.has_physics;
    config.physics = PhysicsConfigT<T>{T(p.mass), brakes, T(p.inertia), {T(p.centroid.x), T(p.centroid.y)}};
    config.paper_braking_model = c.paper_braking_model;
  }
  ConvertedConfig(const ConvertedConfig&) = delete;
  ConvertedConfig& operator=(const ConvertedConfig&) = delete;
};

template <class T>
VelocityBoxT<T> convert_box(const VelocityBox& b) {
  return VelocityBoxT<T>{T(b.v_min), T(b.v_max), T(b.w_min), T(b.w_max)};
}

/// VehicleT<T> is large (4097 scan rays: 12,291 MPFR numbers, whose construction costs more than
/// an MPFR cycle), so each thread keeps one per fixed-precision T and reuses it. That is safe:
/// prepare_vehicle writes every member compute_zone reads (shape[0, n), braking[0, m), the rays
/// [0, N], the constants) and writes nothing unless it succeeds, and the result is returned only
/// after a successful prepare. A runtime-precision T must not reuse numbers made at another
/// precision: it passes a fresh vehicle.
template <class T>
VehicleT<T>& scratch_vehicle() {
  thread_local const auto vehicle = std::make_unique<VehicleT<T>>();
  return *vehicle;
}

/// compute_zone's five buffers, grown to the sizes asked for and never shrunk.
template <class T>
struct ZoneWork {
  std::vector<Vec2T<T>> points, scratch, hull;
  std::vector<SamplingVertexOf<T>> sampling;
  std::vector<std::int32_t> scan;

  ZoneBuffersT<T> buffers(std::size_t k, std::size_t hull_size, std::size_t sampling_size, std::size_t sectors) {
    const auto grow = [](auto& v, std::size_t n) {
      if (v.size() < n) v.resize(n);
    };
    grow(points, k);
    grow(scratch, k);
    grow(hull, hull_size);
    grow(sampling, sampling_size);
    grow(scan, sectors);
    return ZoneBuffersT<T>{std::span<Vec2T<T>>(points.data(), k), std::span<Vec2T<T>>(scratch.data(), k),
                           std::span<Vec2T<T>>(hull.data(), hull_size),
                           std::span<SamplingVertexOf<T>>(sampling.data(), sampling_size),
                           std::span<std::int32_t>(scan.data(), sectors)};
  }
};

template <class T>
ReferenceZone<T> run_zone(const VehicleConfig& config, const VelocityBox& velocity,
                          VehicleT<T>& vehicle_storage = scratch_vehicle<T>()) {
  ReferenceZone<T> result;
  const ConvertedConfig<T> converted(config);
  VehicleT<T>* const vehicle = &vehicle_storage;
  result.status = sams::prepare_vehicle<T>(converted.config, vehicle, &result.diagnostic);
  if (result.status != Status::safe) {
    return result;
  }
  const std::int32_t k = zone_point_count(vehicle->shape_count, vehicle->arc_segments);
  const std::int32_t sectors = vehicle->has_scanner ? vehicle->scanner.config.sectors : 0;
  // The buffers compute_zone writes are not the result: a builtin T reuses them per thread
  // (compute_zone writes every element before it reads it), and the result keeps copies of the
  // counts it returns (the hull's capacity is 2 K, its count a few dozen). Allocating and
  // clearing them per call was a seventh of the zone_diff target's time under ASan (perf). A
  // runtime-precision T gets fresh ones, as with the vehicle.
  ZoneWork<T> own;
  ZoneWork<T>* work = &own;
  if constexpr (std::is_floating_point_v<T>) {
    thread_local ZoneWork<T> kept;
    work = &kept;
  }
  const std::size_t sampling_size = vehicle->has_scanner ? static_cast<std::size_t>(k) : 0U;
  const ZoneBuffersT<T> buffers = work->buffers(static_cast<std::size_t>(k), static_cast<std::size_t>(hull_capacity(k)),
                                                sampling_size, static_cast<std::size_t>(sectors));
  ZoneT<T> zone;
  result.status = sams::compute_zone<T>(*vehicle, convert_box<T>(velocity), buffers, &zone,
                                        &result.diagnostic);
  if (result.status != Status::safe) {
    return result;
  }
  result.box = zone.box;
  result.radius = zone.radius;
  result.points.assign(buffers.points.begin(), buffers.points.begin() + zone.point_count);
  result.hull.assign(buffers.hull.begin(), buffers.hull.begin() + zone.hull_count);
  result.scan.assign(buffers.scan.begin(), buffers.scan.begin() + zone.scan_count);
  return result;
}

template <class T>
Status run_motion_points(const VehicleConfig& config, const T& s, const T& alpha,
                         std::vector<Vec2T<T>>* out) {
  out->clear();
  const ConvertedConfig<T> converted(config);
  VehicleT<T>* const vehicle = &scratch_vehicle<T>();
  if (const Status st = sams::prepare_vehicle<T>(converted.config, vehicle); st != Status::safe) {
    return st;
  }
  std::vector<Vec2T<T>> points(
      static_cast<std::size_t>(vehicle->shape_count * (vehicle->arc_segments + 1)));
  std::int32_t count = 0;
  const Status st = sams::safety_zone<T>(*vehicle, BrakingConfigT<T>{s, alpha}, points, &count);
  if (st == Status::safe) {
    points.resize(static_cast<std::size_t>(count));
    *out = std::move(points);
  }
  return st;
}

/// Median wall time of prepare_vehicle<T> and of compute_zone<T> (buffers allocated once, outside
/// the timed region) over `repeats` runs.
template <class T>
CycleCost measure_cycle(const VehicleConfig& config, const VelocityBox& velocity, int repeats) {
  using Clock = std::chrono::steady_clock;
  const auto micros = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::micro>(b - a).count();
  };
  const auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
  };
  const ConvertedConfig<T> converted(config);
  const auto vehicle = std::make_unique<VehicleT<T>>();
  std::vector<double> prepare;
  std::vector<double> cycle;
  CycleCost cost;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    cost.status = sams::prepare_vehicle<T>(converted.config, vehicle.get());
    prepare.push_back(micros(t0, Clock::now()));
    if (cost.status != Status::safe) {
      return cost;
    }
  }
  const std::int32_t k = zone_point_count(vehicle->shape_count, vehicle->arc_segments);
  const std::int32_t sectors = vehicle->has_scanner ? vehicle->scanner.config.sectors : 0;
  ZoneWork<T> work;
  const ZoneBuffersT<T> buffers = work.buffers(static_cast<std::size_t>(k), static_cast<std::size_t>(hull_capacity(k)),
                                               static_cast<std::size_t>(k), static_cast<std::size_t>(sectors));
  const VelocityBoxT<T> box = convert_box<T>(velocity);
  for (int r = 0; r < repeats; ++r) {
    ZoneT<T> zone;
    const auto t0 = Clock::now();
    cost.status = sams::compute_zone<T>(*vehicle, box, buffers, &zone);
    cycle.push_back(micros(t0, Clock::now()));
  }
  cost.prepare_us = median(prepare);
  cost.cycle_us = median(cycle);
  return cost;
}

}  // namespace sams::reference::detail
