// SPDX-License-Identifier: MIT
// SZ-1, SZ-2, SZ-3 on the fuzz targets' budget (docs/requirements.md §4): every footprint sample's
// motion T(lambda s, lambda alpha) p stays in the zone, on a grid of the braking box (SZ-2), of the
// velocity box through BM in long double (SZ-3), and for the reference's step-2 blocks in
// conv(R u block) (SZ-1). The motion is oracle::rigid_motion (one transform per (lambda s, lambda
// alpha) for all footprint points); membership is FastZone (containment.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "judge/containment.hpp"
#include "judge/verdict.hpp"

namespace sams::judge {

struct SweepPlan {
  int lambdas = 5;         ///< grid of lambda in [0, 1], both ends
  int random_lambdas = 1;  ///< extra random lambda per configuration (seeded)
  int per_edge = 1;        ///< footprint points inside each edge of conv(R)
  int grid = 3;            ///< per axis of the braking box (SZ-2; corners included)
  int random_configs = 2;  ///< random (s, alpha) in the braking box
  int velocity_grid = 2;   ///< per axis - 1 of the velocity box (SZ-3, BM in long double)
  /// Membership tests x hull edges allowed (a big zone checks a subset of the footprint samples,
  /// from an input-dependent offset); unlimited by default.
  std::size_t budget = static_cast<std::size_t>(-1);
  std::uint32_t offset = 0;
};


/// SZ-2 over the float braking box and SZ-3 over the velocity box, on A(W; q) of the float zone.
std::vector<Verdict> judge_sweeps(const VehicleConfig& config, const VelocityBox& velocity,
                                  const reference::ReferenceZone<float>& zone, const FastZone& a, const SweepPlan& plan);

/// SZ-1 (paper Fig. 8) on the reference's step 2: W_ref holds R, then the four corner motions
/// (s_min, a_min), (s_min, a_max), (s_max, a_min), (s_max, a_max), n (L + 1) points each; every
/// footprint sample's motion stays in conv(R u block) (q = 0).
Verdict judge_sz1_blocks(const VehicleConfig& config, std::span<const P2> w_ref, const BrakingBoxT<Real>& box,
                         const SweepPlan& plan);

/// SZ-2 of a zone given by its points and q over a braking box (e.g. the margin-free reference
/// zone A(W_ref; q_A + q_B) over the reference box).
Verdict judge_box_sweep(const VehicleConfig& config, const FastZone& zone, const BrakingBoxT<Real>& box,
                        const SweepPlan& plan, const char* requirement);

/// oracle::rigid_motion against oracle::motion_about_centre (an independent form of T, a
/// self-check): empty when they agree.
std::string cross_check_motion(std::span<const P2> footprint, Real s, Real alpha);

}  // namespace sams::judge
