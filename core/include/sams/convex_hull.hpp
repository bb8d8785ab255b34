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

/// The Akl-Toussaint prefilter convex_hull runs first, for tests and benchmarks: copies into
/// `out`, in input order, every point that is not strictly inside the octagon of extreme points
/// (for each of min x, min x+y, min y, max x-y, max x, max x+y, max y, min x-y, keys rounded in S,
/// the first point in input order that attains it; consecutive repeats dropped), or every point
/// when that octagon has fewer than three distinct corners; `*kept` is their number. Needs `out`
/// of points.size() elements; fails with shape_empty or capacity_exceeded (nothing written).
template <class S>
[[nodiscard]] Status hull_prefilter(std::span<const Vec2T<S>> points, std::span<Vec2T<S>> out, std::int32_t* kept) {
  *kept = 0;
  if (points.empty()) {
    return Status::shape_empty;
  }
  if (out.size() < points.size()) {
    return Status::capacity_exceeded;
  }
  *kept = detail::akl_toussaint_filter(points, out.data());
  return Status::safe;
}

extern template Status convex_hull<float>(std::span<const Vec2>, std::span<Vec2>, std::span<Vec2>,
                                          std::int32_t*);
extern template Status hull_prefilter<float>(std::span<const Vec2>, std::span<Vec2>, std::int32_t*);

}  // namespace sams
