// SPDX-License-Identifier: MIT
// Scan-coverage oracle (SC-1): the laser-scan form d_j against the zone's exact radial extent.
//
// What it checks: for each sector j = [phi_0 + j Delta, phi_0 + (j+1) Delta] of the scanner frame,
// the exact largest distance from the scanner of a point of A(hull; q) inside the sector, and
//   covered:  d_j unit >= extent_j            (A(W; q) within the field of view is inside the scan),
//   tight:    d_j unit <= 1.002 extent_j + unit (the allowed excess of SPEC §2 step 3*).
// The exact extent: the farthest point of A inside a closed sector is on a sector boundary ray or
// is a local maximum of |x| on the boundary of A strictly inside the sector; there the outward
// normal is x/|x|, so x = P + q x/|x| for the support point P, which must then point along x: x is
// the far point of the arc of a hull vertex P whose direction lies in the sector, |x| = |P| + q.
// (On an offset edge |x| is convex, it has no interior maximum.) So
//   extent_j = max(ray(phi_j), ray(phi_{j+1}), max{|P| + q : P a hull vertex, angle(P) in sector j}),
// with ray(phi) the far exit of the ray: the largest intersection with a vertex disk or an offset
// edge (each lies in A, and the exit point lies on one of them).
// The cross-check (sampling_per_sector > 0) evaluates ray() on that many interior rays of every
// sector besides its ends: the sampled maximum must not exceed the exact extent (a sampled ray
// is a point of A in the sector), and may fall short of it by at most the drop of a vertex disk's
// ray extent at half the sample spacing (the peak is the only place where the exact value is not
// sampled).
//
// Why it shares no code with core: own hull (exact_hull, exact MPFR predicate), own frame transform, sectors
// evaluated independently by angles (atan2), not by the core's sweep over pseudo-angles, its
// feature walk, its support-bound fallbacks or its 2^-20 raise.
//
// Tolerance: covered uses d_j unit >= extent_j - kRelativeTolerance max(1, extent_j), see
// oracle_geometry.hpp for why that bounds the oracle's own rounding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "reference/oracle_geometry.hpp"
#include "sams/types.hpp"

namespace sams::oracle {

/// W (in C0) in the scanner frame: R(-theta) (p - (x_S, y_S)).
std::vector<P2> to_scanner_frame(std::span<const P2> points, const ScannerConfig& scanner);

/// Far exit distance of the ray at angle phi from the origin through A(hull; q); `hull` counter-
/// clockwise (exact_hull).
Real ray_extent(std::span<const P2> hull, Real q, Real phi);

/// Sector boundary angles phi_j = phi_0 + j (phi_1 - phi_0) / N, j = 0 .. N (the last is phi_1).
std::vector<Real> sector_angles(const ScannerConfig& scanner);

/// Exact extent of A(hull; q) in every sector; `hull` in the scanner frame.
std::vector<Real> sector_extents(std::span<const P2> hull, Real q, const ScannerConfig& scanner);

/// The maximum of ray() over both ends and `per_sector` evenly spaced interior rays of each sector.
std::vector<Real> sampled_sector_extents(std::span<const P2> hull, Real q, const ScannerConfig& scanner,
                                         int per_sector);

struct ScanReport {
  bool covered = true;
  bool tight = true;
  bool sampling_agrees = true;  ///< the cross-check (true when it was not run)
  std::size_t sectors = 0;
  int worst_short_sector = -1;
  Real worst_shortfall_units = 0;  ///< max (extent - d unit - tol) / unit; > 0: not covered
  int worst_excess_sector = -1;
  Real worst_excess_units = 0;     ///< max (d unit - 1.002 extent - unit) / unit; > 0: too large
  Real worst_sampling_gap = 0;     ///< max over sectors of the cross-check's violation (m); > 0 fails
  std::vector<Real> extents;       ///< the exact extent of every sector (m)

  [[nodiscard]] bool holds() const { return covered && tight && sampling_agrees; }
};

/// SC-1 for the scan `scan` of A(W; q), W in C0.
ScanReport check_scan(std::span<const P2> w, Real q, const ScannerConfig& scanner,
                      std::span<const std::int32_t> scan, int sampling_per_sector = 0);

}  // namespace sams::oracle
