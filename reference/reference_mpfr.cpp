// SPDX-License-Identifier: MIT
// The MPFR instantiation of the core algorithm: the only translation unit that instantiates the
// core templates for Mp (they compile slowly).
#include "reference/detail/run_zone.hpp"
#include "reference/mpfr.hpp"

namespace sams::reference {

ReferenceZone<Mp> reference_zone_mpfr(const VehicleConfig& config, const VelocityBox& velocity) {
  return detail::run_zone<Mp>(config, velocity);
}

Status reference_motion_points_mpfr(const VehicleConfig& config, const Mp& s, const Mp& alpha,
                                    std::vector<Vec2T<Mp>>* out) {
  return detail::run_motion_points<Mp>(config, s, alpha, out);
}

CycleCost measure_cycle_mpfr(const VehicleConfig& config, const VelocityBox& velocity, int repeats) {
  return detail::measure_cycle<Mp>(config, velocity, repeats);
}

}  // namespace sams::reference
