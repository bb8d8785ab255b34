// SPDX-License-Identifier: MIT
#include "reference/oracle_geometry.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <limits>

#include <mpfr.h>

namespace sams::oracle {

Real norm(P2 a) { return std::hypot(a.x, a.y); }

namespace {

/// sin(x)/x; by its Taylor series below |x| = 1e-2, where the next term (x^8/9!) is below
/// long double's rounding.
Real sinc(Real x) {
  if (std::fabs(x) < 1e-2L) {
    const Real x2 = x * x;
    return 1 - x2 / 6 * (1 - x2 / 20 * (1 - x2 / 42 * (1 - x2 / 72)));
  }
  return std::sin(x) / x;
}

P2 rotate(Real angle, P2 p) {
  const Real c = std::cos(angle);
  const Real s = std::sin(angle);
  return {c * p.x - s * p.y, s * p.x + c * p.y};
}

}  // namespace

RigidMotion rigid_motion(Real s, Real alpha) {
  const Real half = alpha / 2;
  const Real length = s * sinc(half);
  return {std::cos(alpha), std::sin(alpha), length * std::cos(half), length * std::sin(half)};
}

P2 motion(Real s, Real alpha, P2 p) { return rigid_motion(s, alpha).apply(p); }

P2 motion_about_centre(Real s, Real alpha, P2 p) {
  if (alpha == 0) {
    return {p.x + s, p.y};
  }
  const P2 c{0, s / alpha};
  return c + rotate(alpha, p - c);
}

int orientation_sign(const P2& a, const P2& b, const P2& c) {
  const Real t1 = (b.x - a.x) * (c.y - a.y);
  const Real t2 = (b.y - a.y) * (c.x - a.x);
  const Real o = t1 - t2;
  // Each difference, product and the final difference round by at most 2^-64 relative: the
  // error is below 8 * 2^-64 (|t1| + |t2|) (plus underflow, far below the smallest float).
  const Real bound = (std::fabs(t1) + std::fabs(t2)) * 0x1p-60L;
  if (o > bound) return 1;
  if (o < -bound) return -1;
  if (t1 == 0 && t2 == 0) {
    // Both products zero: exact only if no factor underflowed or rounded to zero, which the
    // exact path below settles in any case when a difference is tiny.
    const bool exact_zero = (b.x == a.x || c.y == a.y) && (b.y == a.y || c.x == a.x);
    if (exact_zero) return 0;
  }
  // Exact: MPFR with enough bits for every difference (64 + exponent spread) and their products.
  int lo = INT32_MAX, hi = INT32_MIN;
  for (const Real v : {a.x, a.y, b.x, b.y, c.x, c.y}) {
    if (v != 0) {
      const int e = std::ilogb(v);
      lo = std::min(lo, e - 64);
      hi = std::max(hi, e + 1);
    }
  }
  if (lo > hi) return 0;  // all zero
  const mpfr_prec_t diff_bits = static_cast<mpfr_prec_t>(hi - lo + 2);
  const mpfr_prec_t bits = 2 * diff_bits + 4;
  // Collinear triples (a straight motion's points) land here often: the variables live per
  // thread, and mpfr_set_prec reuses their limbs, so that the exact path allocates nothing (an
  // mpfr_init2/mpfr_clear pair per call was a fifth of zone_diff's time under ASan's malloc).
  struct Scratch {
    mpfr_t v[8];
    Scratch() {
      for (mpfr_ptr x : v) mpfr_init2(x, 256);
    }
    ~Scratch() {
      for (mpfr_ptr x : v) mpfr_clear(x);
    }
  };
  thread_local Scratch scratch;
  mpfr_ptr ax = scratch.v[0], ay = scratch.v[1], bx = scratch.v[2], by = scratch.v[3], cx = scratch.v[4],
           cy = scratch.v[5], p1 = scratch.v[6], p2 = scratch.v[7];
  for (mpfr_ptr v : scratch.v) mpfr_set_prec(v, bits);
  mpfr_set_ld(ax, a.x, MPFR_RNDN);
  mpfr_set_ld(ay, a.y, MPFR_RNDN);
  mpfr_set_ld(bx, b.x, MPFR_RNDN);
  mpfr_set_ld(by, b.y, MPFR_RNDN);
  mpfr_set_ld(cx, c.x, MPFR_RNDN);
  mpfr_set_ld(cy, c.y, MPFR_RNDN);
  mpfr_sub(bx, bx, ax, MPFR_RNDN);  // exact
  mpfr_sub(cy, cy, ay, MPFR_RNDN);
  mpfr_sub(by, by, ay, MPFR_RNDN);
  mpfr_sub(cx, cx, ax, MPFR_RNDN);
  mpfr_mul(p1, bx, cy, MPFR_RNDN);  // exact: 2 * diff_bits <= bits
  mpfr_mul(p2, by, cx, MPFR_RNDN);
  const int cmp = mpfr_cmp(p1, p2);
  return cmp > 0 ? 1 : (cmp < 0 ? -1 : 0);
}

std::vector<P2> exact_hull(std::span<const P2> points) {
  const auto less = [](const P2& a, const P2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); };
  const auto same = [](const P2& a, const P2& b) { return a.x == b.x && a.y == b.y; };
  // The candidates, reused per thread: up to K x 32 bytes (534 KB at the largest K), and a fresh
  // buffer per call is fresh pages per fuzz execution under ASan (its quarantine).
  static thread_local std::vector<P2> pts;
  pts.clear();
  if (points.size() > 64) {
    // Octagon filter: the extreme points in 8 directions span a convex polygon; a point strictly
    // inside it (exact orientation > 0 against every edge) is no hull vertex. Keeps the chain
    // below a few hundred points for the zone's 16,704.
    std::size_t arg[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    const auto key = [](const P2& p, int k) -> Real {
      switch (k) {
        case 0: return -p.x;        // leftmost, then counter-clockwise
        case 1: return -(p.x + p.y);
        case 2: return -p.y;
        case 3: return p.x - p.y;
        case 4: return p.x;
        case 5: return p.x + p.y;
        case 6: return p.y;
        default: return p.y - p.x;
      }
    };
    for (std::size_t i = 1; i < points.size(); ++i) {
      for (int k = 0; k < 8; ++k) {
        if (key(points[i], k) > key(points[arg[k]], k)) arg[k] = i;
      }
    }
    std::vector<P2> octagon;
    for (int k = 0; k < 8; ++k) {
      const P2& e = points[arg[k]];
      if (octagon.empty() || !same(e, octagon.back())) octagon.push_back(e);
    }
    while (octagon.size() > 1 && same(octagon.front(), octagon.back())) octagon.pop_back();
    const std::size_t m = octagon.size();
    // A first test in double: inside an edge by more than 1e-9 of the scale squared is inside
    // for certain (double's error there is ~1e-16 of it); only the rest take orientation_sign.
    Real scale = 0;
    for (const P2& p : octagon) scale = std::max({scale, std::fabs(p.x), std::fabs(p.y)});
    const double margin = 1e-9 * static_cast<double>(scale) * static_cast<double>(scale);
    std::vector<double> ox(m), oy(m);
    for (std::size_t i = 0; i < m; ++i) {
      ox[i] = static_cast<double>(octagon[i].x);
      oy[i] = static_cast<double>(octagon[i].y);
    }
    for (const P2& p : points) {
      bool inside = m >= 3;
      const double px = static_cast<double>(p.x), py = static_cast<double>(p.y);
      for (std::size_t i = 0; inside && i < m; ++i) {
        const std::size_t j = (i + 1) % m;
        const double o = (ox[j] - ox[i]) * (py - oy[i]) - (oy[j] - oy[i]) * (px - ox[i]);
        if (!(o > margin)) inside = orientation_sign(octagon[i], octagon[j], p) > 0;
      }
      if (!inside) pts.push_back(p);
    }
  } else {
    pts.assign(points.begin(), points.end());
  }
  std::sort(pts.begin(), pts.end(), less);
  pts.erase(std::unique(pts.begin(), pts.end(), same), pts.end());
  if (pts.size() <= 2) return std::vector<P2>(pts.begin(), pts.end());
  return monotone_chain(pts, [](const P2& a, const P2& b, const P2& c) { return orientation_sign(a, b, c); });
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

ConvexZone::ConvexZone(std::span<const P2> points, Real q) : hull_(exact_hull(points)), q_(q) {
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
  const std::vector<P2> hull = exact_hull(inner);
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
