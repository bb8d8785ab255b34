// SPDX-License-Identifier: MIT
// The whole cycle: step 1* -> step 2* -> convex hull -> step 3* (when there is a scanner).
#pragma once

#include "sams/braking_model.hpp"
#include "sams/convex_hull.hpp"
#include "sams/detail/pipeline_impl.hpp"
#include "sams/safety_zone.hpp"
#include "sams/sampling.hpp"
#include "sams/status.hpp"
#include "sams/types.hpp"
#include "sams/vehicle.hpp"

namespace sams {

/// One cycle for a prepared vehicle and a velocity box. Checks every buffer's capacity before it
/// writes anything, then the velocity box (SPEC §3), then computes. On `safe`, `zone` and the
/// buffers hold the braking box, W, q, conv(W) and the scan. On any other status the zone is
/// empty and must not be used: the caller has to stop the vehicle.
template <class S>
[[nodiscard]] Status compute_zone(const VehicleT<S>& vehicle, const VelocityBoxT<S>& velocity,
                                  const ZoneBuffersT<S>& buffers, ZoneT<S>* zone,
                                  Diagnostic* d = nullptr) {
  return detail::compute_zone(vehicle, velocity, buffers, zone, d);
}

using ZoneBuffers = ZoneBuffersT<float>;
using Zone = ZoneT<float>;
using ZoneStorage = ZoneStorageT<float>;

extern template Status compute_zone<float>(const Vehicle&, const VelocityBox&, const ZoneBuffers&, Zone*,
                                           Diagnostic*);

}  // namespace sams
