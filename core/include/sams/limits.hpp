// SPDX-License-Identifier: MIT
// The input domain of SPEC §3, each limit with the reason it exists.
#pragma once

#include <cstdint>

#include "sams/capacity.hpp"

namespace sams {

/// Footprint points; bounds the zone size K = n + 4 n (L + 1) and the stack arrays of the core.
/// This and the other capacities (measurements, L, N) are the build's (sams/capacity.hpp).
inline constexpr std::int32_t kMaxShapePoints = SAMS_MAX_SHAPE_POINTS;
/// |x|, |y| of a footprint point in metres: vehicles, not buildings.
inline constexpr float kMaxCoordinate = 100.0f;
/// Smallest vehicle size D = max_i |R_i| in metres (SPEC §3): no vehicle is smaller than a
/// millimetre, and toward the subnormal range float32 rounds in absolute steps that outgrow the
/// 0.1 % margin; the limit keeps every zone many orders of magnitude clear of that. The rule is
/// decided exactly (no rounding) on the float coordinates against this float constant, 0.001f =
/// 0.00100000005 m (the float nearest 1 mm lies above it): a D in [1 mm, 0.001f) is rejected, the
/// conservative side; a point written as 0.001 (read as 0.001f) is accepted.
inline constexpr float kMinVehicleRadius = 0.001f;
/// Braking measurements per table.
inline constexpr std::int32_t kMaxMeasurements = SAMS_MAX_MEASUREMENTS;
/// Lowest first table speed v_1 in m/s (SPEC §3): a braking measurement below 1 mm/s says
/// nothing a vehicle brakes from, and near float's subnormal speeds every product in step 1*
/// rounds in absolute steps. For a float v_1 the test v_1 >= 0.001f is the decimal rule exactly
/// (no float lies between 0.001 and 0.001f).
inline constexpr float kMinTableSpeed = 0.001f;
/// Highest table speed v_m in m/s.
inline constexpr float kMaxTableSpeed = 30.0f;
/// Largest measured braking distance s_j in metres.
inline constexpr float kMaxBrakingDistance = 1000.0f;
/// Largest s_j / v_j in seconds (extends SPEC §3): a tiny v_1 with a normal s_1 would make the
/// characteristic time s_1 / v_1 overflow float. By convexity s_j / v_j grows with j, so the bound
/// on every entry bounds every characteristic time inside the table; 1000 s is far beyond any
/// braking vehicle (30 m/s at 0.015 m/s^2).
inline constexpr float kMaxCharacteristicTime = 1000.0f;
/// Latency in seconds.
inline constexpr float kMaxLatency = 10.0f;
/// Arc segments L: at least 5 (the paper's L > 4); at most 64 to bound K.
inline constexpr std::int32_t kMinArcSegments = 5;
inline constexpr std::int32_t kMaxArcSegments = SAMS_MAX_ARC_SEGMENTS;
inline constexpr std::int32_t kDefaultArcSegments = 8;
/// |v| in m/s and |w| in rad/s of the velocity box.
inline constexpr float kMaxSpeed = 30.0f;
inline constexpr float kMaxTurnRate = 20.0f;
/// u = sqrt(v^2 + D^2 w^2) may exceed v_m by at most this factor: beyond it the table says nothing.
inline constexpr float kMaxExtrapolation = 1.5f;
/// Scanner: distance unit in metres, and number of sectors.
inline constexpr float kMinScanUnit = 1e-6f;
inline constexpr float kMaxScanUnit = 1.0f;
inline constexpr std::int32_t kMaxSectors = SAMS_MAX_SECTORS;
/// Largest sector distance, and largest |coordinate| of the zone, in scan units (extends SPEC
/// §3's "fits Int32"): float32's W and q carry ~4e-7 relative error, so beyond ~2.5e6 units d_j
/// cannot stay within 1 unit of the exact zone (NUM-1). 2^20 keeps a factor 2.4: 1 km at 1 mm,
/// 1 m at 1 um.
inline constexpr std::int32_t kMaxScanUnits = 1 << 20;
/// Widest braking box heading range alpha_max - alpha_min in rad (extends SPEC §3): beyond one
/// full turn the heading is unknown, q_A = h^2/6 max|s| outgrows the zone's points by orders of
/// magnitude (tens of km around a vehicle-sized W) and float32 can no longer hold q within
/// NUM-1. Within one turn q <= ~15 max|W|.
inline constexpr float kMaxAngleRange = 6.28318530717958647692f;
/// pi and pi/2 as the domain checks use them, the same constants for every scalar type so that
/// the reference accepts exactly the float core's domain: the float nearest pi (3.14159274, above
/// pi), so that a configuration that writes pi is accepted.
inline constexpr float kPi = 3.14159265358979323846f;
inline constexpr float kHalfPi = 1.57079632679489661923f;

/// Physics of BM* (SPEC §2 "Step 1 with physics", §5 `physics`). Brakes per vehicle: a vehicle
/// has a few wheels; 16 bounds the prepared vehicle's arrays and the cost of preparing it.
inline constexpr std::int32_t kMaxBrakes = 16;
/// Largest mass in kg and largest brake coefficient (N, N s/m or W by kind). BM* uses only the
/// ratios J/m and c_k / C: the limits keep every product of them far inside float's range.
inline constexpr float kMaxMass = 1.0e6f;
inline constexpr float kMaxBrakeCoefficient = 1.0e7f;
/// Largest ratio of straight to curved dissipation at equal energy (rho, docs/braking-model.md)
/// over all directions of motion. A larger one means the brakes of one kind sit at (or next to)
/// one point of the y axis, about which the vehicle can turn almost without braking: the model
/// would stretch the zone by that factor. Refusing says so instead.
inline constexpr float kMaxDissipationRatio = 1000.0f;
/// Direction sectors of the prepared rho bounds (a multiple of 4: each quadrant of (v, D w) has
/// kBmStarSectors / 4 sectors of equal diamond angle).
inline constexpr std::int32_t kBmStarSectors = 64;
/// Step 1* with BM*: each quadrant part of the velocity box is cut into at most this many parts
/// per axis when its directions span more than two sectors.
inline constexpr std::int32_t kBmStarSubdivisions = 4;

/// Floor of the numerical margin q_num in metres (extends SPEC §2): 0.1 % of a zone smaller
/// than ~1e-35 m is subnormal, where float rounds in absolute steps larger than the margin.
inline constexpr float kMinNumericalMargin = 1e-30f;

/// Sizes of the caller-provided buffers.
[[nodiscard]] constexpr std::int32_t zone_point_count(std::int32_t n, std::int32_t arc_segments) {
  return n + 4 * n * (arc_segments + 1);
}
inline constexpr std::int32_t kMaxZonePoints = zone_point_count(kMaxShapePoints, kMaxArcSegments);
/// Andrew's monotone chain pushes every point at most once per chain, so the hull of K points
/// needs at most 2 K slots while it is built (the result has at most K vertices).
[[nodiscard]] constexpr std::int32_t hull_capacity(std::int32_t point_count) { return 2 * point_count; }

}  // namespace sams
