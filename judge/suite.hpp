// SPDX-License-Identifier: MIT
// Every judge of one computed zone: BM-2 (reference/oracle_braking.hpp), SZ-1, SZ-2, SZ-3
// (judge/sweep.hpp), SC-1 (judge/sc1.hpp). What each oracle checks and why it shares no
// code with core is in its own header.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "reference/oracle_braking.hpp"
#include "judge/sc1.hpp"
#include "judge/verdict.hpp"
#include "reference/oracle_points.hpp"
#include "judge/sweep.hpp"
#include "reference/reference.hpp"

namespace sams::judge {

using oracle::BrakingCoverageReport;

struct SuiteOptions {
  SweepPlan sweep{};  ///< the exhaustive plan by default
  int bm_grid = 21;
  int bm_random = 200;
  int scan_sampling = 0;  ///< SC-1 cross-check rays per sector (0: off)
  Depth depth = Depth::exhaustive;  ///< SC-1: every sector (exhaustive) or a budgeted subset

  /// A lighter plan for many inputs (the MPFR fuzz target, the random-input suite test): nine
  /// lambdas, a 3 x 3 box grid, two points per edge. T(lambda s, lambda alpha) is affine for fixed
  /// lambda, so the footprint's vertices decide; the edge points check that argument.
  static SuiteOptions sampled();
};

struct SuiteReport {
  BrakingCoverageReport bm2;   ///< zone.box against the oracle's BM over the velocity box
  SweepReport sz1;             ///< step 2 of the reference (the four corner blocks of W_ref and the
                               ///< box centre), q = 0: the algorithm's geometry, exactly
  SweepReport sz2;             ///< the zone under test, A(W; q), over zone.box
  SweepReport sz2_margin_free; ///< the reference zone without q_num, A(W_ref; q_A + q_B), over its box
  SweepReport sz3;             ///< the zone under test over the velocity box, through the oracle's BM
  bool has_scan = false;
  Verdict sc1;                 ///< zone.scan against the exact extents of A(W; q) (judge_sc1)

  [[nodiscard]] bool holds() const;
  /// BM-2, SZ-1, SZ-2 (twice: the zone and the margin-free reference zone), SZ-3, SC-1.
  [[nodiscard]] std::vector<Verdict> verdicts() const;
  /// One line per requirement with its verdict and worst value.
  [[nodiscard]] std::string summary() const;
};

/// Runs every oracle on `zone` (normally the float32 core's; a test may hand in a broken one).
/// `ref` is the MPFR reference of the same input, for SZ-1 and the margin-free SZ-2. Both must be
/// `safe`.
SuiteReport check_zone(const VehicleConfig& config, const VelocityBox& velocity,
                       const reference::ReferenceZone<float>& zone,
                       const reference::ReferenceZone<reference::Mp>& ref,
                       const SuiteOptions& options = {});

using oracle::to_oracle_points;

/// BM-2's Verdict from the MPFR oracle's coverage report (judge_bm2 and the suite).
Verdict bm2_verdict(const BrakingCoverageReport& r);

}  // namespace sams::judge
