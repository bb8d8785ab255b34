// SPDX-License-Identifier: MIT
// The outward polygon of a zone A(hull; q) that `sams export` writes (EXP-1): each buffer arc
// replaced by segments tangent to a circle of radius q' = q + margin, so the polygon contains
// the zone and lies within a stated excess of it.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "reference/oracle_geometry.hpp"
#include "sams/types.hpp"

namespace sams::cli {

/// Smallest --max-excess accepted, in m: the excess must leave room for the margin below.
inline constexpr double kMinExportExcess = 1e-6;

struct ExportPolygon {
  std::vector<oracle::P2> points;  ///< strictly convex, counter-clockwise
  oracle::Real excess = 0;         ///< the construction's bound: max over arcs of q'/cos(h) - q
};

/// Around each vertex P of `hull` (the core's: counter-clockwise, exact, no collinear vertices)
/// the arc of radius q between the normals of its two edges (angle theta; a full turn for one
/// vertex, a half turn each for two) is cut into m equal steps of 2h = theta / m, and the polygon
/// gets the m points P + (q' / cos h) u(a0 + (2j + 1) h): the edges through them are the tangents
/// of the circle q' at a0, a0 + 2h, ..., and the edge from one vertex's last point to the next
/// one's first lies on the hull edge's offset line at q'. So every edge line is q' >= q from
/// every hull vertex (the zone is inside), and no point is farther than q'/cos h - q from the zone.
/// m is the least with q'/cos h - q <= max_excess and h <= pi/4 (no needle-thin steps).
/// q' = q + 1e-9 max(1, |coordinates|, q) covers the decimal rounding of the written points
/// (12 significant digits). Fails (a sentence) when max_excess < kMinExportExcess.
[[nodiscard]] std::optional<std::string> outward_polygon(std::span<const Vec2> hull, float q, double max_excess,
                                                         ExportPolygon* out);

}  // namespace sams::cli
