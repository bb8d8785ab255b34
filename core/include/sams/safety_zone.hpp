// SPDX-License-Identifier: MIT
// Step 2 (points covering one braking motion) and step 2* (zone of a braking box).
#pragma once

#include <span>

#include "sams/detail/safety_zone_impl.hpp"
#include "sams/status.hpp"
#include "sams/types.hpp"

namespace sams {

/// Step 2: writes n (L + 1) points into `out` (for each R_i: T(j s/L, j alpha/L) V0, j < L, then
/// T(s, alpha) R_i); conv(R u points) contains every arc of the motion (SZ-1).
/// Fails with value_not_finite, arc_segments_too_few (|alpha|/L >= pi/2) or capacity_exceeded.
template <class S>
[[nodiscard]] Status safety_zone(const VehicleT<S>& vehicle, const BrakingConfigT<S>& config,
                                 std::span<Vec2T<S>> out, std::int32_t* count, Diagnostic* d = nullptr) {
  return detail::safety_zone(vehicle, config, out, count, d);
}

/// Step 2*: W = R then the points of the four corner motions (K = n + 4 n (L + 1)), and the
/// buffer radius q = q_A + q_B + q_num; A(W; q) contains every motion of the box (SZ-2).
template <class S>
[[nodiscard]] Status safety_zone_interval(const VehicleT<S>& vehicle, const BrakingBoxT<S>& box,
                                          std::span<Vec2T<S>> out, std::int32_t* count,
                                          BufferRadiusT<S>* radius, Diagnostic* d = nullptr) {
  return detail::safety_zone_interval(vehicle, box, out, count, radius, d);
}

/// The rigid motion T(s, alpha) applied to p (SPEC §1).
template <class S>
[[nodiscard]] Vec2T<S> apply_motion(const S& s, const S& alpha, const Vec2T<S>& p) {
  return detail::make_motion(s, alpha).apply(p);
}

extern template Status safety_zone<float>(const Vehicle&, const BrakingConfig&, std::span<Vec2>,
                                          std::int32_t*, Diagnostic*);
extern template Status safety_zone_interval<float>(const Vehicle&, const BrakingBox&, std::span<Vec2>,
                                                   std::int32_t*, BufferRadius*, Diagnostic*);
extern template Vec2 apply_motion<float>(const float&, const float&, const Vec2&);

}  // namespace sams
