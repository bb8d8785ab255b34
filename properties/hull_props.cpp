// SPDX-License-Identifier: MIT
// The hull's own properties on the zone points of generated cases and on raw point sets: every
// input point inside (within 2^-45 M, the double predicate's resolution), counter-clockwise and
// convex, vertices drawn from the input without repeats.
#include <algorithm>
#include <cmath>
#include <vector>

#include "properties/gen/floats.hpp"
#include "properties/support.hpp"

namespace {

using LD = long double;

LD orientation(const sams::Vec2& a, const sams::Vec2& b, const sams::Vec2& c) {
  return (static_cast<LD>(b.x) - a.x) * (static_cast<LD>(c.y) - a.y) -
         (static_cast<LD>(b.y) - a.y) * (static_cast<LD>(c.x) - a.x);
}

LD segment_distance(const sams::Vec2& a, const sams::Vec2& b, const sams::Vec2& p) {
  const LD ex = static_cast<LD>(b.x) - a.x, ey = static_cast<LD>(b.y) - a.y;
  const LD px = static_cast<LD>(p.x) - a.x, py = static_cast<LD>(p.y) - a.y;
  const LD len2 = ex * ex + ey * ey;
  const LD t = len2 > 0 ? std::clamp((px * ex + py * ey) / len2, 0.0L, 1.0L) : 0.0L;
  return std::hypot(px - t * ex, py - t * ey);
}

// An empty string when the hull of `points` is right, else what is wrong.
std::string check_hull(const std::vector<sams::Vec2>& points) {
  std::vector<sams::Vec2> scratch(points.size()), hull(2 * points.size());
  std::int32_t k = 0;
  if (sams::convex_hull(std::span<const sams::Vec2>(points), std::span(scratch), std::span(hull), &k) != sams::Status::safe) {
    return "refused";
  }
  LD scale = 0;
  for (const auto& p : points) scale = std::max<LD>(scale, std::max(std::fabs(p.x), std::fabs(p.y)));
  const LD delta = scale * 0x1p-45L;
  auto sorted = points;
  const auto less = [](const sams::Vec2& a, const sams::Vec2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); };
  std::sort(sorted.begin(), sorted.end(), less);
  for (std::int32_t i = 0; i < k; ++i) {
    if (!std::binary_search(sorted.begin(), sorted.end(), hull[static_cast<std::size_t>(i)], less)) return "vertex not from the input";
    for (std::int32_t j = i + 1; j < k; ++j) {
      if (hull[static_cast<std::size_t>(i)].x == hull[static_cast<std::size_t>(j)].x &&
          hull[static_cast<std::size_t>(i)].y == hull[static_cast<std::size_t>(j)].y) {
        return "repeated vertex";
      }
    }
  }
  const auto at = [&](std::int32_t i) -> const sams::Vec2& { return hull[static_cast<std::size_t>(i % k)]; };
  if (k >= 3) {
    for (std::int32_t i = 0; i < k; ++i) {
      const LD chord = std::hypot(static_cast<LD>(at(i + 2).x) - at(i).x, static_cast<LD>(at(i + 2).y) - at(i).y);
      if (orientation(at(i), at(i + 1), at(i + 2)) < -delta * chord) return "clockwise turn";
    }
  }
  for (const auto& p : points) {
    bool inside = k >= 3;
    for (std::int32_t i = 0; inside && i < k; ++i) inside = orientation(at(i), at(i + 1), p) >= 0;
    if (inside) continue;
    LD nearest = 1e300L;
    for (std::int32_t i = 0; i < k; ++i) nearest = std::min(nearest, segment_distance(at(i), at(i + 1), p));
    if (nearest > delta) return "an input point outside the hull";
  }
  return "";
}

}  // namespace

// REQ: SZ-2
RC_GTEST_PROP(HULL, zonePointsHullIsConvexCounterClockwiseAndComplete, ()) {
  const sams::gen::Case c = *sams::gen::valid_case();
  sams::props::classify(c);
  sams::props::CoreRun run(c);
  RC_PRE(run.status == sams::Status::safe);
  const std::vector<sams::Vec2> points(run.storage->points.begin(), run.storage->points.begin() + run.zone.point_count);
  const std::string wrong = check_hull(points);
  sams::props::keep_if_failing(wrong.empty(), c, "HULL_zonePointsHullIsConvexCounterClockwiseAndComplete", wrong);
}

// REQ: SZ-2
RC_GTEST_PROP(HULL, rawPointSetHullIsConvexCounterClockwiseAndComplete, ()) {
  const int n = *sams::gen::in_range(1, 200);
  const float size = *sams::gen::log_uniform(1e-3f, 1e4f);
  std::vector<sams::Vec2> points;
  const int kind = *sams::gen::in_range(0, 3);
  RC_TAG(kind == 0 ? "box" : kind == 1 ? "collinear" : "grid with duplicates");
  for (int i = 0; i < n; ++i) {
    const float t = *sams::gen::uniform(-size, size);
    if (kind == 0) points.push_back({t, *sams::gen::uniform(-size, size)});
    if (kind == 1) points.push_back({t, 0.5f * t + 1.0f});
    if (kind == 2) points.push_back({std::round(t / size * 3.0f), std::round(*sams::gen::uniform(-3.0f, 3.0f))});
  }
  const std::string wrong = check_hull(points);
  RC_ASSERT(wrong.empty());
}
