// SPDX-License-Identifier: MIT
// `sams replay`: every check of SPEC §4 that one input can be judged by, on the float32 core.
// Not production code (allocates, MPFR, exceptions allowed; none leaves main).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "judge/alloc_count.hpp"
#include "sams/types.hpp"
#include "sams/vehicle.hpp"

namespace sams::cli {

struct ReplayCheck {
  std::string id;       ///< "SZ-2", "NUM-1", ..., or "domain"
  std::string verdict;  ///< "pass", "fail" or "not-run"
  std::string detail;   ///< one sentence: what was checked, the worst value, where
  std::optional<double> worst;  ///< the check's worst figure (its unit is in `detail`), if it has one
};

/// SPEC §3 restated (cli/replay_checks.cpp, long double and the reference's own hull and BM; no
/// core code): "inside", "outside" or "borderline" (a rule within rounding of its limit, which
/// the float core may decide either way).
struct DomainVerdict {
  std::string verdict = "inside";
  std::vector<std::string> broken;      ///< the rules broken, e.g. "latency = 11 > 10 s"
  std::vector<std::string> borderline;  ///< rules within rounding of their limit
  std::vector<std::string> not_evaluated;  ///< rules that could not be judged (a prerequisite broken)
  std::vector<Status> statuses;         ///< the statuses that name a broken or borderline rule
};

struct ReplayOptions {
  /// Test hook (SAMS_REPLAY_BREAK=q_half): halve q of the float32 zone before the oracles and the
  /// comparison see it, so that the tests can prove that a broken zone makes replay fail.
  bool break_q_half = false;
};

struct ReplayResult {
  std::string status;            ///< the float32 core's status name
  std::string reference_status;  ///< the MPFR reference's status name ("" when it was not run)
  DomainVerdict domain;
  std::vector<ReplayCheck> checks;

  [[nodiscard]] std::vector<std::string> failing() const;
};

/// Runs every check on the input. Takes seconds at most (MPFR reference and oracles once).
ReplayResult run_replay_checks(const VehicleConfig& config, const VelocityBox& box, const ReplayOptions& options);

/// BM-1 (replay_bm1.cpp, the one TU that instantiates braking_model for MPFR): float32
/// braking_model against the MPFR instantiation at the analytic extremes and a 5 x 5 grid of the box.
ReplayCheck check_bm1(const VehicleConfig& config, const VelocityBox& box, const Vehicle& vehicle);

}  // namespace sams::cli
