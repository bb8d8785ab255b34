// SPDX-License-Identifier: MIT
// The swept-arc oracle's pieces: the footprint samples whose motions SZ-1, SZ-2 and SZ-3 follow,
// and the worst case of a sweep. The sweeps themselves are judge/sweep.hpp (one implementation,
// its depth a SweepPlan).
//
// The footprint: the vertices of conv(R) (own exact hull, no core code) and points along its
// edges; T(lambda s, lambda alpha) is affine for fixed lambda, so conv(R)'s image is the hull of
// these images, and the vertices decide (the edge points check that argument).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "reference/oracle_geometry.hpp"
#include "sams/types.hpp"

namespace sams::oracle {

struct SweepReport {
  bool holds = true;
  std::size_t checked = 0;
  Real worst_excess = 0;  ///< max of dist - q - tolerance (> 0: a point outside the zone)
  Real s = 0;             ///< where the worst point came from
  Real alpha = 0;
  Real lambda = 0;
  P2 footprint_point{};
  P2 image{};
};

/// The vertices of conv(shape) (own hull) and per_edge points strictly inside each of its edges.
std::vector<P2> footprint_samples(std::span<const Vec2> shape, int per_edge);

}  // namespace sams::oracle
