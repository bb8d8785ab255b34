// SPDX-License-Identifier: MIT
// Status codes of the SAMS core: one value per failure kind of the input domain (SPEC §3).
#pragma once

#include <cstddef>
#include <cstdint>

namespace sams {

/// Result of every core function. `safe` is the only success value; every other value names the
/// first domain rule (SPEC §3) that the input breaks. Values are stable: they are written into
/// corpus files and reports.
enum class Status : std::uint8_t {
  safe = 0,                         ///< The zone was computed; every output is valid.
  value_not_finite = 1,             ///< A number is NaN or ±inf.
  shape_empty = 2,                  ///< The footprint has no points.
  shape_too_large = 3,              ///< More footprint points than kMaxShapePoints.
  shape_coordinate_out_of_range = 4,///< |x| or |y| of a footprint point exceeds kMaxCoordinate.
  braking_table_empty = 5,          ///< No braking measurement.
  braking_table_too_large = 6,      ///< More measurements than kMaxMeasurements.
  braking_speed_not_positive = 7,   ///< v_1 <= 0.
  braking_speeds_not_increasing = 8,///< v_j <= v_{j-1}.
  braking_speed_too_high = 9,       ///< v_m above kMaxTableSpeed.
  braking_distance_out_of_range = 10,///< s_j <= 0 or above kMaxBrakingDistance.
  braking_time_too_long = 11,       ///< s_j / v_j above kMaxCharacteristicTime (would overflow).
  braking_table_not_convex = 12,    ///< A slope of the table polyline decreases (breaks A3b).
  latency_out_of_range = 13,        ///< Latency outside [0, kMaxLatency].
  arc_segments_out_of_range = 14,   ///< L outside [kMinArcSegments, kMaxArcSegments].
  velocity_interval_reversed = 15,  ///< v_min > v_max or w_min > w_max.
  speed_out_of_range = 16,          ///< |v| above kMaxSpeed.
  turn_rate_out_of_range = 17,      ///< |w| above kMaxTurnRate.
  speed_beyond_braking_table = 18,  ///< u = sqrt(v^2 + D^2 w^2) above 1.5 v_m at a candidate.
  arc_segments_too_few = 19,        ///< |alpha| / L >= pi/2: the tangent construction fails.
  scanner_unit_out_of_range = 20,   ///< unit outside [kMinScanUnit, kMaxScanUnit].
  scanner_sectors_out_of_range = 21,///< N outside [1, kMaxSectors].
  scanner_fov_out_of_range = 22,    ///< phi_0 or phi_1 outside [-pi, pi].
  scanner_fov_reversed = 23,        ///< phi_0 >= phi_1.
  scanner_outside_shape = 24,       ///< The scanner position is outside conv(shape).
  scan_overflow = 25,               ///< A sector distance beyond kMaxScanUnits units.
  capacity_exceeded = 26,           ///< A caller-provided buffer is too small; nothing was written.
  braking_angle_range_too_wide = 27,///< alpha_max - alpha_min above kMaxAngleRange (one turn).
  buffer_radius_negative = 28,      ///< q < 0 given to step 3* (sampling) by a direct caller.
  shape_too_small = 29,             ///< D = max |R_i| below kMinVehicleRadius (1 mm).
  braking_speed_too_low = 30,       ///< 0 < v_1 below kMinTableSpeed (1 mm/s); v_1 <= 0 is status 7.
  physics_mass_out_of_range = 31,   ///< mass <= 0 or above kMaxMass.
  physics_brakes_empty = 32,        ///< physics without a brake.
  physics_brakes_too_many = 33,     ///< more brakes than kMaxBrakes.
  physics_brake_kind_invalid = 34,  ///< a BrakeKind value that is none of the four kinds.
  physics_brake_viscous = 35,       ///< a viscous brake: excluded by A3b (its stop never ends).
  physics_brake_coefficient_out_of_range = 36,  ///< c <= 0 or above kMaxBrakeCoefficient.
  physics_coordinate_out_of_range = 37,  ///< |x| or |y| of a brake or the centroid above kMaxCoordinate.
  physics_inertia_out_of_range = 38,     ///< J not above m |centroid|^2 (no inertia about the mass centre).
  physics_dissipation_ratio_too_large = 39,  ///< rho above kMaxDissipationRatio in some direction.
};

inline constexpr int kStatusCount = 40;

/// Canonical snake_case name of a status (the JSON `status` field), e.g. "braking_table_not_convex".
[[nodiscard]] const char* status_name(Status status) noexcept;

/// Where and why an input was rejected: the field path (e.g. "braking"), the index within it
/// (-1 when the field is not an array), the member (e.g. "v"; nullptr for none), the offending
/// value and the limit it was compared with (0 for a rule without one: a non-finite value).
struct Diagnostic {
  Status status = Status::safe;
  const char* field = nullptr;
  std::int32_t index = -1;
  const char* member = nullptr;
  double value = 0.0;
  double limit = 0.0;
};

/// Defined in the library sams_text (sams::text), not in sams_core: it formats with snprintf.
/// Writes one sentence that names field, index and value into `buffer` (always NUL-terminated
/// when capacity > 0). Returns the number of characters the full sentence needs.
std::size_t describe(const Diagnostic& diagnostic, char* buffer, std::size_t capacity) noexcept;

}  // namespace sams
