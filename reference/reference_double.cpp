// SPDX-License-Identifier: MIT
// The double instantiation of the core algorithm, and the float32 core with owned output.
#include "reference/detail/run_zone.hpp"

namespace sams::reference {

ReferenceZone<float> core_zone_f32(const VehicleConfig& config, const VelocityBox& velocity) {
  // Uses sams_core's explicit float instantiations (the headers declare them extern).
  return detail::run_zone<float>(config, velocity);
}

ReferenceZone<double> reference_zone_double(const VehicleConfig& config, const VelocityBox& velocity) {
  return detail::run_zone<double>(config, velocity);
}

CycleCost measure_cycle_f32(const VehicleConfig& config, const VelocityBox& velocity, int repeats) {
  return detail::measure_cycle<float>(config, velocity, repeats);
}

CycleCost measure_cycle_double(const VehicleConfig& config, const VelocityBox& velocity, int repeats) {
  return detail::measure_cycle<double>(config, velocity, repeats);
}

}  // namespace sams::reference
