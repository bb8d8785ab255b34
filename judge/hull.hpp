// SPDX-License-Identifier: MIT
// The hull step's contract (a building block of SZ-2: the zone is the hull of W swept by q), one
// exact check for the hull fuzz target, the properties and `sams replay`: every hull vertex is an
// input point, none repeats, the first is the lexicographically smallest, every turn is strictly
// counter-clockwise, and every input point lies in the hull or on its boundary. The core's
// predicate is exact for float points, so every check is exact too (orientation_sign_exact: no
// core code, no tolerance).
#pragma once

#include <span>

#include "sams/types.hpp"

namespace sams::judge {

struct HullProblem {
  const char* what = nullptr;  ///< nullptr: the hull is right
  Vec2 point{};                ///< the point where it is wrong

  [[nodiscard]] bool ok() const { return what == nullptr; }
};

/// What is wrong with `hull` as the convex hull of `points`, or ok(). O(n log k) orientations.
HullProblem hull_problem(std::span<const Vec2> points, std::span<const Vec2> hull);

}  // namespace sams::judge
