// SPDX-License-Identifier: MIT
// Step 1 (braking model BM) and step 1* (its extremes over a velocity box), paper §5.2-5.4.1.
#pragma once

#include <cmath>
#include <cstdint>

#include "sams/detail/common.hpp"
#include "sams/types.hpp"

namespace sams::detail {

/// tau(u) = s_hat(u) / u for u >= 0 (SPEC §2): constant s_1 / v_1 below v_1 (no division by u),
/// linear interpolation of the table, cubic extrapolation s_m u^2 / v_m^3 above v_m.
/// The interpolation uses the fraction f = (u - v_{j-1}) / (v_j - v_{j-1}) in [0, 1] instead of
/// the slope: the slope of two close measurements can overflow float, the fraction cannot.
template <class S>
S characteristic_time(const VehicleT<S>& vehicle, const S& u) {
  const auto& table = vehicle.braking;
  const std::int32_t m = vehicle.braking_count;
  if (u <= table[0].v) {
    return table[0].s / table[0].v;
  }
  for (std::int32_t j = 1; j < m; ++j) {
    const auto& lo = table[static_cast<std::size_t>(j - 1)];
    const auto& hi = table[static_cast<std::size_t>(j)];
    if (u <= hi.v) {
      S f = (u - lo.v) / (hi.v - lo.v);
      f = max_of(S(0), min_of(S(1), f));
      const S s_hat = lo.s + (hi.s - lo.s) * f;
      return s_hat / u;
    }
  }
  const auto& last = table[static_cast<std::size_t>(m - 1)];
  const S ratio = u / last.v;  // <= 1.5 in the domain; written so that v_m^3 cannot underflow
  return (last.s / last.v) * (ratio * ratio);
}

/// Equivalent straight speed u = sqrt(v^2 + D^2 w^2), paper eq. (10).
template <class S>
S equivalent_speed(const VehicleT<S>& vehicle, const S& v, const S& w) {
  using std::sqrt;
  const S dw = vehicle.max_radius * w;
  return sqrt(v * v + dw * dw);
}

template <class S>
S speed_limit(const VehicleT<S>& vehicle) {
  return vehicle.braking[static_cast<std::size_t>(vehicle.braking_count - 1)].v *
         (S(3) / S(2));
}

template <class S>
Status check_velocity(const S& v, const S& w, const char* field, std::int32_t index, Diagnostic* d) {
  using std::abs;
  if (!is_finite(v)) {
    return reject(d, Status::value_not_finite, field, index, "v", to_double(v), 0.0);
  }
  if (!is_finite(w)) {
    return reject(d, Status::value_not_finite, field, index, "w", to_double(w), 0.0);
  }
  if (abs(v) > S(kMaxSpeed)) {
    return reject(d, Status::speed_out_of_range, field, index, "v", to_double(v), kMaxSpeed);
  }
  if (abs(w) > S(kMaxTurnRate)) {
    return reject(d, Status::turn_rate_out_of_range, field, index, "w", to_double(w), kMaxTurnRate);
  }
  return Status::safe;
}

/// BM(v, w) = (tau(u) + latency) (v, w), paper eq. (24).
template <class S>
Status braking_model(const VehicleT<S>& vehicle, const S& v, const S& w, BrakingConfigT<S>* out,
                     Diagnostic* d) {
  if (const Status st = check_velocity(v, w, "velocity", -1, d); st != Status::safe) {
    return st;
  }
  const S u = equivalent_speed(vehicle, v, w);
  if (u > speed_limit(vehicle)) {
    return reject(d, Status::speed_beyond_braking_table, "velocity", -1, "u", to_double(u),
                  to_double(speed_limit(vehicle)));
  }
  const S time = detail::characteristic_time(vehicle, u) + vehicle.latency;
  out->s = time * v;
  out->alpha = time * w;
  return accept(d);
}

/// The candidate speeds of eqs. (43)-(44): both ends, and 0 when the interval contains it.
template <class S>
std::int32_t interval_candidates(const S& lo, const S& hi, S (&out)[3]) {
  std::int32_t count = 0;
  out[count++] = lo;
  if (lo < S(0) && S(0) < hi) {
    out[count++] = S(0);
  }
  if (hi != lo) {
    out[count++] = hi;
  }
  return count;
}

/// Step 1*. Each candidate is evaluated as an enclosure: u is bracketed by its rounding error
/// (<= 4 ulp: two products, a sum, a square root and D's own error), tau is monotone in u for a
/// convex table, so tau(u_lo) and tau(u_hi), each widened by its own rounding (<= 3 ulp), bracket
/// the exact tau; the products with v and w are widened once more. The box therefore contains
/// BM(v, w) evaluated exactly (BM-2), not only as float would round it; the widening is 16 ulp at
/// most, far below NUM-1's 0.1 %.
template <class S>
Status braking_model_interval(const VehicleT<S>& vehicle, const VelocityBoxT<S>& box,
                              BrakingBoxT<S>* out, Diagnostic* d) {
  if (const Status st = check_velocity(box.v_min, box.w_min, "velocity", 0, d); st != Status::safe) {
    return st;
  }
  if (const Status st = check_velocity(box.v_max, box.w_max, "velocity", 1, d); st != Status::safe) {
    return st;
  }
  if (box.v_max < box.v_min) {
    return reject(d, Status::velocity_interval_reversed, "velocity", 1, "v", to_double(box.v_max),
                  to_double(box.v_min));
  }
  if (box.w_max < box.w_min) {
    return reject(d, Status::velocity_interval_reversed, "velocity", 1, "w", to_double(box.w_max),
                  to_double(box.w_min));
  }
  S vs[3];
  S ws[3];
  const std::int32_t nv = interval_candidates(box.v_min, box.v_max, vs);
  const std::int32_t nw = interval_candidates(box.w_min, box.w_max, ws);
  const S limit = speed_limit(vehicle);
  bool first = true;
  for (std::int32_t i = 0; i < nv; ++i) {
    for (std::int32_t j = 0; j < nw; ++j) {
      const S& v = vs[i];
      const S& w = ws[j];
      const S u = equivalent_speed(vehicle, v, w);
      if (u > limit) {
        return reject(d, Status::speed_beyond_braking_table, "velocity", -1, "u",
                      to_double(u), to_double(limit));
      }
      const S tau_lo = widen_down(detail::characteristic_time(vehicle, widen_down(u, 4)), 3);
      const S tau_hi = widen_up(detail::characteristic_time(vehicle, widen_up(u, 4)), 3);
      const S time_lo = widen_down(tau_lo + vehicle.latency, 1);
      const S time_hi = widen_up(tau_hi + vehicle.latency, 1);
      // v * time is monotone in time; which end is lower depends on the sign of v.
      const S s_a = v * time_lo;
      const S s_b = v * time_hi;
      const S a_a = w * time_lo;
      const S a_b = w * time_hi;
      const S s_lo = widen_down(min_of(s_a, s_b), 1);
      const S s_hi = widen_up(max_of(s_a, s_b), 1);
      const S a_lo = widen_down(min_of(a_a, a_b), 1);
      const S a_hi = widen_up(max_of(a_a, a_b), 1);
      if (first) {
        *out = BrakingBoxT<S>{s_lo, s_hi, a_lo, a_hi};
        first = false;
      } else {
        out->s_min = min_of(out->s_min, s_lo);
        out->s_max = max_of(out->s_max, s_hi);
        out->alpha_min = min_of(out->alpha_min, a_lo);
        out->alpha_max = max_of(out->alpha_max, a_hi);
      }
    }
  }
  return accept(d);
}

}  // namespace sams::detail
