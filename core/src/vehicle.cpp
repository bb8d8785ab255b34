// SPDX-License-Identifier: MIT
// The float instantiation of the configuration checks (compiled with the core's strict flags).
#include "sams/vehicle.hpp"

namespace sams {
template Status validate_vehicle<float>(const VehicleConfig&, Diagnostic*);
template Status prepare_vehicle<float>(const VehicleConfig&, Vehicle*, Diagnostic*);
}  // namespace sams
