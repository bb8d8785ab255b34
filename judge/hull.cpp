// SPDX-License-Identifier: MIT
#include "judge/hull.hpp"

#include <algorithm>
#include <vector>

#include "judge/domain.hpp"

namespace sams::judge {
namespace {

bool less(const Vec2& a, const Vec2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

bool contains_point(const std::vector<Vec2>& sorted, const Vec2& x) {
  const auto it = std::lower_bound(sorted.begin(), sorted.end(), x, less);
  return it != sorted.end() && !less(x, *it);
}

/// Whether p lies in the strictly convex, counter-clockwise polygon h (k >= 3) or on its
/// boundary: p must be in the cone at h[0], then on the inner side of the edge that closes the
/// fan wedge (h[0], h[lo], h[hi]) it falls in.
bool in_convex_polygon(std::span<const Vec2> h, const Vec2& p) {
  const auto k = static_cast<std::ptrdiff_t>(h.size());
  if (orientation_sign_exact(h[0], h[1], p) < 0 || orientation_sign_exact(h[0], h[h.size() - 1], p) > 0) return false;
  std::ptrdiff_t lo = 1, hi = k - 1;  // orientation(h0, h[lo], p) >= 0, and p is not beyond h[hi]
  while (hi - lo > 1) {
    const std::ptrdiff_t mid = (lo + hi) / 2;
    if (orientation_sign_exact(h[0], h[static_cast<std::size_t>(mid)], p) >= 0) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return orientation_sign_exact(h[static_cast<std::size_t>(lo)], h[static_cast<std::size_t>(hi)], p) >= 0;
}

}  // namespace

HullProblem hull_problem(std::span<const Vec2> points, std::span<const Vec2> hull) {
  const std::size_t n = points.size();
  const std::size_t k = hull.size();
  if (k < 1 || k > n) return {"vertex count out of range", {}};
  std::vector<Vec2> sorted(points.begin(), points.end());
  std::vector<Vec2> vertices(hull.begin(), hull.end());
  std::sort(sorted.begin(), sorted.end(), less);
  std::sort(vertices.begin(), vertices.end(), less);
  for (std::size_t i = 0; i < k; ++i) {
    if (!contains_point(sorted, vertices[i])) return {"a hull vertex is not an input point", vertices[i]};
    if (i > 0 && vertices[i].x == vertices[i - 1].x && vertices[i].y == vertices[i - 1].y) {
      return {"duplicate vertex", vertices[i]};
    }
  }
  if (hull[0].x != sorted[0].x || hull[0].y != sorted[0].y) {
    return {"the first vertex is not the lexicographically smallest point", hull[0]};
  }
  for (std::size_t i = 0; k >= 3 && i < k; ++i) {
    if (orientation_sign_exact(hull[i], hull[(i + 1) % k], hull[(i + 2) % k]) <= 0) {
      return {"a collinear, clockwise or reflex turn", hull[(i + 1) % k]};
    }
  }
  for (const Vec2& p : points) {
    if (contains_point(vertices, p)) continue;  // a vertex
    bool inside = false;
    if (k == 1) {
      inside = p.x == hull[0].x && p.y == hull[0].y;
    } else if (k == 2) {  // on the segment from the smallest point to the largest
      inside = orientation_sign_exact(hull[0], hull[1], p) == 0 && !less(p, hull[0]) && !less(hull[1], p);
    } else {
      inside = in_convex_polygon(hull, p);
    }
    if (!inside) return {"an input point outside the hull", p};
  }
  return {};
}

}  // namespace sams::judge
