// SPDX-License-Identifier: MIT
// Configuration checks (SPEC §3) and the prepared vehicle: done once, before any cycle.
#pragma once

#include <cmath>
#include <cstdint>

#include "sams/detail/braking_model_impl.hpp"
#include "sams/detail/common.hpp"
#include "sams/detail/soft_wide.hpp"
#include "sams/detail/convex_hull_impl.hpp"
#include "sams/detail/physics_impl.hpp"
#include "sams/detail/sampling_impl.hpp"
#include "sams/types.hpp"

namespace sams::detail {

/// |p|^2 >= r2, decided exactly for float coordinates: x^2 and y^2 are exact in Wide (a float
/// significand squared has 48 bits), and TwoSum splits their sum into the rounded sum and its
/// exact error, so a sum that rounds onto r2 is judged by the error's sign. r2 must be exact too.
template <class S>
bool radius_squared_at_least(const Vec2T<S>& p, const WideOf<S>& r2) {
  using W = WideOf<S>;
  const W a = static_cast<W>(p.x) * static_cast<W>(p.x);
  const W b = static_cast<W>(p.y) * static_cast<W>(p.y);
  const W sum = a + b;
  const W b_part = sum - a;
  const W error = (a - (sum - b_part)) + (b - b_part);  // a + b = sum + error exactly
  return sum > r2 || (sum == r2 && !(error < W(0)));
}

/// D = max_i |R_i| >= kMinVehicleRadius (SPEC §3), once every point is finite and in range. The
/// diagnostic names the farthest point, with D rounded to double.
template <class S>
Status check_shape_size(std::span<const Vec2T<S>> shape, Diagnostic* d) {
  using W = WideOf<S>;
  const W limit(kMinVehicleRadius);
  const W limit_squared = limit * limit;  // exact: 24 significant bits squared
  std::size_t farthest = 0;
  double largest = 0.0;
  for (std::size_t i = 0; i < shape.size(); ++i) {
    if (radius_squared_at_least(shape[i], limit_squared)) {
      return Status::safe;
    }
    const double x = to_double(shape[i].x);
    const double y = to_double(shape[i].y);
    if (x * x + y * y > largest) {
      largest = x * x + y * y;
      farthest = i;
    }
  }
  return reject(d, Status::shape_too_small, "shape", static_cast<std::int32_t>(farthest), "radius",
                std::sqrt(largest), kMinVehicleRadius);
}

template <class S>
Status check_shape(std::span<const Vec2T<S>> shape, Diagnostic* d) {
  using std::abs;
  if (shape.empty()) {
    return reject(d, Status::shape_empty, "shape", -1, nullptr, 0.0, 1.0);
  }
  if (shape.size() > static_cast<std::size_t>(kMaxShapePoints)) {
    return reject(d, Status::shape_too_large, "shape", -1, nullptr, static_cast<double>(shape.size()),
                  kMaxShapePoints);
  }
  for (std::size_t i = 0; i < shape.size(); ++i) {
    const auto index = static_cast<std::int32_t>(i);
    const Vec2T<S>& p = shape[i];
    if (!is_finite(p.x)) {
      return reject(d, Status::value_not_finite, "shape", index, "x", to_double(p.x), 0.0);
    }
    if (!is_finite(p.y)) {
      return reject(d, Status::value_not_finite, "shape", index, "y", to_double(p.y), 0.0);
    }
    if (abs(p.x) > S(kMaxCoordinate)) {
      return reject(d, Status::shape_coordinate_out_of_range, "shape", index, "x", to_double(p.x),
                    kMaxCoordinate);
    }
    if (abs(p.y) > S(kMaxCoordinate)) {
      return reject(d, Status::shape_coordinate_out_of_range, "shape", index, "y", to_double(p.y),
                    kMaxCoordinate);
    }
  }
  return check_shape_size(shape, d);
}

/// The table checks of SPEC §3. Convexity is tested without dividing (a slope between two close
/// speeds can overflow): slope_j >= slope_{j-1} as a cross product in Wide precision, where the
/// float products are exact.
template <class S>
Status check_braking_table(std::span<const BrakingMeasurementT<S>> table, Diagnostic* d) {
  using W = WideOf<S>;
  if (table.empty()) {
    return reject(d, Status::braking_table_empty, "braking", -1, nullptr, 0.0, 1.0);
  }
  if (table.size() > static_cast<std::size_t>(kMaxMeasurements)) {
    return reject(d, Status::braking_table_too_large, "braking", -1, nullptr,
                  static_cast<double>(table.size()), kMaxMeasurements);
  }
  for (std::size_t j = 0; j < table.size(); ++j) {
    const auto index = static_cast<std::int32_t>(j);
    if (!is_finite(table[j].v)) {
      return reject(d, Status::value_not_finite, "braking", index, "v", to_double(table[j].v), 0.0);
    }
    if (!is_finite(table[j].s)) {
      return reject(d, Status::value_not_finite, "braking", index, "s", to_double(table[j].s), 0.0);
    }
  }
  for (std::size_t j = 0; j < table.size(); ++j) {
    const auto index = static_cast<std::int32_t>(j);
    const S& v = table[j].v;
    const S& s = table[j].s;
    if (j == 0 && !(v > S(0))) {
      return reject(d, Status::braking_speed_not_positive, "braking", index, "v", to_double(v), 0.0);
    }
    if (j == 0 && !(v >= S(kMinTableSpeed))) {
      return reject(d, Status::braking_speed_too_low, "braking", index, "v", to_double(v), kMinTableSpeed);
    }
    if (j > 0 && !(v > table[j - 1].v)) {
      return reject(d, Status::braking_speeds_not_increasing, "braking", index, "v", to_double(v),
                    to_double(table[j - 1].v));
    }
    if (v > S(kMaxTableSpeed)) {
      return reject(d, Status::braking_speed_too_high, "braking", index, "v", to_double(v),
                    kMaxTableSpeed);
    }
    if (!(s > S(0)) || s > S(kMaxBrakingDistance)) {
      return reject(d, Status::braking_distance_out_of_range, "braking", index, "s", to_double(s),
                    s > S(0) ? double{kMaxBrakingDistance} : 0.0);
    }
    // In Wide the product is exact (24 + 10 bits), so the limit is s/v <= 1000 exactly.
    if (static_cast<W>(s) > W(kMaxCharacteristicTime) * static_cast<W>(v)) {
      return reject(d, Status::braking_time_too_long, "braking", index, "s/v",
                    to_double(s) / to_double(v), kMaxCharacteristicTime);
    }
  }
  for (std::size_t j = 0; j < table.size(); ++j) {
    const W v1 = static_cast<W>(table[j].v);
    const W s1 = static_cast<W>(table[j].s);
    const W v0 = j > 0 ? static_cast<W>(table[j - 1].v) : W(0);
    const W s0 = j > 0 ? static_cast<W>(table[j - 1].s) : W(0);
    const W vp = j > 1 ? static_cast<W>(table[j - 2].v) : W(0);
    const W sp = j > 1 ? static_cast<W>(table[j - 2].s) : W(0);
    if (j == 0) {
      continue;
    }
    // (s1 - s0) / (v1 - v0) >= (s0 - sp) / (v0 - vp), both denominators positive.
    if ((s1 - s0) * (v0 - vp) < (s0 - sp) * (v1 - v0)) {
      return reject(d, Status::braking_table_not_convex, "braking", static_cast<std::int32_t>(j), "slope",
                    to_double((s1 - s0) / (v1 - v0)), to_double((s0 - sp) / (v0 - vp)));
    }
  }
  return Status::safe;
}

template <class S>
Status check_scanner(const ScannerConfigT<S>& sc, std::span<const Vec2T<S>> shape, Diagnostic* d) {
  const S* numbers[6] = {&sc.x, &sc.y, &sc.theta, &sc.fov_min, &sc.fov_max, &sc.unit};
  static constexpr const char* kFields[6] = {"scanner.pose", "scanner.pose", "scanner.pose",
                                             "scanner.fov",  "scanner.fov",  "scanner.unit"};
  static constexpr std::int32_t kIndex[6] = {0, 1, 2, 0, 1, -1};
  for (std::int32_t i = 0; i < 6; ++i) {
    if (!is_finite(*numbers[i])) {
      return reject(d, Status::value_not_finite, kFields[i], kIndex[i], nullptr, to_double(*numbers[i]),
                    0.0);
    }
  }
  if (!(sc.unit >= S(kMinScanUnit)) || !(sc.unit <= S(kMaxScanUnit))) {
    return reject(d, Status::scanner_unit_out_of_range, "scanner.unit", -1, nullptr, to_double(sc.unit),
                  sc.unit < S(kMinScanUnit) ? kMinScanUnit : kMaxScanUnit);
  }
  if (sc.sectors < 1 || sc.sectors > kMaxSectors) {
    return reject(d, Status::scanner_sectors_out_of_range, "scanner.sectors", -1, nullptr, sc.sectors,
                  sc.sectors < 1 ? 1 : kMaxSectors);
  }
  const S pi(kPi);
  if (sc.fov_min < -pi || sc.fov_min > pi) {
    return reject(d, Status::scanner_fov_out_of_range, "scanner.fov", 0, nullptr, to_double(sc.fov_min),
                  to_double(pi));
  }
  if (sc.fov_max < -pi || sc.fov_max > pi) {
    return reject(d, Status::scanner_fov_out_of_range, "scanner.fov", 1, nullptr, to_double(sc.fov_max),
                  to_double(pi));
  }
  if (!(sc.fov_min < sc.fov_max)) {
    return reject(d, Status::scanner_fov_reversed, "scanner.fov", 1, nullptr, to_double(sc.fov_max),
                  to_double(sc.fov_min));
  }
  // Inside conv(shape) or on its boundary, decided with the hull's own orientation predicate.
  Vec2T<S> scratch[kMaxShapePoints];
  Vec2T<S> hull[hull_capacity(kMaxShapePoints)];
  std::int32_t count = 0;
  (void)detail::convex_hull(shape, std::span<Vec2T<S>>(scratch), std::span<Vec2T<S>>(hull), &count);
  const Vec2T<S> s{sc.x, sc.y};
  bool inside = true;
  if (count == 1) {
    inside = same_point(hull[0], s);
  } else if (count == 2) {
    inside = orientation_sign(hull[0], hull[1], s) == 0 &&
             !lexicographic_less(s, hull[0]) && !lexicographic_less(hull[1], s);
  } else {
    for (std::int32_t i = 0; i < count; ++i) {
      if (orientation_sign(hull[i], hull[(i + 1) % count], s) < 0) {
        inside = false;
      }
    }
  }
  if (!inside) {
    return reject(d, Status::scanner_outside_shape, "scanner.pose", -1, nullptr, to_double(sc.x),
                  to_double(sc.y));
  }
  return Status::safe;
}

/// D = max_i |R_i| in Wide: exact squares of float in double, one rounding of the largest.
template <class S>
WideOf<S> shape_radius(std::span<const Vec2T<S>> shape) {
  using W = WideOf<S>;
  W largest(0);
  for (const Vec2T<S>& p : shape) {
    const W x = static_cast<W>(p.x);
    const W y = static_cast<W>(p.y);
    largest = max_of(largest, x * x + y * y);
  }
  return wide_sqrt(largest);
}

template <class S>
Status validate_vehicle(const VehicleConfigT<S>& config, Diagnostic* d) {
  if (const Status st = check_shape(config.shape, d); st != Status::safe) {
    return st;
  }
  if (const Status st = check_braking_table(config.braking, d); st != Status::safe) {
    return st;
  }
  if (!is_finite(config.latency)) {
    return reject(d, Status::value_not_finite, "latency", -1, nullptr, to_double(config.latency), 0.0);
  }
  if (!(config.latency >= S(0)) || config.latency > S(kMaxLatency)) {
    return reject(d, Status::latency_out_of_range, "latency", -1, nullptr, to_double(config.latency),
                  config.latency < S(0) ? 0.0 : double{kMaxLatency});
  }
  if (config.arc_segments < kMinArcSegments || config.arc_segments > kMaxArcSegments) {
    return reject(d, Status::arc_segments_out_of_range, "arc_segments", -1, nullptr, config.arc_segments,
                  config.arc_segments < kMinArcSegments ? kMinArcSegments : kMaxArcSegments);
  }
  if (config.has_scanner) {
    if (const Status st = check_scanner(config.scanner, config.shape, d); st != Status::safe) {
      return st;
    }
  }
  if (config.has_physics) {
    if (const Status st = check_physics(config.physics, d); st != Status::safe) {
      return st;
    }
    // The ratio rule needs rho's sector bounds: computed here as prepare_vehicle computes them.
    PreparedPhysicsT<S> scratch;
    if (const Status st = prepare_physics(config.physics, shape_radius(config.shape), &scratch, d);
        st != Status::safe) {
      return st;
    }
  }
  return accept(d);
}

template <class S>
Status prepare_vehicle(const VehicleConfigT<S>& config, VehicleT<S>* vehicle, Diagnostic* d) {
  if (const Status st = detail::validate_vehicle(config, d); st != Status::safe) {
    return st;
  }
  vehicle->shape_count = static_cast<std::int32_t>(config.shape.size());
  for (std::size_t i = 0; i < config.shape.size(); ++i) {
    vehicle->shape[i] = config.shape[i];
  }
  vehicle->max_radius_wide = shape_radius(config.shape);
  vehicle->max_radius = round_up<S>(widen_up(vehicle->max_radius_wide, 2));
  vehicle->braking_count = static_cast<std::int32_t>(config.braking.size());
  for (std::size_t j = 0; j < config.braking.size(); ++j) {
    vehicle->braking[j] = config.braking[j];
  }
  vehicle->latency = config.latency;
  vehicle->arc_segments = config.arc_segments;
  vehicle->has_scanner = config.has_scanner;
  if (config.has_scanner) {
    vehicle->scanner.config = config.scanner;
    prepare_scan_rays(&vehicle->scanner);
  }
  vehicle->has_physics = config.has_physics;
  vehicle->uses_physics = config.has_physics && !config.paper_braking_model;
  if (config.has_physics) {
    if (const Status st = prepare_physics(config.physics, vehicle->max_radius_wide, &vehicle->physics, d);
        st != Status::safe) {
      return st;  // not reached: validate_vehicle ran the same preparation
    }
  }
  return accept(d);
}

}  // namespace sams::detail
