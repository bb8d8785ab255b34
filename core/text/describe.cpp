// SPDX-License-Identifier: MIT
// The sentence of a diagnostic (sams::describe). A library of its own, sams_text: formatting
// numbers takes snprintf, and newlib's pulls dtoa and with it malloc, so the core library
// stays free of stdio and heap and a firmware that prints no sentences links neither.
#include <cstdio>

#include "sams/capacity.hpp"
#include "sams/status.hpp"

namespace sams {

namespace {

// What the rule demands, completed by the limit: "<where> = <value> <rule> <limit>".
// One row per status, however long its sentence, so that the switch reads as the table it is.
// clang-format off
const char* rule_text(Status status) noexcept {
  switch (status) {
    case Status::safe: return "is accepted";
    case Status::value_not_finite: return "is not a finite number";
    case Status::shape_empty: return "has no points; at least";
    case Status::shape_too_large: return "points is more than the maximum";
    case Status::shape_coordinate_out_of_range: return "is beyond the coordinate limit of +/-";
    case Status::braking_table_empty: return "has no measurements; at least";
    case Status::braking_table_too_large: return "measurements is more than the maximum";
    case Status::braking_speed_not_positive: return "must be greater than";
    case Status::braking_speeds_not_increasing: return "must be greater than the previous speed";
    case Status::braking_speed_too_high: return "is above the highest table speed";
    case Status::braking_distance_out_of_range: return "must be in (0, 1000] m, limit";
    case Status::braking_time_too_long: return "s is above the characteristic-time limit";
    case Status::braking_table_not_convex: return "is below the previous slope (the table must be convex, assumption A3b), which is";
    case Status::latency_out_of_range: return "s must be in [0, 10] s, limit";
    case Status::arc_segments_out_of_range: return "must be in [5, " SAMS_CAPACITY_TEXT(SAMS_MAX_ARC_SEGMENTS) "], limit";
    case Status::velocity_interval_reversed: return "is below the lower end";
    case Status::speed_out_of_range: return "m/s is beyond the speed limit of +/-";
    case Status::turn_rate_out_of_range: return "rad/s is beyond the turn-rate limit of +/-";
    case Status::speed_beyond_braking_table: return "m/s (equivalent straight speed) is beyond 1.5 v_m of the braking table =";
    case Status::arc_segments_too_few: return "rad needs more arc segments: |alpha| must stay below L pi/2 =";
    case Status::scanner_unit_out_of_range: return "m must be in [1e-6, 1] m, limit";
    case Status::scanner_sectors_out_of_range: return "must be in [1, " SAMS_CAPACITY_TEXT(SAMS_MAX_SECTORS) "], limit";
    case Status::scanner_fov_out_of_range: return "rad is outside [-pi, pi], limit";
    case Status::scanner_fov_reversed: return "rad must be greater than fov[0] =";
    case Status::scanner_outside_shape: return "is outside the convex hull of the shape";
    case Status::scan_overflow: return "units is beyond the scan's range (float32 resolution), limit";
    case Status::capacity_exceeded: return "is the capacity given, but it needs";
    case Status::braking_angle_range_too_wide: return "rad of heading range is more than one turn (the zone would be meaningless), limit";
    case Status::buffer_radius_negative: return "m is negative: a buffer radius must be at least";
    case Status::shape_too_small: return "m is the vehicle's size D = max |R_i|, below the smallest vehicle radius (1 mm), limit";
    case Status::braking_speed_too_low: return "m/s is below the lowest first table speed (1 mm/s), limit";
    case Status::physics_mass_out_of_range: return "kg must be in (0, 1e6] kg, limit";
    case Status::physics_brakes_empty: return "brakes; physics needs at least";
    case Status::physics_brakes_too_many: return "brakes is more than the maximum";
    case Status::physics_brake_kind_invalid: return "is not a brake kind (0 coulomb, 1 proportional, 2 power, 3 viscous); at most";
    case Status::physics_brake_viscous: return "is a viscous brake, which assumption A3b excludes (braking by c w^2 alone never ends); allowed kinds below";
    case Status::physics_brake_coefficient_out_of_range: return "must be in (0, 1e7], limit";
    case Status::physics_coordinate_out_of_range: return "m is beyond the coordinate limit of +/-";
    case Status::physics_inertia_out_of_range: return "kg m^2 must exceed m |centroid|^2 (the inertia about the mass centre must be positive) =";
    case Status::physics_dissipation_ratio_too_large: return "is the largest ratio of straight to curved dissipation at equal energy (brakes of one kind at one point of the y axis let the vehicle turn almost without braking), limit";
  }
  return "is invalid";
}
// clang-format on

}  // namespace

std::size_t describe(const Diagnostic& d, char* buffer, std::size_t capacity) noexcept {
  char where[96];
  if (d.index >= 0 && d.member != nullptr) {
    std::snprintf(where, sizeof where, "%s[%d].%s", d.field, static_cast<int>(d.index), d.member);
  } else if (d.index >= 0) {
    std::snprintf(where, sizeof where, "%s[%d]", d.field != nullptr ? d.field : "input",
                  static_cast<int>(d.index));
  } else if (d.member != nullptr) {
    std::snprintf(where, sizeof where, "%s.%s", d.field != nullptr ? d.field : "input", d.member);
  } else {
    std::snprintf(where, sizeof where, "%s", d.field != nullptr ? d.field : "input");
  }
  // Values are printed so that they round-trip as float (9 digits); limits are float constants
  // or values derived from the input, for which 7 digits say enough.
  const int written =
      d.status == Status::scanner_outside_shape
          ? std::snprintf(buffer, capacity, "%s: %s = (%.9g, %.9g) is outside the convex hull of the shape.",
                          status_name(d.status), where, d.value, d.limit)
          : std::snprintf(buffer, capacity, "%s: %s = %.9g %s %.7g.", status_name(d.status), where, d.value,
                          rule_text(d.status), d.limit);
  return written < 0 ? 0 : static_cast<std::size_t>(written);
}

}  // namespace sams
