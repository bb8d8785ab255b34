// SPDX-License-Identifier: MIT
#include "physics_defaults.hpp"

#include <cmath>
#include <limits>

#include "reference/simulator.hpp"
#include "sams/vehicle.hpp"

namespace sams::cli {

std::optional<Failure> fill_physics_defaults(bool has_inertia, bool has_centroid, const std::string& origin,
                                             VehicleFile* file) {
  if (!file->has_physics || (has_inertia && has_centroid)) {
    return std::nullopt;
  }
  const sim::Footprint fp = sim::footprint_of(file->shape);
  if (!(fp.area > 0.0)) {
    // An empty or too small shape is the core's to name; a shape the core takes but that has no
    // area (collinear points) leaves the mass distribution to the file.
    VehicleFile shape_only = *file;
    shape_only.has_physics = false;
    Diagnostic why;
    if (validate_vehicle(shape_only.view(), &why) != Status::safe) {
      return core_failure(why);
    }
    const char* st = status::kPhysicsMomentsUndefined;
    return Failure{st, std::string(st) + ": " + origin +
                           ": conv(shape) has no area, so physics has no default inertia and centroid; give "
                           "physics.inertia and physics.centroid."};
  }
  if (!has_centroid) {
    file->centroid = Vec2{static_cast<float>(fp.cx), static_cast<float>(fp.cy)};  // to nearest
  }
  if (!has_inertia) {
    // |shape| <= 1e2 and mass <= 1e6 keep J far inside float32; beyond them the core refuses the
    // shape or the mass before it looks at J, so an overflow may become +inf.
    const double j = fp.inertia_about(file->mass, 0.0, 0.0);
    constexpr double kFloatMax = std::numeric_limits<float>::max();
    float up = std::numeric_limits<float>::infinity();
    if (std::fabs(j) <= kFloatMax) {
      up = static_cast<float>(j);
      if (static_cast<double>(up) < j) {
        up = std::nextafter(up, std::numeric_limits<float>::infinity());
      }
    }
    file->inertia = up;
  }
  return std::nullopt;
}

}  // namespace sams::cli
