// SPDX-License-Identifier: MIT
// A vehicle configuration that owns its arrays: sams::VehicleConfig only holds spans into caller
// memory. One type for every place that builds a configuration (CLI file reader, replay cases,
// property cases, reference inputs, unit tests, the demo vehicle). Header-only and over core's
// types alone, so the unit tests, which link only sams_core, use it too.
#pragma once

#include <cstdint>
#include <vector>

#include "sams/types.hpp"

namespace sams::reference {

struct OwnedConfig {
  std::vector<Vec2> shape;
  std::vector<BrakingMeasurement> braking;
  float latency = 0.0f;
  std::int32_t arc_segments = kDefaultArcSegments;
  bool has_scanner = false;
  ScannerConfig scanner{};
  /// SPEC §5 `physics` with explicit moments (a file's defaults are filled in by its reader).
  bool has_physics = false;
  float mass = 0.0f;
  std::vector<Brake> brakes;
  float inertia = 0.0f;
  Vec2 centroid{};
  bool paper_braking_model = false;

  /// A view whose spans point into this object's vectors: valid while this object lives and its
  /// vectors are not resized.
  [[nodiscard]] VehicleConfig config() const {
    VehicleConfig c;
    c.shape = shape;
    c.braking = braking;
    c.latency = latency;
    c.arc_segments = arc_segments;
    c.has_scanner = has_scanner;
    c.scanner = scanner;
    c.has_physics = has_physics;
    c.physics = PhysicsConfig{mass, brakes, inertia, centroid};
    c.paper_braking_model = paper_braking_model;
    return c;
  }

  /// A copy of `view` that owns what its spans point to.
  [[nodiscard]] static OwnedConfig from(const VehicleConfig& view) {
    OwnedConfig o;
    o.shape.assign(view.shape.begin(), view.shape.end());
    o.braking.assign(view.braking.begin(), view.braking.end());
    o.latency = view.latency;
    o.arc_segments = view.arc_segments;
    o.has_scanner = view.has_scanner;
    o.scanner = view.scanner;
    o.has_physics = view.has_physics;
    o.mass = view.physics.mass;
    o.brakes.assign(view.physics.brakes.begin(), view.physics.brakes.end());
    o.inertia = view.physics.inertia;
    o.centroid = view.physics.centroid;
    o.paper_braking_model = view.paper_braking_model;
    return o;
  }
};

}  // namespace sams::reference
