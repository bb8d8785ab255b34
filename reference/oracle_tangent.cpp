// SPDX-License-Identifier: MIT
#include "reference/oracle_tangent.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sams::oracle {
namespace {

using LD = long double;

struct Point {
  LD x, y;
};

/// The exact j-th motion (j = L: the arc's end) of a footprint point under (s, alpha): the same
/// for every point, so it is evaluated once per (corner, j) and applied to each of the n points.
struct ExactStep {
  bool straight = false;
  LD t = 0;                            ///< straight: the shift along x
  LD cy = 0, c = 1, sn = 0, stretch = 1;  ///< arc: centre (0, cy), rotation, tangent stretch
};

ExactStep exact_step(std::int32_t arc_segments, LD s, LD alpha, std::int32_t j) {
  const LD L = arc_segments;
  ExactStep e;
  // Below 1e-12 rad the arc's sagitta |s alpha| / 8 is far below the bound: the straight form
  // avoids a centre at 1e12 |s| whose long double rounding would then dominate.
  if (std::fabs(alpha) < 1e-12L) {
    e.straight = true;
    e.t = j == arc_segments ? s : (j + 0.5L) * s / L;
    return e;
  }
  e.cy = s / alpha;
  const LD beta = alpha / L;
  const LD angle = j == arc_segments ? alpha : (j + 0.5L) * beta;
  e.stretch = j == arc_segments ? 1.0L : 1.0L / std::cos(beta / 2);
  e.c = std::cos(angle);
  e.sn = std::sin(angle);
  return e;
}

Point exact_point(const Vec2& p, const ExactStep& e) {
  if (e.straight) return {p.x + e.t, static_cast<LD>(p.y)};
  const LD dx = p.x, dy = p.y - e.cy;
  return {e.stretch * (e.c * dx - e.sn * dy), e.cy + e.stretch * (e.sn * dx + e.c * dy)};
}

}  // namespace

TangentReport check_tangent_points(std::span<const Vec2> shape, std::int32_t arc_segments, const BrakingBox& box,
                                   std::span<const Vec2> w) {
  TangentReport r;
  r.bound = 1;
  const auto n = static_cast<std::int32_t>(shape.size());
  const std::int32_t per_motion = n * (arc_segments + 1);
  if (static_cast<std::int32_t>(w.size()) != n + 4 * per_motion) {
    r.holds = false;
    r.worst = INFINITY;
    return r;
  }
  LD radius = 0;
  for (const Vec2& p : shape) radius = std::max(radius, std::hypot(static_cast<LD>(p.x), static_cast<LD>(p.y)));
  const float s_corner[2] = {box.s_min, box.s_max};
  const float a_corner[2] = {box.alpha_min, box.alpha_max};
  std::int32_t k = 0;
  for (; k < n; ++k) {  // W starts with the footprint itself
    if (w[static_cast<std::size_t>(k)].x != shape[static_cast<std::size_t>(k)].x ||
        w[static_cast<std::size_t>(k)].y != shape[static_cast<std::size_t>(k)].y) {
      r.holds = false;
      r.worst = INFINITY;
      r.worst_index = k;
      return r;
    }
  }
  for (const float s : s_corner) {
    for (const float alpha : a_corner) {
      const LD scale = radius + std::fabs(static_cast<LD>(s));
      std::vector<ExactStep> steps;
      steps.reserve(static_cast<std::size_t>(arc_segments) + 1);
      for (std::int32_t j = 0; j <= arc_segments; ++j) steps.push_back(exact_step(arc_segments, s, alpha, j));
      for (std::int32_t i = 0; i < n; ++i) {
        for (std::int32_t j = 0; j <= arc_segments; ++j, ++k) {
          const Point e = exact_point(shape[static_cast<std::size_t>(i)], steps[static_cast<std::size_t>(j)]);
          const Vec2& got = w[static_cast<std::size_t>(k)];
          // Allowed: 2^-17 of the motion's scale, and 2^-140 m (512 subnormal steps) for tiny ones.
          const LD allowed = 0x1p-17L * scale + 0x1p-140L;
          // long double's range holds the square of any float-sized difference: no hypot needed.
          const LD dx = static_cast<LD>(got.x) - e.x, dy = static_cast<LD>(got.y) - e.y;
          const LD error = std::sqrt(dx * dx + dy * dy) / allowed;
          if (!(error <= r.worst)) {
            r.worst = error;
            r.worst_index = k;
            r.worst_point = got;
            r.exact_x = e.x;
            r.exact_y = e.y;
          }
        }
      }
    }
  }
  r.holds = r.worst <= r.bound;
  return r;
}

}  // namespace sams::oracle
