// SPDX-License-Identifier: MIT
// A vehicle configuration that owns its arrays: sams::VehicleConfig only holds spans into caller
// memory. One type for every place that builds a configuration (CLI file reader, replay cases,
// property cases, reference inputs, unit tests, the demo vehicle). Header-only and over core's
// types alone, so the unit tests, which link only sams_core, use it too.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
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

/// The words of SPEC §5 `physics.brakes[i].kind`, in the order of BrakeKind's values.
inline constexpr std::array<std::string_view, 4> kBrakeKindNames{"coulomb", "proportional", "power", "viscous"};

/// A float as the case files write it: 9 significant digits (reads back bit for bit), and the
/// strings "NaN", "inf", "-inf" that `sams replay` reads for the non-finite ones.
inline std::string case_float(float f) {
  if (!std::isfinite(f)) return std::isnan(f) ? "\"NaN\"" : (f > 0 ? "\"inf\"" : "\"-inf\"");
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(f));
  return buf;
}

/// The members `, "physics": {...}` (with explicit inertia and centroid: what the core got) and
/// `, "braking_model": "paper"` of a SPEC §5 vehicle file, or "" where the configuration has none;
/// the JSON case writers append them after the vehicle's other fields.
inline std::string physics_members_json(const OwnedConfig& c) {
  std::string out;
  if (c.has_physics) {
    out += ", \"physics\": {\"mass\": " + case_float(c.mass) + ", \"brakes\": [";
    for (std::size_t i = 0; i < c.brakes.size(); ++i) {
      const Brake& b = c.brakes[i];
      const auto kind = static_cast<std::size_t>(b.kind);
      out += std::string(i ? ", " : "") + "{\"at\": [" + case_float(b.at.x) + ", " + case_float(b.at.y) +
             "], \"kind\": " + (kind < kBrakeKindNames.size() ? "\"" + std::string(kBrakeKindNames[kind]) + "\"" : std::to_string(kind)) +
             ", \"c\": " + case_float(b.c) + "}";
    }
    out += "], \"inertia\": " + case_float(c.inertia) + ", \"centroid\": [" + case_float(c.centroid.x) + ", " +
           case_float(c.centroid.y) + "]}";
  }
  if (c.paper_braking_model) {
    out += ", \"braking_model\": \"paper\"";
  }
  return out;
}

}  // namespace sams::reference
