// SPDX-License-Identifier: MIT
// Step 1 (braking model) and step 1* (braking box of a velocity box).
#pragma once

#include "sams/detail/braking_model_impl.hpp"
#include "sams/status.hpp"
#include "sams/types.hpp"

namespace sams {

/// Characteristic time tau(u) of the vehicle's table for u >= 0 (SPEC §2 step 1).
template <class S>
[[nodiscard]] S characteristic_time(const VehicleT<S>& vehicle, const S& u) {
  return detail::characteristic_time(vehicle, u);
}

/// BM(v, w) = (tau(u) + latency) (v, w) with u = sqrt(v^2 + D^2 w^2).
/// Fails with value_not_finite, speed_out_of_range, turn_rate_out_of_range or
/// speed_beyond_braking_table (u > 1.5 v_m).
template <class S>
[[nodiscard]] Status braking_model(const VehicleT<S>& vehicle, const S& v, const S& w,
                                   BrakingConfigT<S>* out, Diagnostic* d = nullptr) {
  return detail::braking_model(vehicle, v, w, out, d);
}

/// Step 1*: [s_min, s_max] x [alpha_min, alpha_max] over the candidates {v_min, (0), v_max} x
/// {w_min, (0), w_max}, each evaluated as a rounding enclosure, so the box contains the exact BM of
/// every (v, w) of the velocity box (BM-2). Fails as braking_model, or velocity_interval_reversed.
template <class S>
[[nodiscard]] Status braking_model_interval(const VehicleT<S>& vehicle, const VelocityBoxT<S>& box,
                                            BrakingBoxT<S>* out, Diagnostic* d = nullptr) {
  return detail::braking_model_interval(vehicle, box, out, d);
}

extern template float characteristic_time<float>(const Vehicle&, const float&);
extern template Status braking_model<float>(const Vehicle&, const float&, const float&, BrakingConfig*,
                                            Diagnostic*);
extern template Status braking_model_interval<float>(const Vehicle&, const VelocityBox&, BrakingBox*,
                                                     Diagnostic*);

}  // namespace sams
