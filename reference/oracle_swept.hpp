// SPDX-License-Identifier: MIT
// Swept-arc oracle: the area the vehicle sweeps while braking lies in the zone (SZ-1, SZ-2, SZ-3).
//
// What it checks: for sampled lambda in [0, 1] (a uniform grid with both ends, plus random values),
// footprint boundary points p (the vertices of conv(R) and points along its edges: T(lambda s,
// lambda alpha) is affine for fixed lambda, so conv(R)'s image is the hull of these images), and
// braking configurations (s, alpha):
//   SZ-1  one configuration; the zone is conv(R u step-2 points) with q = 0;
//   SZ-2  (s, alpha) over the whole braking box: a grid including the corners, plus random ones;
//   SZ-3  end to end: (v, w) over the velocity box (grid with corners, the analytic extremes of
//         oracle_braking.hpp, random), mapped to (s, alpha) by the MPFR BrakingOracle (latency
//         included: the vehicle drives dt and brakes on the same arc),
// that T(lambda s, lambda alpha) p is in the given zone (ConvexZone::contains).
//
// Why it shares no code with core: the motion is oracle::motion (SPEC §1 from scratch), the
// membership is oracle::ConvexZone (own hull and distance), BM is oracle::BrakingOracle; the core
// supplies only the zone under test (its W and q), which is the thing being checked.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "reference/oracle_geometry.hpp"
#include "sams/types.hpp"

namespace sams::oracle {

struct SweepOptions {
  int lambdas = 17;        ///< grid points of lambda in [0, 1], both ends included
  int random_lambdas = 4;  ///< extra random lambda per configuration
  int per_edge = 3;        ///< footprint points strictly inside each hull edge
  int grid = 5;            ///< grid per axis of the braking (SZ-2) or velocity (SZ-3) box
  int random_configs = 8;  ///< random (s, alpha) or (v, w) inside the box
  std::uint64_t seed = 1;
};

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

/// SZ-1: the motion (s, alpha) of every footprint sample stays in `zone`.
SweepReport check_motion(std::span<const P2> footprint, Real s, Real alpha, const ConvexZone& zone,
                         const SweepOptions& options = {});

/// SZ-2: every configuration of `box` (grid with corners, random).
SweepReport check_braking_box_sweep(std::span<const P2> footprint, const BrakingBoxT<Real>& box,
                                    const ConvexZone& zone, const SweepOptions& options = {});

/// SZ-3: every (v, w) of `velocity` through the oracle's own BM.
SweepReport check_velocity_sweep(const VehicleConfig& config, const VelocityBox& velocity,
                                 const ConvexZone& zone, const SweepOptions& options = {});

}  // namespace sams::oracle
