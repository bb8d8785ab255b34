// SPDX-License-Identifier: MIT
// The exact extent of A(hull; q) in every sector of a scan (docs/requirements.md §2, step 3*), the
// quantity SC-1 and NUM-1's d_j are judged against. Definition (reference/oracle_scan.hpp): the
// farthest point of A inside a closed sector lies on a sector boundary ray or is the far point
// |P| + q of the arc of a hull vertex P whose direction lies in the sector, so
//   extent_j = max(ray(phi_j), ray(phi_{j+1}), max{|P| + q : P a hull vertex in sector j}).
// This is that definition with the offset edges precomputed, each boundary ray evaluated once and
// each vertex peak put in its sector by index, so that a scan costs O((N + hull) hull) instead of
// O(N hull) trigonometric calls; cross_check_extents holds it against oracle::sector_extents.
// Own hull (oracle::exact_hull in C0, moved rigidly by oracle::to_scanner_frame): nothing of the
// core's sweep, feature walk or 2^-20 raise.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "reference/oracle_geometry.hpp"
#include "sams/types.hpp"

namespace sams::judge {

using oracle::P2;
using oracle::Real;

struct ScanGeometry {
  std::vector<P2> hull;         ///< conv(W) in the scanner frame (exact_hull), counter-clockwise
  std::vector<Real> norms;      ///< |P| of each hull vertex
  std::vector<Real> directions; ///< atan2 of each hull vertex
  std::vector<P2> edges;        ///< hull[i + 1] - hull[i]
  std::vector<P2> offsets;      ///< hull[i] moved out by q along the edge's outward normal
  std::vector<Real> angles;     ///< the N + 1 sector boundaries (oracle::sector_angles)
  std::vector<Real> rays;       ///< far exit of A(hull; q) along each boundary (computed lazily)
  std::vector<char> ray_done;
  std::vector<std::vector<std::size_t>> peaks;  ///< per sector: the vertices whose direction is in it
  Real q = 0;
  Real farthest = 0;            ///< max |P| + q: no sector extends beyond it

  [[nodiscard]] std::size_t sectors() const { return angles.empty() ? 0 : angles.size() - 1; }
};

/// The geometry of A(W; q) for the scanner; W in C0.
ScanGeometry scan_geometry(std::span<const Vec2> w, Real q, const ScannerConfig& scanner);
ScanGeometry scan_geometry(std::span<const P2> w, Real q, const ScannerConfig& scanner);
/// The same from conv(W) in C0 (e.g. a FastZone's hull): re-hulling only the hull's vertices.
ScanGeometry scan_geometry_of_hull(std::span<const P2> hull_c0, Real q, const ScannerConfig& scanner);
/// The exact extent of sector j (m).
Real sector_extent(ScanGeometry& g, std::size_t j);

/// These extents against oracle::sector_extents (a self-check of the harness; on small scans
/// only, O(N hull) trig calls): an empty string when they agree, else where they differ.
std::string cross_check_extents(ScanGeometry& g, const ScannerConfig& scanner);

/// Sectors visited by a budgeted judge: every sector while (N + 1) x hull stays below `budget`,
/// else every stride-th.
std::size_t scan_stride(std::size_t sectors, std::size_t hull, std::size_t budget);

}  // namespace sams::judge
