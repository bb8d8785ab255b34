// SPDX-License-Identifier: MIT
// SZ-1, SZ-2, SZ-3 (docs/requirements.md §4), the one sweep of the harness: every footprint
// sample's motion T(lambda s, lambda alpha) p stays in the zone, for (s, alpha) on a grid and at
// random in a braking box (SZ-2), for (v, w) at the analytic extremes, on a grid and at random in
// the velocity box through BM in long double (SZ-3), and for the reference's step-2 blocks in
// conv(R u block) (SZ-1). The motion is oracle::rigid_motion (one transform per (lambda s, lambda
// alpha) for all footprint points); membership is FastZone (containment.hpp). The fuzz targets,
// the suite (properties, `sams replay`, the survey, the evidence) differ only in the SweepPlan.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "judge/containment.hpp"
#include "judge/verdict.hpp"
#include "reference/oracle_swept.hpp"

namespace sams::judge {

/// How many cases a sweep visits. The defaults are the exhaustive plan of the suite; fast() is the
/// fuzz targets' (a budget, and a subset of the footprint from an input-dependent offset).
struct SweepPlan {
  int lambdas = 17;            ///< grid of lambda in [0, 1], both ends
  int random_lambdas = 4;      ///< extra random lambda per configuration (seeded)
  int per_edge = 3;            ///< footprint points strictly inside each edge of conv(R)
  int grid = 5;                ///< per axis of the braking box (SZ-2; corners included)
  int random_configs = 8;      ///< random (s, alpha) in the braking box
  int velocity_grid = 5;       ///< per axis of the velocity box (SZ-3; corners included)
  int random_velocities = 8;   ///< random (v, w) in the velocity box
  std::uint64_t seed = 1;      ///< of every random choice, so that a verdict and its worst case reproduce
  /// Membership tests x hull edges allowed (a big zone checks a subset of the footprint samples,
  /// from an input-dependent offset); unlimited by default.
  std::size_t budget = static_cast<std::size_t>(-1);
  std::uint32_t offset = 0;

  /// The fuzz targets' plan: few lambdas and configurations, one point per edge.
  static SweepPlan fast();
};

/// The worst case of a sweep: holds when no image lies outside the zone (worst_excess <= 0).
using oracle::SweepReport;

/// Folds `r` into `into`: the worse worst case, the cases of both.
void keep_worse(SweepReport* into, const SweepReport& r);

/// SZ-1 of one motion (s, alpha): every footprint sample's T(lambda s, lambda alpha) p in `zone`.
SweepReport sweep_motion(std::span<const P2> footprint, Real s, Real alpha, const FastZone& zone, const SweepPlan& plan);

/// SZ-2: every (s, alpha) of `box` (grid with corners, random).
SweepReport sweep_braking_box(std::span<const P2> footprint, const BrakingBoxT<Real>& box, const FastZone& zone,
                              const SweepPlan& plan);

/// SZ-3: every (v, w) of `velocity` (its analytic extremes {lo, hi, nearest 0} per axis, a grid
/// with corners, random) through BM in long double (judge/bm.hpp; BM* by the MPFR oracle).
SweepReport sweep_velocity_box(const VehicleConfig& config, const VelocityBox& velocity, std::span<const P2> footprint,
                               const FastZone& zone, const SweepPlan& plan);

/// The Verdict of a sweep (unit m, bound 0: the worst image's distance beyond the zone).
Verdict sweep_verdict(const char* requirement, const SweepReport& r, const char* what);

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
