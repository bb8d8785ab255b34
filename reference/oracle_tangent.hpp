// SPDX-License-Identifier: MIT
// Tangent-polygon oracle: step 2*'s points are the paper's construction (Fig. 8), not merely a
// superset of the arcs. SZ-1 and SZ-2 check containment, which a zone too large still passes;
// this checks each point against its exact position, so a wrong tangent factor (tan(beta) for
// tan(beta/2)), a wrong sub-arc count or a swapped motion is caught without the reference
// (which shares the core's template and would share its bug).
//
// Each footprint point p moves under T(lambda s, lambda alpha) on an arc of angle alpha around
// c = (0, s / alpha). Its L sub-arcs of angle beta = alpha / L have tangent intersections
// c + R((j + 1/2) beta) (p - c) / cos(beta / 2), j = 0 .. L-1, and the arc ends at c + R(alpha)(p - c);
// for alpha = 0 the arc is the segment to p + (s, 0) and the points are p + ((j + 1/2) s / L, 0).
// Evaluated in long double from SPEC §1 alone.
#pragma once

#include <cstdint>
#include <span>

#include "sams/types.hpp"

namespace sams::oracle {

struct TangentReport {
  bool holds = true;
  long double worst = 0;      ///< largest |W_k - exact| / allowed over all points
  long double bound = 1;
  std::int32_t worst_index = -1;
  Vec2 worst_point{};         ///< W at worst_index
  long double exact_x = 0, exact_y = 0;
};

/// `w` is step 2*'s output for the braking box (s_min, s_max, alpha_min, alpha_max): the footprint,
/// then the four corner motions (s_min, alpha_min), (s_min, alpha_max), (s_max, alpha_min),
/// (s_max, alpha_max), each n (L + 1) points, footprint point by footprint point. Allowed per
/// point: 2^-17 (some 128 float32 ulps) of the motion's scale max |R| + |s|, plus 2^-140 m.
TangentReport check_tangent_points(std::span<const Vec2> shape, std::int32_t arc_segments, const BrakingBox& box,
                                   std::span<const Vec2> w);

}  // namespace sams::oracle
