// SPDX-License-Identifier: MIT
// Status names. No stdio here: the text of a diagnostic is in core/text/ (library sams_text).
#include "sams/status.hpp"

namespace sams {

const char* status_name(Status status) noexcept {
  switch (status) {
    case Status::safe: return "safe";
    case Status::value_not_finite: return "value_not_finite";
    case Status::shape_empty: return "shape_empty";
    case Status::shape_too_large: return "shape_too_large";
    case Status::shape_coordinate_out_of_range: return "shape_coordinate_out_of_range";
    case Status::braking_table_empty: return "braking_table_empty";
    case Status::braking_table_too_large: return "braking_table_too_large";
    case Status::braking_speed_not_positive: return "braking_speed_not_positive";
    case Status::braking_speeds_not_increasing: return "braking_speeds_not_increasing";
    case Status::braking_speed_too_high: return "braking_speed_too_high";
    case Status::braking_distance_out_of_range: return "braking_distance_out_of_range";
    case Status::braking_time_too_long: return "braking_time_too_long";
    case Status::braking_table_not_convex: return "braking_table_not_convex";
    case Status::latency_out_of_range: return "latency_out_of_range";
    case Status::arc_segments_out_of_range: return "arc_segments_out_of_range";
    case Status::velocity_interval_reversed: return "velocity_interval_reversed";
    case Status::speed_out_of_range: return "speed_out_of_range";
    case Status::turn_rate_out_of_range: return "turn_rate_out_of_range";
    case Status::speed_beyond_braking_table: return "speed_beyond_braking_table";
    case Status::arc_segments_too_few: return "arc_segments_too_few";
    case Status::scanner_unit_out_of_range: return "scanner_unit_out_of_range";
    case Status::scanner_sectors_out_of_range: return "scanner_sectors_out_of_range";
    case Status::scanner_fov_out_of_range: return "scanner_fov_out_of_range";
    case Status::scanner_fov_reversed: return "scanner_fov_reversed";
    case Status::scanner_outside_shape: return "scanner_outside_shape";
    case Status::scan_overflow: return "scan_overflow";
    case Status::capacity_exceeded: return "capacity_exceeded";
    case Status::braking_angle_range_too_wide: return "braking_angle_range_too_wide";
    case Status::buffer_radius_negative: return "buffer_radius_negative";
    case Status::shape_too_small: return "shape_too_small";
    case Status::braking_speed_too_low: return "braking_speed_too_low";
    case Status::physics_mass_out_of_range: return "physics_mass_out_of_range";
    case Status::physics_brakes_empty: return "physics_brakes_empty";
    case Status::physics_brakes_too_many: return "physics_brakes_too_many";
    case Status::physics_brake_kind_invalid: return "physics_brake_kind_invalid";
    case Status::physics_brake_viscous: return "physics_brake_viscous";
    case Status::physics_brake_coefficient_out_of_range: return "physics_brake_coefficient_out_of_range";
    case Status::physics_coordinate_out_of_range: return "physics_coordinate_out_of_range";
    case Status::physics_inertia_out_of_range: return "physics_inertia_out_of_range";
    case Status::physics_dissipation_ratio_too_large: return "physics_dissipation_ratio_too_large";
  }
  return "unknown_status";
}

}  // namespace sams
