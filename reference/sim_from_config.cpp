// SPDX-License-Identifier: MIT
#include "reference/sim_from_config.hpp"

namespace sams::sim {

SimVehicle sim_vehicle_of(const VehicleConfig& config) {
  SimVehicle v;
  v.shape.assign(config.shape.begin(), config.shape.end());
  v.v_max = config.braking.empty() ? 0.0 : double{config.braking.back().v};
  if (!config.has_physics) {
    return v;
  }
  const PhysicsConfig& p = config.physics;
  v.mass = p.mass;
  for (const sams::Brake& b : p.brakes) {
    v.brakes.push_back(Brake{b.at.x, b.at.y, b.kind, b.c});
  }
  v.explicit_moments = true;
  v.inertia = p.inertia;
  v.cx = p.centroid.x;
  v.cy = p.centroid.y;
  return v;
}

}  // namespace sams::sim
