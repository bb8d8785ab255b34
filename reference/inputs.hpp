// SPDX-License-Identifier: MIT
// Owned test inputs (a float vehicle configuration and a velocity box): the demo vehicle's boxes
// and a seeded generator over the SPEC §3 domain, shared by the tests and the probes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "reference/owned_config.hpp"
#include "sams/types.hpp"

namespace sams::reference {

/// The vehicle (config() is a view into it: keep the Input alive while the view is used), a name
/// and the velocity box.
struct Input : OwnedConfig {
  std::string name;
  VelocityBox velocity{};

  /// {"name":..., "config": <SPEC §5 vehicle file>, "v": [v_min, v_max], "w": [w_min, w_max]},
  /// floats with 9 significant digits (they round-trip): save "config" as a file and run
  /// `sams compare --config FILE --v v_min:v_max --w w_min:w_max` to replay.
  [[nodiscard]] std::string to_json() const;
  /// The inverse of to_json (also accepts a bare SPEC §5 vehicle file as "config"); throws
  /// std::runtime_error on malformed text.
  static Input from_json(const std::string& text);
};

/// The demo vehicle (scenes/demo_vehicle.hpp) with the boxes straight (encoder error around
/// w = 0), straight_exact (w = 0), curve (the bench box), spin, reverse, standstill, wide and
/// fast (u beyond v_m, in the cubic extrapolation).
std::vector<Input> demo_inputs();

/// A random input for `seed` (deterministic): convex, non-convex, unsorted, duplicate and
/// degenerate footprints (1..64 points) with the scanner inside conv(footprint) (often on a
/// corner), convex tables of 1..9 measurements, latency 0..0.3 s, L 5..16, boxes from +-2 %
/// encoder error, wide, spin, reverse, standstill and near 1.5 v_m. Some inputs fall just outside
/// the domain through float rounding (a table or a scanner on an edge); the core rejects them.
Input random_input(std::uint64_t seed);

}  // namespace sams::reference
