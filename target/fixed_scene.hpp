// SPDX-License-Identifier: MIT
// One fixed scene of the target program: a vehicle configuration and a velocity box, as plain
// constant arrays (the generated target_scenes.hpp holds them), so that host and target read
// the same bits without a file system or a JSON reader.
#pragma once

#include <cstdint>

#include "sams/types.hpp"

namespace sams::target {

struct FixedScene {
  const char* name;
  const Vec2* shape;
  std::int32_t shape_count;
  const BrakingMeasurement* braking;
  std::int32_t braking_count;
  float latency;
  std::int32_t arc_segments;
  bool has_scanner;
  ScannerConfig scanner;
  VelocityBox velocity;
};

}  // namespace sams::target
