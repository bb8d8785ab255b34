// SPDX-License-Identifier: MIT
// Step 2 (the points that cover one braking motion) and step 2* (four corner motions plus the
// buffer radius), paper §5.3.3 and §5.4.2.
#pragma once

#include <cmath>
#include <cstdint>
#include <span>

#include "sams/detail/common.hpp"
#include "sams/types.hpp"

namespace sams::detail {

/// The rigid motion T(s, alpha): rotation by alpha, then translation
/// s sinc(alpha/2) (cos(alpha/2), sin(alpha/2)), paper eq. (28). The half-angle sine and cosine
/// are kept: they give cos(alpha), sin(alpha) by the double-angle formulas and tan(alpha/2).
template <class S>
struct Motion {
  S cos_a{};
  S sin_a{};
  S tx{};
  S ty{};
  S sin_half{};
  S cos_half{};

  Vec2T<S> apply(const Vec2T<S>& p) const {
    return {cos_a * p.x - sin_a * p.y + tx, sin_a * p.x + cos_a * p.y + ty};
  }
};

template <class S>
Motion<S> make_motion(const S& s, const S& alpha) {
  using std::cos;
  using std::sin;
  const S half = alpha / S(2);
  const S sh = sin(half);
  const S ch = cos(half);
  const S sinc = half == S(0) ? S(1) : sh / half;
  const S length = s * sinc;
  Motion<S> m;
  m.cos_a = ch * ch - sh * sh;
  m.sin_a = S(2) * sh * ch;
  m.tx = length * ch;
  m.ty = length * sh;
  m.sin_half = sh;
  m.cos_half = ch;
  return m;
}

/// Writes the n (L + 1) points of one motion (s, alpha) for every footprint point R_i:
/// T(j s/L, j alpha/L) V0 for j = 0 .. L-1, where V0 is the tangent intersection of the first
/// sub-arc, then the end point T(s, alpha) R_i. The L + 1 transforms are computed once per
/// motion, not once per point.
template <class S>
void emit_motion_points(std::span<const Vec2T<S>> shape, std::int32_t arc_segments, const S& s,
                        const S& alpha, Vec2T<S>* out) {
  const S segments = static_cast<S>(arc_segments);
  Motion<S> steps[kMaxArcSegments + 1];
  for (std::int32_t j = 0; j < arc_segments; ++j) {
    steps[j] = make_motion(S(j) * s / segments, S(j) * alpha / segments);
  }
  steps[arc_segments] = make_motion(s, alpha);
  const Motion<S>& first = steps[1];  // L >= 5 is checked when the vehicle is prepared
  // Q(beta) with beta = alpha / L; tan(beta / 2) is finite because |beta| < pi/2 is checked.
  const S t = first.sin_half / first.cos_half;
  const S half(S(1) / S(2));
  std::size_t k = 0;
  for (const Vec2T<S>& r : shape) {
    const Vec2T<S> u2 = first.apply(r);
    const S dx = (u2.x - r.x) * half;
    const S dy = (u2.y - r.y) * half;
    const Vec2T<S> v0{r.x + (dx + t * dy), r.y + (dy - t * dx)};
    for (std::int32_t j = 0; j < arc_segments; ++j) {
      out[k++] = steps[j].apply(v0);
    }
    out[k++] = steps[arc_segments].apply(r);
  }
}

template <class S>
Status check_arc_angle(const VehicleT<S>& vehicle, const S& alpha, std::int32_t index, Diagnostic* d) {
  using std::abs;
  // |alpha| / L < pi/2, written as |alpha| < L pi/2 to avoid a division.
  const S limit = static_cast<S>(vehicle.arc_segments) * S(kHalfPi);
  if (!(abs(alpha) < limit)) {
    return reject(d, Status::arc_segments_too_few, "alpha", index, nullptr, to_double(alpha),
                  to_double(limit));
  }
  return Status::safe;
}

/// Step 2 for one braking configuration: n (L + 1) points; with the footprint they cover every
/// arc T(lambda s, lambda alpha) R_i (SZ-1).
template <class S>
Status safety_zone(const VehicleT<S>& vehicle, const BrakingConfigT<S>& config,
                   std::span<Vec2T<S>> out, std::int32_t* count, Diagnostic* d) {
  *count = 0;
  if (!is_finite(config.s)) {
    return reject(d, Status::value_not_finite, "s", -1, nullptr, to_double(config.s), 0.0);
  }
  if (!is_finite(config.alpha)) {
    return reject(d, Status::value_not_finite, "alpha", -1, nullptr, to_double(config.alpha), 0.0);
  }
  if (const Status st = check_arc_angle(vehicle, config.alpha, -1, d); st != Status::safe) {
    return st;
  }
  const std::int32_t n = vehicle.shape_count;
  const std::int32_t needed = n * (vehicle.arc_segments + 1);
  if (static_cast<std::int32_t>(out.size()) < needed) {
    return reject(d, Status::capacity_exceeded, "points", -1, nullptr, static_cast<double>(out.size()),
                  needed);
  }
  const std::span<const Vec2T<S>> shape(vehicle.shape.data(), static_cast<std::size_t>(n));
  emit_motion_points(shape, vehicle.arc_segments, config.s, config.alpha, out.data());
  *count = needed;
  return accept(d);
}

/// Step 2*: W = R, then the points of the four corner motions {s_min, s_max} x {alpha_min,
/// alpha_max}; q = q_A + q_B + q_num (eqs. 50-52 and paper §4.6).
template <class S>
Status safety_zone_interval(const VehicleT<S>& vehicle, const BrakingBoxT<S>& box,
                            std::span<Vec2T<S>> out, std::int32_t* count, BufferRadiusT<S>* radius,
                            Diagnostic* d) {
  using std::abs;
  using std::sin;
  *count = 0;
  const S* fields[4] = {&box.s_min, &box.s_max, &box.alpha_min, &box.alpha_max};
  static constexpr const char* kNames[4] = {"s_min", "s_max", "alpha_min", "alpha_max"};
  for (std::int32_t i = 0; i < 4; ++i) {
    if (!is_finite(*fields[i])) {
      return reject(d, Status::value_not_finite, kNames[i], -1, nullptr, to_double(*fields[i]), 0.0);
    }
  }
  if (box.s_max < box.s_min) {
    return reject(d, Status::velocity_interval_reversed, "braking_box", -1, "s", to_double(box.s_max),
                  to_double(box.s_min));
  }
  if (box.alpha_max < box.alpha_min) {
    return reject(d, Status::velocity_interval_reversed, "braking_box", -1, "alpha",
                  to_double(box.alpha_max), to_double(box.alpha_min));
  }
  if (const Status st = check_arc_angle(vehicle, box.alpha_min, 0, d); st != Status::safe) {
    return st;
  }
  if (const Status st = check_arc_angle(vehicle, box.alpha_max, 1, d); st != Status::safe) {
    return st;
  }
  if (box.alpha_max - box.alpha_min > S(kMaxAngleRange)) {
    return reject(d, Status::braking_angle_range_too_wide, "alpha", -1, nullptr,
                  to_double(box.alpha_max - box.alpha_min), kMaxAngleRange);
  }
  const std::int32_t n = vehicle.shape_count;
  const std::int32_t needed = zone_point_count(n, vehicle.arc_segments);
  if (static_cast<std::int32_t>(out.size()) < needed) {
    return reject(d, Status::capacity_exceeded, "points", -1, nullptr, static_cast<double>(out.size()),
                  needed);
  }
  const std::span<const Vec2T<S>> shape(vehicle.shape.data(), static_cast<std::size_t>(n));
  Vec2T<S>* w = out.data();
  for (std::int32_t i = 0; i < n; ++i) {
    w[i] = shape[static_cast<std::size_t>(i)];
  }
  const std::int32_t per_motion = n * (vehicle.arc_segments + 1);
  const S s_corner[2] = {box.s_min, box.s_max};
  const S a_corner[2] = {box.alpha_min, box.alpha_max};
  std::int32_t k = n;
  for (const S& s : s_corner) {
    for (const S& alpha : a_corner) {
      emit_motion_points(shape, vehicle.arc_segments, s, alpha, w + k);
      k += per_motion;
    }
  }
  // Buffer radius. Each part is rounded up by a few ulp so that it bounds its exact value;
  // 1 - cos h is evaluated as 2 sin^2(h/2), which does not cancel for small h.
  const S h = (box.alpha_max - box.alpha_min) / S(2);
  const S s_abs = max_of(abs(box.s_min), abs(box.s_max));
  const S q_a = widen_up(h * h / S(6) * s_abs, 4);
  const S sin_quarter = sin(h / S(2));
  const S q_b = widen_up(S(2) * sin_quarter * sin_quarter * vehicle.max_radius, 4);
  S largest(0);
  for (std::int32_t i = 0; i < needed; ++i) {
    largest = max_of(largest, max_of(abs(w[i].x), abs(w[i].y)));
  }
  // 0.1 % of the largest coordinate (paper §4.6), and at least kMinNumericalMargin (extends
  // SPEC §2): below M ~ 1e-35 m the 0.1 % is subnormal and cannot absorb float's absolute
  // rounding; the floor changes no zone larger than that (no zone of the domain, D >= 1 mm, is
  // near it: it guards direct callers of step 2*).
  const S q_num = max_of(largest / S(1000), S(kMinNumericalMargin));
  radius->q_a = q_a;
  radius->q_b = q_b;
  radius->q_num = q_num;
  radius->q = q_a + q_b + q_num;
  *count = needed;
  return accept(d);
}

}  // namespace sams::detail
