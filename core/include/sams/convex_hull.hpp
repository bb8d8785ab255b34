// SPDX-License-Identifier: MIT
// Convex hull of an unsorted point set.
#pragma once

#include <span>

#include "sams/detail/convex_hull_impl.hpp"
#include "sams/status.hpp"
#include "sams/types.hpp"

namespace sams {

/// Counter-clockwise hull vertices of `points`, starting at the lexicographically smallest;
/// duplicates and collinear points are dropped, so 1 point or 2 points are valid results for
/// degenerate input. For float points the orientation predicate is exact (orientation_sign), so
/// the result is the exact hull of the input, whatever the spread of magnitudes; for wider S it
/// runs in S. Needs scratch of points.size() and hull of hull_capacity(points.size())
/// elements. Fails with shape_empty (no points) or capacity_exceeded (nothing written).
template <class S>
[[nodiscard]] Status convex_hull(std::span<const Vec2T<S>> points, std::span<Vec2T<S>> scratch,
                                 std::span<Vec2T<S>> hull, std::int32_t* hull_count) {
  return detail::convex_hull(points, scratch, hull, hull_count);
}

extern template Status convex_hull<float>(std::span<const Vec2>, std::span<Vec2>, std::span<Vec2>,
                                          std::int32_t*);

}  // namespace sams
