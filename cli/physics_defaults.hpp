// SPDX-License-Identifier: MIT
// The defaults of SPEC §5 `physics`: `inertia` and `centroid`, when the file leaves them out, are
// those of a uniform density over conv(shape).
#pragma once

#include <optional>
#include <string>

#include "config_json.hpp"

namespace sams::cli {

/// Fills in file->inertia (unless `has_inertia`) and file->centroid (unless `has_centroid`) from the
/// exact double area moments of conv(shape) (sim::footprint_of) and file->mass: the centroid
/// rounded to the nearest float32, J about the reference point rounded up (a larger J only
/// enlarges BM*). A shape without area has no such moments: the core's own refusal of the shape
/// if it has one, else config_physics_moments_undefined. Nothing to do without physics.
[[nodiscard]] std::optional<Failure> fill_physics_defaults(bool has_inertia, bool has_centroid,
                                                           const std::string& origin, VehicleFile* file);

}  // namespace sams::cli
