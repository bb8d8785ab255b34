// SPDX-License-Identifier: MIT
// NUM-1 (docs/requirements.md §4): every float32 output within its bound of the high-precision
// reference run on the same input. The one definition of NUM-1's bounds: properties, fuzz
// targets, `sams compare`, `sams replay`, the survey and the evidence call compare_zones.
//
// Normalised errors (1.0 = exactly at the bound; NUM-1 holds when every one is <= 1):
// - s_min, s_max, q and every coordinate of every W_k: |f32 - ref| / (kNum1PointRelative scale),
//   scale = the largest infinity-norm coordinate of the reference W (0.1 % of the largest
//   coordinate for points, the same absolute bound for q; s is a length of the same zone).
// - alpha_min, alpha_max: |f32 - ref| / (kNum1PointRelative max(|alpha_min,ref|, |alpha_max,ref|,
//   kNum1AlphaFloor)). alpha is an angle, so the 0.1 % is taken of the angles themselves; the floor
//   of 1 mrad keeps a straight box (alpha ~ 0) from being judged by the relative error of a value
//   without physical size: the allowed 1e-6 rad moves a point at distance r by 1e-6 r, a thousandth
//   of the point bound.
// - d_j (second revision): the distance in units of d_j from the exact scan of the float32 zone
//   itself, ceil(extent_j(A(W_f32; q_f32)) / unit) (bound kNum1ScanUnits). Step 3* alone is judged:
//   at a grazing ray the extents of A(W_f32; q_f32) and of the reference zone differ by up to
//   (t/q) ulp(M)/2, which no float32 W avoids; the reference zone is covered by NUM-2 and SC-1.
//   The exact extent carries the oracle's rounding (kRelativeTolerance of the extent), so the exact
//   scan is an interval [ceil((e - tol)/unit), ceil((e + tol)/unit)] and the error is d_j's
//   distance from it.
// The reference may be MPFR (the reference of NUM-1) or double (the fuzz target zone_diff: the
// same algorithm, 2^-53 instead of 2^-100, both far below the bounds).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "judge/verdict.hpp"
#include "reference/reference.hpp"

namespace sams::judge {

/// Points, q and s: 0.1 % of the largest coordinate of the reference W.
inline constexpr double kNum1PointRelative = 0.001;
/// alpha: 0.1 % of the larger |alpha| bound, but never of less than 1 mrad.
inline constexpr double kNum1AlphaFloor = 1e-3;
/// d_j: one unit from the exact scan of the float32 zone.
inline constexpr double kNum1ScanUnits = 1;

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
  double point_bound = 0;    ///< kNum1PointRelative * scale (m): the bound of points, q and s
  double alpha_bound = 0;    ///< kNum1PointRelative * max(|alpha bounds|, kNum1AlphaFloor) (rad)
  std::vector<ScalarError> scalars;                 ///< s_min, s_max, alpha_min, alpha_max, q
  std::vector<std::array<double, 2>> point_errors;  ///< per W_k: x and y, normalised
  std::vector<double> scan_errors;                  ///< per d_j: units from the exact scan of the f32 zone
  std::vector<double> exact_scan;                   ///< per d_j: extent_j(A(W_f32; q_f32)) / unit
  std::string worst_name = "none";  ///< e.g. "W[12].y", "d[37]", "q"; "status" on a status mismatch
  int worst_index = -1;             ///< k or j of the worst, -1 for a scalar
  double worst_error = 0;           ///< its normalised error
  bool num1_holds = false;          ///< statuses equal and (not compared or every error <= 1)

  bool num2_checked = false;
  bool num2_holds = false;
  double num2_inner_q = 0;       ///< q_A,ref + q_B,ref (m)
  double num2_worst_excess = 0;  ///< largest distance (m) of A(W_ref; inner q) outside the f32 zone; <= 0 holds
  std::size_t num2_points = 0;   ///< boundary points checked

  /// NUM-1 as a Verdict (worst normalised error against the bound 1).
  [[nodiscard]] Verdict num1() const;
  /// NUM-2 as a Verdict (worst excess in m against 0).
  [[nodiscard]] Verdict num2() const;
};

struct ScanGeometry;
class FastZone;

struct CompareOptions {
  Depth depth = Depth::exhaustive;
  /// fast: NUM-2's hard points within `budget` membership tests x hull edges, and the d_j of every
  /// stride-th sector with (N + 1) x hull within `scan_budget` (as Sc1Options::budget, so that a
  /// caller judging SC-1 on the same geometry and offset visits the same sectors, each once), from
  /// `offset`.
  std::size_t budget = 200000;
  std::size_t scan_budget = 20000;
  std::uint32_t offset = 0;
  /// The scan geometry of A(W_f32; q_f32) when the caller has it already (SC-1 uses the same).
  ScanGeometry* scan = nullptr;
  /// A(W_f32; q_f32) as a FastZone when the caller has it already (the sweeps use the same).
  const FastZone* zone = nullptr;
};

/// Compares two computed zones of `config` (statuses, and outputs when both are safe); NUM-2 when
/// both are safe; the d_j when the configuration has a scanner.
template <class R>
Comparison compare_zones(const reference::ReferenceZone<float>& f32, const reference::ReferenceZone<R>& ref,
                         const VehicleConfig& config, const CompareOptions& options = {});

/// Runs the float32 core and the MPFR reference on one input and compares them.
Comparison compare(const VehicleConfig& config, const VelocityBox& velocity);

/// The comparison as one JSON object (for `sams compare`): statuses, bounds, every scalar with its
/// f32/ref values and error, per-point and per-sector errors, the worst, num1_holds and NUM-2.
std::string comparison_json(const Comparison& comparison);

}  // namespace sams::judge
