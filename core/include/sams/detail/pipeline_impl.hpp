// SPDX-License-Identifier: MIT
// One cycle: step 1* -> step 2* -> hull -> step 3*.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "sams/detail/braking_model_impl.hpp"
#include "sams/detail/convex_hull_impl.hpp"
#include "sams/detail/safety_zone_impl.hpp"
#include "sams/detail/sampling_impl.hpp"
#include "sams/sampling.hpp"
#include "sams/types.hpp"

namespace sams {

/// Caller-provided memory of one cycle. Required sizes for a vehicle with n points, L arc
/// segments and N sectors (K = zone_point_count(n, L)): points K, scratch K, hull
/// hull_capacity(K), sampling K, scan N (scan and sampling may be empty without a scanner;
/// sampling always where the build streams step 3*'s vertices, SAMS_SCAN_STREAMED).
template <class S>
struct ZoneBuffersT {
  std::span<Vec2T<S>> points;
  std::span<Vec2T<S>> scratch;
  std::span<Vec2T<S>> hull;
  std::span<SamplingVertexOf<S>> sampling;
  std::span<std::int32_t> scan;
};

/// What one cycle computed; the arrays live in the ZoneBuffersT given to compute_zone.
template <class S>
struct ZoneT {
  BrakingBoxT<S> box{};
  BufferRadiusT<S> radius{};
  std::int32_t point_count = 0;  ///< K, W = points[0 .. K)
  std::int32_t hull_count = 0;   ///< conv(W), counter-clockwise, hull[0 .. hull_count)
  std::int32_t scan_count = 0;   ///< N, or 0 without a scanner
};

/// Statically sized storage for ZoneBuffersT (allocate it once, e.g. as a static object).
template <class S, std::int32_t MaxPoints = kMaxZonePoints, std::int32_t MaxSectors = kMaxSectors>
struct ZoneStorageT {
  std::array<Vec2T<S>, MaxPoints> points{};
  std::array<Vec2T<S>, MaxPoints> scratch{};
  std::array<Vec2T<S>, hull_capacity(MaxPoints)> hull{};
  std::array<SamplingVertexOf<S>, detail::kScanNeedsWork ? MaxPoints : 0> sampling{};
  std::array<std::int32_t, MaxSectors> scan{};

  ZoneBuffersT<S> buffers() { return {points, scratch, hull, sampling, scan}; }
};

namespace detail {

template <class S>
Status compute_zone(const VehicleT<S>& vehicle, const VelocityBoxT<S>& velocity,
                    const ZoneBuffersT<S>& buffers, ZoneT<S>* zone, Diagnostic* d) {
  *zone = ZoneT<S>{};
  const std::int32_t k = zone_point_count(vehicle.shape_count, vehicle.arc_segments);
  const std::int32_t sectors = vehicle.has_scanner ? vehicle.scanner.config.sectors : 0;
  // All capacities first: a cycle either has room for everything or writes nothing.
  if (static_cast<std::int32_t>(buffers.points.size()) < k) {
    return reject(d, Status::capacity_exceeded, "points", -1, nullptr,
                  static_cast<double>(buffers.points.size()), k);
  }
  if (static_cast<std::int32_t>(buffers.scratch.size()) < k) {
    return reject(d, Status::capacity_exceeded, "scratch", -1, nullptr,
                  static_cast<double>(buffers.scratch.size()), k);
  }
  if (static_cast<std::int32_t>(buffers.hull.size()) < hull_capacity(k)) {
    return reject(d, Status::capacity_exceeded, "hull", -1, nullptr,
                  static_cast<double>(buffers.hull.size()), hull_capacity(k));
  }
  if constexpr (detail::kScanNeedsWork) {  // a streamed build reads no work buffer
    if (vehicle.has_scanner && static_cast<std::int32_t>(buffers.sampling.size()) < k) {
      return reject(d, Status::capacity_exceeded, "sampling", -1, nullptr,
                    static_cast<double>(buffers.sampling.size()), k);
    }
  }
  if (static_cast<std::int32_t>(buffers.scan.size()) < sectors) {
    return reject(d, Status::capacity_exceeded, "scan", -1, nullptr,
                  static_cast<double>(buffers.scan.size()), sectors);
  }
  BrakingBoxT<S> box;
  if (const Status st = detail::braking_model_interval(vehicle, velocity, &box, d); st != Status::safe) {
    return st;
  }
  std::int32_t count = 0;
  BufferRadiusT<S> radius;
  if (const Status st = detail::safety_zone_interval(vehicle, box, buffers.points, &count, &radius, d);
      st != Status::safe) {
    return st;
  }
  const std::span<const Vec2T<S>> points(buffers.points.data(), static_cast<std::size_t>(count));
  std::int32_t hull_count = 0;
  if (const Status st = detail::convex_hull(points, buffers.scratch, buffers.hull, &hull_count);
      st != Status::safe) {
    return reject(d, st, "hull", -1, nullptr, 0.0, 0.0);
  }
  if (vehicle.has_scanner) {
    const std::span<const Vec2T<S>> hull(buffers.hull.data(), static_cast<std::size_t>(hull_count));
    if (const Status st = detail::sampling(vehicle.scanner, hull, radius.q, buffers.sampling, buffers.scan, d);
        st != Status::safe) {
      return st;
    }
  }
  zone->box = box;
  zone->radius = radius;
  zone->point_count = count;
  zone->hull_count = hull_count;
  zone->scan_count = sectors;
  return accept(d);
}

}  // namespace detail
}  // namespace sams
