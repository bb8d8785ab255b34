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
    return o;
  }
};

}  // namespace sams::reference
