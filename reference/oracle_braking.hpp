// SPDX-License-Identifier: MIT
// Braking-model oracle: BM(v, w) of SPEC §2 step 1, evaluated in MPFR (kReferenceDigits), and the
// braking-box coverage check BM-2.
//
// What it checks (BM-2): for every (v, w) of the velocity box, BM(v, w) lies in the reported box
// [s_min, s_max] x [alpha_min, alpha_max]. Checked at the analytic extremes (below), on a dense
// grid including the corners and the zero crossings, and at random points.
// Analytic extremes: tau(u) = s_hat(u) / u is non-decreasing in u for a convex table through
// (0, 0) (the slope of a chord from the origin of a convex function grows), and u grows with |v|
// and |w|. So s = (tau + dt) v is extreme at v in {v_min, v_max} with |w| largest or smallest,
// i.e. w in {w_min, w_max, the point of [w_min, w_max] nearest 0}, and symmetrically for alpha:
// the 3 x 3 set {v_min, v_max, nearest 0} x {w_min, w_max, nearest 0} holds every extreme.
// BM* (physics) has no such candidates (rho is not monotone): its boxes are judged on the grid and
// the random points, which the callers make dense.
//
// Why it shares no code with core: the formula is written here from SPEC §2 (segment search by
// comparison, slope form of the interpolation, cubic extrapolation s_m u^2 / v_m^3, D from the
// exact footprint), in MPFR, without any of the core's headers or its enclosure widening. The
// comparison is exact: MPFR at 30 digits errs by ~1e-29 relative, while the core's box is
// widened by >= 1 float ulp (6e-8) beyond its own evaluation, so no tolerance is applied.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "reference/mpfr.hpp"
#include "sams/types.hpp"

namespace sams::oracle {

using reference::Mp;

/// BM in MPFR for a float configuration (the values are taken exactly).
class BrakingOracle {
 public:
  explicit BrakingOracle(const VehicleConfig& config);

  /// tau(u), u >= 0, SPEC §2.
  [[nodiscard]] Mp tau(const Mp& u) const;
  /// BM(v, w) = (tau(sqrt(v^2 + D^2 w^2)) + latency) (v, w); with physics (and no
  /// "braking_model": "paper") BM*(v, w) = (rho tau(u*) + latency) (v, w), docs/braking-model.md.
  [[nodiscard]] BrakingConfigT<Mp> bm(const Mp& v, const Mp& w) const;
  [[nodiscard]] const Mp& max_radius() const { return d_; }
  /// Step 1 is BM*: BM-2's analytic extremes (below) hold for BM only.
  [[nodiscard]] bool star() const { return star_; }
  /// BM*'s dissipation ratio rho(v, w) (docs/braking-model.md (4.2)).
  [[nodiscard]] Mp rho(const Mp& v, const Mp& w) const;

 private:
  struct OracleBrake {
    Mp x, y, c;
    int kind;  ///< 0 coulomb, 1 proportional, 2 power (viscous is refused before any oracle runs)
  };
  std::vector<Mp> v_;
  std::vector<Mp> s_;
  Mp latency_;
  Mp d_;
  bool star_ = false;
  Mp e_vw_{0};
  Mp e_ww_{0};
  std::vector<OracleBrake> brakes_;
};

struct BrakingCoverageReport {
  bool holds = true;
  std::size_t checked = 0;
  double worst_excess = 0;  ///< largest distance outside the box over all samples (m or rad); <= 0 holds
  double worst_v = 0;       ///< the (v, w) of the worst sample
  double worst_w = 0;
  const char* worst_bound = "";  ///< "s_min", "s_max", "alpha_min" or "alpha_max"
};

/// BM-2 for `reported` against the velocity box, with `grid` x `grid` grid points and `random`
/// uniform random points (seeded), plus the analytic extremes.
BrakingCoverageReport check_braking_box(const VehicleConfig& config, const VelocityBox& velocity,
                                        const BrakingBox& reported, int grid = 21, int random = 200,
                                        std::uint64_t seed = 1);

}  // namespace sams::oracle
