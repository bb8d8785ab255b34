// SPDX-License-Identifier: MIT
#include "reference/oracle_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sams::oracle {

Real norm(P2 a) { return std::hypot(a.x, a.y); }

namespace {

Real sinc(Real x) {
  if (std::fabs(x) < 1e-2L) {
    const Real x2 = x * x;
    return 1 - x2 / 6 * (1 - x2 / 20 * (1 - x2 / 42));
  }
  return std::sin(x) / x;
}

P2 rotate(Real angle, P2 p) {
  const Real c = std::cos(angle);
  const Real s = std::sin(angle);
  return {c * p.x - s * p.y, s * p.x + c * p.y};
}

}  // namespace

P2 motion(Real s, Real alpha, P2 p) {
  const Real half = alpha / 2;
  const Real length = s * sinc(half);
  return rotate(alpha, p) + P2{length * std::cos(half), length * std::sin(half)};
}

P2 motion_about_centre(Real s, Real alpha, P2 p) {
  if (alpha == 0) {
    return {p.x + s, p.y};
  }
  const P2 c{0, s / alpha};
  return c + rotate(alpha, p - c);
}

std::vector<P2> gift_wrap_hull(std::span<const P2> points) {
  std::vector<P2> hull;
  if (points.empty()) {
    return hull;
  }
  std::size_t start = 0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const P2& p = points[i];
    const P2& s = points[start];
    if (p.y < s.y || (p.y == s.y && p.x < s.x)) {
      start = i;
    }
  }
  const auto same = [](P2 a, P2 b) { return a.x == b.x && a.y == b.y; };
  P2 current = points[start];
  // Each turn picks the point that has every other point on its left (the farthest one among
  // collinear candidates, so collinear points are skipped). A hull has at most n vertices; the
  // bound also stops a walk that rounding would keep from closing exactly.
  for (std::size_t guard = 0; guard <= points.size(); ++guard) {
    hull.push_back(current);
    bool found = false;
    P2 next{};
    for (const P2& r : points) {
      if (same(r, current)) {
        continue;
      }
      if (!found) {
        next = r;
        found = true;
        continue;
      }
      const Real o = cross(next - current, r - current);
      if (o < 0 || (o == 0 && norm(r - current) > norm(next - current))) {
        next = r;
      }
    }
    if (!found || same(next, hull.front())) {
      break;
    }
    current = next;
  }
  return hull;
}

Real segment_distance(P2 x, P2 a, P2 b) {
  const P2 ab = b - a;
  const Real len2 = dot(ab, ab);
  if (len2 == 0) {
    return norm(x - a);
  }
  const Real t = std::clamp(dot(x - a, ab) / len2, Real(0), Real(1));
  return norm(x - (a + t * ab));
}

Real hull_distance(std::span<const P2> hull, P2 x) {
  const std::size_t h = hull.size();
  if (h == 0) {
    return std::numeric_limits<Real>::infinity();
  }
  if (h == 1) {
    return norm(x - hull[0]);
  }
  if (h == 2) {
    return segment_distance(x, hull[0], hull[1]);
  }
  bool inside = true;
  for (std::size_t i = 0; i < h && inside; ++i) {
    const P2& a = hull[i];
    const P2& b = hull[(i + 1) % h];
    inside = cross(b - a, x - a) >= 0;
  }
  if (inside) {
    return 0;
  }
  Real best = std::numeric_limits<Real>::infinity();
  for (std::size_t i = 0; i < h; ++i) {
    best = std::min(best, segment_distance(x, hull[i], hull[(i + 1) % h]));
  }
  return best;
}

ConvexZone::ConvexZone(std::span<const P2> points, Real q) : hull_(gift_wrap_hull(points)), q_(q) {
  scale_ = std::max(Real(1), std::fabs(q));
  for (const P2& p : points) {
    scale_ = std::max({scale_, std::fabs(p.x), std::fabs(p.y)});
  }
}

Real ConvexZone::excess(P2 x) const { return hull_distance(hull_, x) - q_; }

Real ConvexZone::tolerance(P2 x) const {
  return kRelativeTolerance * std::max({scale_, std::fabs(x.x), std::fabs(x.y)});
}

std::vector<P2> buffered_boundary(std::span<const P2> hull, Real r, int directions, Real arc_step,
                                  int per_edge) {
  std::vector<P2> out;
  const std::size_t h = hull.size();
  if (h == 0) {
    return out;
  }
  const auto arc = [&](P2 centre, Real from, Real sweep) {
    const int steps = std::max(1, static_cast<int>(std::ceil(sweep / arc_step)));
    for (int k = 0; k <= steps; ++k) {
      const Real a = from + sweep * k / steps;
      out.push_back(centre + P2{r * std::cos(a), r * std::sin(a)});
    }
  };
  for (const P2& p : hull) {
    for (int k = 0; k < directions; ++k) {
      const Real a = 2 * kPi * k / directions;
      out.push_back(p + P2{r * std::cos(a), r * std::sin(a)});
    }
  }
  if (h == 1) {
    arc(hull[0], 0, 2 * kPi);
    return out;
  }
  std::vector<P2> normal(h);
  for (std::size_t i = 0; i < h; ++i) {
    const P2 e = hull[(i + 1) % h] - hull[i];
    const Real len = norm(e);
    normal[i] = {e.y / len, -e.x / len};
  }
  for (std::size_t i = 0; i < h; ++i) {
    const P2 n0 = normal[(i + h - 1) % h];
    const P2 n1 = normal[i];
    const Real a0 = std::atan2(n0.y, n0.x);
    Real sweep = std::atan2(n1.y, n1.x) - a0;
    while (sweep < 0) {
      sweep += 2 * kPi;
    }
    arc(hull[i], a0, sweep);
    const P2 a = hull[i] + r * n1;
    const P2 e = hull[(i + 1) % h] - hull[i];
    for (int k = 0; k < per_edge; ++k) {
      out.push_back(a + (per_edge > 1 ? Real(k) / (per_edge - 1) : Real(0)) * e);
    }
  }
  return out;
}

ContainmentReport check_contains(const ConvexZone& outer, std::span<const P2> inner, Real inner_q) {
  ContainmentReport report;
  report.worst_excess = -std::numeric_limits<Real>::infinity();
  const std::vector<P2> hull = gift_wrap_hull(inner);
  for (const P2& p : buffered_boundary(hull, inner_q, 16, 0.01L, 9)) {
    const Real e = outer.excess(p) - outer.tolerance(p);
    ++report.checked;
    if (e > report.worst_excess) {
      report.worst_excess = e;
      report.worst_point = p;
    }
  }
  report.holds = report.worst_excess <= 0;
  return report;
}

}  // namespace sams::oracle
