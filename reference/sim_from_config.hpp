// SPDX-License-Identifier: MIT
// The §6.2 simulator's vehicle of a zone vehicle configuration with `physics` (SPEC §5): the vehicle
// that BM-3 judges BM* against, and what `sams simulate` brakes for a zone vehicle file.
#pragma once

#include "reference/simulator.hpp"
#include "sams/types.hpp"

namespace sams::sim {

/// The shape, the mass, v_max = the braking table's last speed (0 for an empty table), the brakes
/// as doubles (exact: every float is a double), and the configuration's inertia and centroid as
/// explicit moments, copied exactly (so the simulator brakes the mass distribution BM* was given,
/// not the uniform one). Without physics the mass is 0 and there are no brakes: the simulator
/// refuses such a vehicle (bad_vehicle).
[[nodiscard]] SimVehicle sim_vehicle_of(const VehicleConfig& config);

}  // namespace sams::sim
