// SPDX-License-Identifier: MIT
// Vehicle configuration: validation against SPEC §3 and preparation, once per configuration.
#pragma once

#include "sams/detail/vehicle_impl.hpp"
#include "sams/status.hpp"
#include "sams/types.hpp"

namespace sams {

/// Checks every configuration rule of SPEC §3 (shape, braking table, latency, arc segments,
/// scanner) before any arithmetic on the values. Returns the first rule broken, with `d` naming
/// field, index and value; `safe` when the configuration is in the domain.
template <class S>
[[nodiscard]] Status validate_vehicle(const VehicleConfigT<S>& config, Diagnostic* d = nullptr) {
  return detail::validate_vehicle(config, d);
}

/// validate_vehicle, then copies the configuration into `vehicle` with the derived constants
/// (D = max |R_i|, the scanner's sector rays). `vehicle` is written only when the result is safe.
template <class S>
[[nodiscard]] Status prepare_vehicle(const VehicleConfigT<S>& config, VehicleT<S>* vehicle,
                                     Diagnostic* d = nullptr) {
  return detail::prepare_vehicle(config, vehicle, d);
}

extern template Status validate_vehicle<float>(const VehicleConfig&, Diagnostic*);
extern template Status prepare_vehicle<float>(const VehicleConfig&, Vehicle*, Diagnostic*);

}  // namespace sams
