// SPDX-License-Identifier: MIT
// NUM-1 and NUM-2: the float32 core against the MPFR reference on one input.
//
// Normalised errors (1.0 = exactly at the bound; NUM-1 holds when every one is <= 1):
// - s_min, s_max, q and every coordinate of every W_k: |f32 - ref| / (0.001 * scale), scale = the
//   largest infinity-norm coordinate of the reference W (SPEC §4 NUM-1: 0.1 % of the largest
//   coordinate for points, the same absolute bound for q; s is a length of the same zone).
// - alpha_min, alpha_max: |f32 - ref| / (0.001 * max(|alpha_min,ref|, |alpha_max,ref|, 1e-3 rad)).
//   Why: alpha is an angle, not a coordinate, so the 0.1 % is taken of the angles themselves; the
//   floor of 1 mrad keeps a straight box (alpha ~ 0, where float returns a few ulp of a tiny
//   number, or exactly 0) from being judged by the relative error of a value without physical
//   size. At the floor, the allowed 1e-6 rad moves a point at distance r by 1e-6 r, a thousandth
//   of the point bound 1e-3 r; above it, an alpha error within the bound moves the far end of the
//   motion by at most 1e-3 |alpha| (|s| + D), the order of the point bound.
// - d_j: |f32 - ref| in units (bound 1).
// NUM-2: A(W_ref; q_A,ref + q_B,ref) within A(W_f32; q_f32), by oracle::check_contains (own hull,
// own geometry, long double; see oracle_geometry.hpp).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "reference/reference.hpp"

namespace sams::reference {

struct ScalarError {
  const char* name = "";
  double f32 = 0;
  double ref = 0;
  double error = 0;  ///< normalised
};

struct Comparison {
  Status status_f32 = Status::safe;
  Status status_ref = Status::safe;
  bool compared = false;     ///< both statuses safe, outputs compared
  double scale = 0;          ///< largest |coordinate| of the reference W (m)
  double point_bound = 0;    ///< 0.001 * scale (m): the bound of points, q and s
  double alpha_bound = 0;    ///< 0.001 * max(|alpha bounds|, 1e-3) (rad)
  std::vector<ScalarError> scalars;               ///< s_min, s_max, alpha_min, alpha_max, q
  std::vector<std::array<double, 2>> point_errors;  ///< per W_k: x and y, normalised
  std::vector<double> scan_errors;                ///< per d_j: |f32 - ref| in units
  std::string worst_name = "none";  ///< e.g. "W[12].y", "d[37]", "q"; "status" on a status mismatch
  int worst_index = -1;             ///< k or j of the worst, -1 for a scalar
  double worst_error = 0;           ///< its normalised error
  bool num1_holds = false;          ///< statuses equal and (not compared or every error <= 1)

  bool num2_checked = false;
  bool num2_holds = false;
  double num2_inner_q = 0;       ///< q_A,ref + q_B,ref (m)
  double num2_worst_excess = 0;  ///< largest distance (m) of A(W_ref; inner q) outside the f32 zone; <= 0 holds
  std::size_t num2_points = 0;   ///< boundary points checked
};

/// Compares two computed zones (statuses, and outputs when both are safe); NUM-2 when both safe.
Comparison compare_zones(const ReferenceZone<float>& f32, const ReferenceZone<Mp>& ref);

/// Runs the float32 core and the MPFR reference on one input and compares them.
Comparison compare(const VehicleConfig& config, const VelocityBox& velocity);

/// The comparison as one JSON object (for `sams compare`): statuses, bounds, every scalar with its
/// f32/ref values and error, per-point and per-sector errors, the worst, num1_holds and NUM-2.
std::string comparison_json(const Comparison& comparison);

}  // namespace sams::reference
