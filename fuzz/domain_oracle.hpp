// SPDX-License-Identifier: MIT
// SPEC §3 restated independently of core/ (long double, its own loops), so that a domain check
// dropped or weakened in core/ shows up as "out of domain, answered safe" (IN-1).
#pragma once

#include <cmath>
#include <cstdint>

#include "sams/types.hpp"

namespace sams::fuzz {

enum class Domain { inside, outside, borderline };

inline bool finite_box(const VelocityBox& b) {
  return std::isfinite(b.v_min) && std::isfinite(b.v_max) && std::isfinite(b.w_min) && std::isfinite(b.w_max);
}

inline bool finite_config(const VehicleConfig& c) {
  for (const Vec2& p : c.shape) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
  }
  for (const BrakingMeasurement& m : c.braking) {
    if (!std::isfinite(m.v) || !std::isfinite(m.s)) return false;
  }
  if (!std::isfinite(c.latency)) return false;
  if (c.has_scanner) {
    const ScannerConfig& s = c.scanner;
    if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.theta) || !std::isfinite(s.fov_min) ||
        !std::isfinite(s.fov_max) || !std::isfinite(s.unit)) {
      return false;
    }
  }
  return true;
}

/// The configuration rules that need no geometry: shape size and coordinates, the table
/// (increasing, limits, convex, s/v), latency, L.
inline bool table_and_shape_in_domain(const VehicleConfig& c) {
  using LD = long double;
  if (c.shape.empty() || c.shape.size() > 64) return false;
  for (const Vec2& p : c.shape) {
    if (std::fabs(p.x) > 100.0f || std::fabs(p.y) > 100.0f) return false;
  }
  if (c.braking.empty() || c.braking.size() > 16) return false;
  LD pv = 0, ps = 0, dv = 0, ds = 0;  // previous point and previous segment
  for (std::size_t j = 0; j < c.braking.size(); ++j) {
    const LD v = c.braking[j].v;
    const LD s = c.braking[j].s;
    if (!(v > pv) || v > 30 || !(s > 0) || s > 1000 || s > 1000 * v) return false;
    // slopes never decrease: (s - ps) / (v - pv) >= ds / dv, cross-multiplied (dv, v - pv > 0)
    if (j > 0 && (s - ps) * dv < ds * (v - pv)) return false;
    dv = v - pv;
    ds = s - ps;
    pv = v;
    ps = s;
  }
  if (!(c.latency >= 0.0f) || c.latency > 10.0f) return false;
  return c.arc_segments >= 5 && c.arc_segments <= 64;
}

/// D^2 = max |R_i|^2 in long double.
inline long double radius_squared(const VehicleConfig& c) {
  long double d2 = 0;
  for (const Vec2& p : c.shape) {
    d2 = std::fmax(d2, static_cast<long double>(p.x) * p.x + static_cast<long double>(p.y) * p.y);
  }
  return d2;
}

/// The velocity box rules, including u <= 1.5 v_m at every candidate; a u within 1e-5 relative
/// of the limit is borderline (the float check may go either way).
inline Domain velocity_in_domain(const VehicleConfig& c, const VelocityBox& b) {
  if (std::fabs(b.v_min) > 30 || std::fabs(b.v_max) > 30 || std::fabs(b.w_min) > 20 || std::fabs(b.w_max) > 20) {
    return Domain::outside;
  }
  if (b.v_min > b.v_max || b.w_min > b.w_max) return Domain::outside;
  const long double d2 = radius_squared(c);
  const long double limit = 1.5L * c.braking.back().v;
  Domain verdict = Domain::inside;
  const float vs[2] = {b.v_min, b.v_max};
  const float ws[2] = {b.w_min, b.w_max};
  for (float v : vs) {
    for (float w : ws) {
      const long double u = std::sqrt(static_cast<long double>(v) * v + d2 * w * w);
      if (u > limit * (1 + 1e-5L)) return Domain::outside;
      if (u > limit * (1 - 1e-5L)) verdict = Domain::borderline;
    }
  }
  return verdict;
}

}  // namespace sams::fuzz
