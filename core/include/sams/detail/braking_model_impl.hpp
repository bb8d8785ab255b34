// SPDX-License-Identifier: MIT
// Step 1 (braking model BM) and step 1* (its extremes over a velocity box), paper §5.2-5.4.1.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "sams/detail/braking_star_impl.hpp"
#include "sams/detail/common.hpp"
#include "sams/detail/soft_wide.hpp"
#include "sams/types.hpp"

namespace sams::detail {

/// tau(u) = s_hat(u) / u for u >= 0 (SPEC §2): constant s_1 / v_1 below v_1 (no division by u),
/// linear interpolation of the table, cubic extrapolation s_m u^2 / v_m^3 above v_m; evaluated in
/// the number type T of u (S itself, or Wide for the enclosures of step 1*).
/// The interpolation uses the fraction f = (u - v_{j-1}) / (v_j - v_{j-1}) in [0, 1] instead of
/// the slope: the slope of two close measurements can overflow float, the fraction cannot.
template <class S, class T>
T characteristic_time_as(const VehicleT<S>& vehicle, const T& u) {
  const auto& table = vehicle.braking;
  const std::int32_t m = vehicle.braking_count;
  const T v1 = static_cast<T>(table[0].v);
  if (u <= v1) {
    return wide_div(static_cast<T>(table[0].s), v1);
  }
  for (std::int32_t j = 1; j < m; ++j) {
    const T lo_v = static_cast<T>(table[static_cast<std::size_t>(j - 1)].v);
    const T hi_v = static_cast<T>(table[static_cast<std::size_t>(j)].v);
    if (u <= hi_v) {
      const T lo_s = static_cast<T>(table[static_cast<std::size_t>(j - 1)].s);
      const T hi_s = static_cast<T>(table[static_cast<std::size_t>(j)].s);
      T f = wide_div(u - lo_v, hi_v - lo_v);
      f = max_of(T(0), min_of(T(1), f));
      const T s_hat = lo_s + (hi_s - lo_s) * f;
      return wide_div(s_hat, u);
    }
  }
  const T last_v = static_cast<T>(table[static_cast<std::size_t>(m - 1)].v);
  const T last_s = static_cast<T>(table[static_cast<std::size_t>(m - 1)].s);
  const T ratio = wide_div(u, last_v);  // <= 1.5 in the domain; written so that v_m^3 cannot underflow
  return wide_div(last_s, last_v) * (ratio * ratio);
}

template <class S>
S characteristic_time(const VehicleT<S>& vehicle, const S& u) {
  return characteristic_time_as(vehicle, u);
}

/// Equivalent straight speed u = sqrt(v^2 + D^2 w^2), paper eq. (10), in the type T.
template <class S, class T>
T equivalent_speed_as(const VehicleT<S>& vehicle, const S& v, const S& w) {
  const T tv = static_cast<T>(v);
  // D in the precision of the evaluation: the Wide value for an enclosure, float D otherwise.
  T radius;
  if constexpr (std::is_same_v<T, WideOf<S>>) {
    radius = vehicle.max_radius_wide;
  } else {
    radius = static_cast<T>(vehicle.max_radius);
  }
  const T dw = radius * static_cast<T>(w);
  return wide_sqrt(tv * tv + dw * dw);
}

/// 1.5 v_m in Wide, where the product of a float and 3/2 is exact, so the limit never exceeds
/// 1.5 v_m (IN-1). In float it rounds, up as well as down (by half an ulp, at any speed).
template <class S>
WideOf<S> speed_limit(const VehicleT<S>& vehicle) {
  using W = WideOf<S>;
  return static_cast<W>(vehicle.braking[static_cast<std::size_t>(vehicle.braking_count - 1)].v) *
         (W(3) / W(2));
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

/// BM(v, w) = (tau(u) + latency) (v, w), paper eq. (24); with physics BM*(v, w) =
/// (rho tau(u*) + latency) (v, w) (docs/braking-model.md (4.6)).
template <class S>
Status braking_model(const VehicleT<S>& vehicle, const S& v, const S& w, BrakingConfigT<S>* out,
                     Diagnostic* d) {
  if (const Status st = check_velocity(v, w, "velocity", -1, d); st != Status::safe) {
    return st;
  }
  using W = WideOf<S>;
  const W limit = speed_limit(vehicle);
  W u(0);
  W tau(0);
  if (vehicle.uses_physics) {  // BM*: u is the energy-equivalent speed u*, tau stretched by rho
    tau = star_time(vehicle, static_cast<W>(v), static_cast<W>(w), &u);
  } else {
    u = equivalent_speed_as<S, W>(vehicle, v, w);
  }
  if (u > limit) {
    return reject(d, Status::speed_beyond_braking_table, "velocity", -1, "u", to_double(u),
                  to_double(limit));
  }
  if (!vehicle.uses_physics) {
    tau = characteristic_time_as(vehicle, u);
  }
  const W time = tau + static_cast<W>(vehicle.latency);
  out->s = static_cast<S>(time * static_cast<W>(v));
  out->alpha = static_cast<S>(time * static_cast<W>(w));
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

/// Step 1*. Each candidate is evaluated in Wide precision as an enclosure and the bounds are
/// rounded outward to S: u is bracketed by its rounding error (a few ulp of Wide), tau is
/// monotone in u for a convex table, so tau(u_lo) and tau(u_hi), each widened by its own rounding,
/// bracket the exact tau; the products with v and w are widened once more. The box therefore
/// contains BM(v, w) evaluated exactly (BM-2). Wide matters for float: near and below FLT_MIN float
/// products round in absolute steps that a relative widening cannot cover; in double, products
/// of float values stay far above the subnormal range.
template <class S>
Status braking_model_interval(const VehicleT<S>& vehicle, const VelocityBoxT<S>& box,
                              BrakingBoxT<S>* out, Diagnostic* d) {
  using W = WideOf<S>;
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
  if (vehicle.uses_physics) {
    return braking_star_interval(vehicle, box, out, speed_limit(vehicle), d);
  }
  S vs[3];
  S ws[3];
  const std::int32_t nv = interval_candidates(box.v_min, box.v_max, vs);
  const std::int32_t nw = interval_candidates(box.w_min, box.w_max, ws);
  const W limit = speed_limit(vehicle);
  const W latency = static_cast<W>(vehicle.latency);
  BoxAccumulator<W> acc;
  for (std::int32_t i = 0; i < nv; ++i) {
    for (std::int32_t j = 0; j < nw; ++j) {
      const W v = static_cast<W>(vs[i]);
      const W w = static_cast<W>(ws[j]);
      const W u = equivalent_speed_as<S, W>(vehicle, vs[i], ws[j]);
      if (u > limit) {
        return reject(d, Status::speed_beyond_braking_table, "velocity", -1, "u", to_double(u),
                      to_double(limit));
      }
      const W tau_lo = widen_down(characteristic_time_as(vehicle, widen_down(u, 4)), 4);
      const W tau_hi = widen_up(characteristic_time_as(vehicle, widen_up(u, 4)), 4);
      const W time_lo = widen_down(tau_lo + latency, 1);
      const W time_hi = widen_up(tau_hi + latency, 1);
      // v * time is monotone in time; which end is lower depends on the sign of v.
      const W s_a = v * time_lo;
      const W s_b = v * time_hi;
      const W a_a = w * time_lo;
      const W a_b = w * time_hi;
      const W s_lo = widen_down(min_of(s_a, s_b), 1);
      const W s_hi = widen_up(max_of(s_a, s_b), 1);
      acc.add(s_lo, s_hi, widen_down(min_of(a_a, a_b), 1), widen_up(max_of(a_a, a_b), 1));
    }
  }
  *out = BrakingBoxT<S>{round_down<S>(acc.s_min), round_up<S>(acc.s_max), round_down<S>(acc.a_min),
                        round_up<S>(acc.a_max)};
  return accept(d);
}

}  // namespace sams::detail
