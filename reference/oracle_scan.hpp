// SPDX-License-Identifier: MIT
// Scan oracle: the exact radial extent of A(hull; q) in every sector, against which judge/sc1.hpp
// (SC-1) and judge/num1.hpp (NUM-1's d_j) hold the laser-scan form.
//
// For each sector j = [phi_0 + j Delta, phi_0 + (j+1) Delta] of the scanner frame, the extent is
// the exact largest distance from the scanner of a point of A(hull; q) inside the sector.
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
// Rounding: the extents carry the oracle's own error, below kRelativeTolerance max(1, extent)
// (oracle_geometry.hpp).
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

/// The sampling cross-check of `extents` (sector_extents of the same hull): the largest violation
/// (m; > 0 fails) of "the sampled maximum of `per_sector` interior rays and both ends does not exceed
/// the exact extent, and falls short of it by at most a vertex disk's drop at half the spacing".
Real sampling_gap(std::span<const P2> hull, Real q, const ScannerConfig& scanner, std::span<const Real> extents,
                  int per_sector);

/// Whether the direction (an angle) lies in the closed sector [a0, a1], modulo 2 pi.
bool in_sector(Real direction, Real a0, Real a1);

}  // namespace sams::oracle
