// SPDX-License-Identifier: MIT
// The hull's own properties on the zone points of generated cases and on raw point sets: every
// input point inside, strictly counter-clockwise and convex, vertices drawn from the input without
// repeats, judged exactly by judge/hull.hpp.
#include <span>
#include <string>
#include <vector>

#include "judge/hull.hpp"
#include "properties/gen/floats.hpp"
#include "properties/support.hpp"

namespace {

// An empty string when the core's hull of `points` is right, else what is wrong (judge/hull.hpp).
std::string check_hull(const std::vector<sams::Vec2>& points) {
  std::vector<sams::Vec2> scratch(points.size()), hull(2 * points.size());
  std::int32_t k = 0;
  if (sams::convex_hull(std::span<const sams::Vec2>(points), std::span(scratch), std::span(hull), &k) != sams::Status::safe) {
    return "refused";
  }
  const sams::judge::HullProblem p = sams::judge::hull_problem(points, std::span(hull).first(static_cast<std::size_t>(k)));
  return p.ok() ? "" : p.what;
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
