// SPDX-License-Identifier: MIT
#include "judge/containment.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace sams::judge {

FastZone::FastZone(std::span<const P2> points, Real q) : hull_(oracle::exact_hull(points)), q_(q) {
  scale_ = std::max(Real(1), std::fabs(q));  // as oracle::ConvexZone
  for (const P2& p : points) scale_ = std::max({scale_, std::fabs(p.x), std::fabs(p.y)});
  margin_ = 1e-9 * static_cast<double>(scale_);
  const std::size_t h = hull_.size();
  if (h >= 3) {
    normals_.reserve(h);
    hx_.reserve(h);
    hy_.reserve(h);
    nx_.reserve(h);
    ny_.reserve(h);
    for (std::size_t i = 0; i < h; ++i) {
      const P2 e = hull_[(i + 1) % h] - hull_[i];
      const Real len = oracle::norm(e);
      normals_.push_back({e.y / len, -e.x / len});
      hx_.push_back(static_cast<double>(hull_[i].x));
      hy_.push_back(static_cast<double>(hull_[i].y));
      nx_.push_back(static_cast<double>(normals_.back().x));
      ny_.push_back(static_cast<double>(normals_.back().y));
    }
  }
}

namespace {

/// Distance from x to the segment [a, b] (oracle::segment_distance's formula, with a square root
/// of the sum of squares instead of hypot: no overflow below 1e2000, and 10 times faster).
template <class T, class Pt>
T segment_distance_fast(Pt x, Pt a, Pt b) {
  const T ex = b.x - a.x, ey = b.y - a.y, px = x.x - a.x, py = x.y - a.y;
  const T len2 = ex * ex + ey * ey;
  const T t = len2 > 0 ? std::clamp((px * ex + py * ey) / len2, T(0), T(1)) : T(0);
  const T dx = px - t * ex, dy = py - t * ey;
  return std::sqrt(dx * dx + dy * dy);
}

struct D2 {
  // cppcheck-suppress unusedStructMember ; read by segment_distance_fast<double>, a template cppcheck does not follow
  double x, y;
};

}  // namespace

Real FastZone::distance(P2 x) const {
  const std::size_t h = hull_.size();
  if (h < 3) return oracle::hull_distance(hull_, x);
  // oracle::hull_distance's decision (inside iff every cross >= 0) and distance (the minimum
  // over edges of the segment distance), over the edges that can matter: those whose line the
  // point is near or beyond by the double pass (an edge the point is far inside has a positive
  // cross, and the nearest boundary point of a point outside lies on an edge whose line the
  // point is not inside of).
  const double xd = static_cast<double>(x.x), yd = static_cast<double>(x.y);
  bool inside = true;
  Real best = std::numeric_limits<Real>::infinity();
  for (std::size_t i = 0; i < h; ++i) {
    if (nx_[i] * (xd - hx_[i]) + ny_[i] * (yd - hy_[i]) < -margin_) continue;
    const P2& a = hull_[i];
    const P2& b = hull_[(i + 1) % h];
    if (!(oracle::cross(b - a, x - a) >= 0)) inside = false;
    best = std::min(best, segment_distance_fast<Real>(x, a, b));
  }
  return inside ? 0 : best;
}

Real FastZone::excess(P2 x) const {
  const Real tolerance = oracle::kRelativeTolerance * std::max({scale_, std::fabs(x.x), std::fabs(x.y)});
  const std::size_t h = hull_.size();
  if (h >= 3) {
    // A first pass in double sorts out the points whose verdict is plain: far inside every edge
    // line (distance 0), or within q of the hull by far more than double's rounding. Their value
    // is double's (the sign is certain); everything within 1e-9 of the scale of the zone's
    // boundary is decided in long double.
    const double xd = static_cast<double>(x.x), yd = static_cast<double>(x.y);
    double worst = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < h; ++i) worst = std::max(worst, nx_[i] * (xd - hx_[i]) + ny_[i] * (yd - hy_[i]));
    if (worst < -margin_) return -q_ - tolerance;      // inside conv(W)
    if (worst <= margin_) return distance(x) - q_ - tolerance;  // on its boundary
    double near = INFINITY;  // outside conv(W): the distance from the edges the point is beyond
    for (std::size_t i = 0; i < h; ++i) {
      if (nx_[i] * (xd - hx_[i]) + ny_[i] * (yd - hy_[i]) < -margin_) continue;
      const std::size_t j = (i + 1) % h;
      near = std::min(near, segment_distance_fast<double>(D2{xd, yd}, D2{hx_[i], hy_[i]}, D2{hx_[j], hy_[j]}));
    }
    const double qd = static_cast<double>(q_);
    if (near - qd < -margin_ || near - qd > margin_) return static_cast<Real>(near) - q_ - tolerance;
  }
  return distance(x) - q_ - tolerance;
}

FastZone float_zone(const reference::ReferenceZone<float>& zone) {
  // W's long double copy is K x 32 bytes (534 KB at the largest K): reused per thread, because a
  // fresh one per call is fresh pages per fuzz execution under ASan (its quarantine).
  static thread_local std::vector<P2> w;
  w.clear();
  for (const Vec2& p : zone.points) w.push_back({p.x, p.y});
  return FastZone(w, zone.radius.q);
}

std::string cross_check_zone(const FastZone& fast, std::span<const P2> w, Real q, std::span<const P2> queries) {
  // oracle::hull_distance on FastZone's own hull (not an oracle::ConvexZone built from it: when it
  // re-hulled with the old gift wrapping it decided a needle's points differently, a harness
  // finding), with ConvexZone's tolerance.
  Real scale = std::max(Real(1), std::fabs(q));
  for (const P2& p : w) scale = std::max({scale, std::fabs(p.x), std::fabs(p.y)});
  // At most ~256 queries (oracle::hull_distance costs a hypot per edge): a self-check.
  const std::size_t stride = std::max<std::size_t>(queries.size() / 256, 1);
  for (std::size_t i = 0; i < queries.size(); i += stride) {
    const P2& x = queries[i];
    const Real tolerance = oracle::kRelativeTolerance * std::max({scale, std::fabs(x.x), std::fabs(x.y)});
    const Real e = oracle::hull_distance(fast.hull(), x) - q - tolerance;
    const Real f = fast.excess(x);
    // Both sides of zero alike, and the same value wherever the fast form is exact (<= q).
    if ((e > 0) != (f > 0) || (f <= 0 && std::fabs(e - f) > 1e-12L * std::max<Real>(1, std::fabs(e)))) {
      char text[200];
      std::snprintf(text, sizeof text, "point (%.15Lg, %.15Lg): FastZone excess %.6Lg, oracle::hull_distance %.6Lg", x.x,
                    x.y, f, e);
      return text;
    }
  }
  return {};
}


// The arcs are stepped by a rotation instead of a cos/sin per point: the drift over one turn,
// ~1e-17 r, is far inside the oracle's tolerance of 1e-15 of the scale.
std::vector<P2> boundary_samples(std::span<const P2> hull, Real r) {
  constexpr int kDirections = 16;
  constexpr Real kArcStep = 0.01L;
  constexpr int kPerEdge = 9;
  static const auto directions = [] {
    std::vector<P2> d;
    for (int k = 0; k < kDirections; ++k) {
      const Real a = 2 * oracle::kPi * k / kDirections;
      d.push_back({std::cos(a), std::sin(a)});
    }
    return d;
  }();
  std::vector<P2> out;
  const std::size_t h = hull.size();
  if (h == 0) return out;
  const auto arc = [&](const P2& centre, const P2& start, Real sweep) {
    const int steps = std::max(1, static_cast<int>(std::ceil(sweep / kArcStep)));
    const Real c = std::cos(sweep / steps), s = std::sin(sweep / steps);
    P2 u = start;
    for (int k = 0; k <= steps; ++k) {
      out.push_back(centre + r * u);
      u = {c * u.x - s * u.y, s * u.x + c * u.y};
    }
  };
  for (const P2& p : hull) {
    for (const P2& d : directions) out.push_back(p + r * d);
  }
  if (h == 1) {
    arc(hull[0], P2{1, 0}, 2 * oracle::kPi);
    return out;
  }
  std::vector<P2> normal(h);
  for (std::size_t i = 0; i < h; ++i) {
    const P2 e = hull[(i + 1) % h] - hull[i];
    const Real len = oracle::norm(e);
    normal[i] = {e.y / len, -e.x / len};
  }
  for (std::size_t i = 0; i < h; ++i) {
    const P2 n0 = normal[(i + h - 1) % h];
    const P2 n1 = normal[i];
    Real sweep = std::atan2(n1.y, n1.x) - std::atan2(n0.y, n0.x);
    while (sweep < 0) sweep += 2 * oracle::kPi;
    arc(hull[i], n0, sweep);
    const P2 a = hull[i] + r * n1;
    const P2 e = hull[(i + 1) % h] - hull[i];
    for (int k = 0; k < kPerEdge; ++k) out.push_back(a + (Real(k) / (kPerEdge - 1)) * e);
  }
  return out;
}


}  // namespace sams::judge
