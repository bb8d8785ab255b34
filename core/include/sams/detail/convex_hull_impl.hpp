// SPDX-License-Identifier: MIT
// Convex hull (Andrew's monotone chain) with an Akl-Toussaint pre-filter; no heap, no recursion.
#pragma once

#include <cstdint>
#include <span>
#include <type_traits>
#include <utility>

#include "sams/detail/common.hpp"
#include "sams/types.hpp"

namespace sams::detail {

/// Twice the signed area of (a, b, c), in Wide precision: > 0 when c is left of a->b.
template <class S>
WideOf<S> orientation(const Vec2T<S>& a, const Vec2T<S>& b, const Vec2T<S>& c) {
  using W = WideOf<S>;
  const W abx = static_cast<W>(b.x) - static_cast<W>(a.x);
  const W aby = static_cast<W>(b.y) - static_cast<W>(a.y);
  const W acx = static_cast<W>(c.x) - static_cast<W>(a.x);
  const W acy = static_cast<W>(c.y) - static_cast<W>(a.y);
  return abx * acy - aby * acx;
}

/// Error-free a + b = s + e (Knuth's two-sum), for the exact predicate below.
inline void two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  const double bv = s - a;
  e = (a - (s - bv)) + (b - bv);
}

/// The hull's predicates decide in float first where double is software (kWideInSoftware);
/// either way every sign is exact, so the hulls are the same bit for bit.
inline constexpr bool kSoftDouble = kWideInSoftware;

/// orient2d's filter in float (eps = 2^-24) on the two products of a determinant left - right
/// whose differences and products were rounded in float, (a - c) x (b - c) as Shewchuk writes
/// it: 1 or -1 when that is certainly the sign, 0 when the filter cannot decide. The error of
/// left - right is at most (3 + 16 eps) eps (|left| + |right|) when nothing underflows (Shewchuk
/// 1997, ccwerrboundA). The bound used, 4 eps (|left| + |right|) (exact: a power of two times a
/// normal float), leaves eps (|left| + |right|) >= 2^-124 for the absolute error of an
/// underflowing product (at most 2^-150 each), because it decides only when |left| + |right| >=
/// 2^-100. An overflow makes the bound inf and NaN fails every comparison: both give 0.
inline int float_filter_sign(float left, float right) {
  const float det = left - right;
  const float sum = (left < 0 ? -left : left) + (right < 0 ? -right : right);
  if (!(sum >= 0x1p-100f)) {
    return 0;
  }
  const float bound = 0x1p-22f * sum;
  return det > bound ? 1 : (-det > bound ? -1 : 0);
}

/// The exact sign (-1, 0, 1) of orientation(a, b, c) for float points. Coordinate differences
/// are exact in double only within an exponent gap of 2^29, and the fuzzer found hulls that
/// repeat a vertex where points mix 1e-22 m and subnormal coordinates. So this is Shewchuk's
/// orient2d filter (where double is software, in float first: it decides almost every call
/// without double arithmetic), and when it cannot decide, the determinant expanded into six
/// products of floats (each exact in double) summed without error.
inline int orientation_sign_exact(const Vec2& a, const Vec2& b, const Vec2& c) {
  if constexpr (kSoftDouble) {
    if (const int sign = float_filter_sign((a.x - c.x) * (b.y - c.y), (a.y - c.y) * (b.x - c.x)); sign != 0) {
      return sign;
    }
  }
  const double left = (static_cast<double>(a.x) - static_cast<double>(c.x)) *
                      (static_cast<double>(b.y) - static_cast<double>(c.y));
  const double right = (static_cast<double>(a.y) - static_cast<double>(c.y)) *
                       (static_cast<double>(b.x) - static_cast<double>(c.x));
  const double det = left - right;
  // orient2d's bound (3 + 16 eps) eps (|left| + |right|), eps = 2^-53; nothing underflows:
  // every value is a multiple of 2^-149 and every nonzero product at least 2^-298.
  constexpr double kBound = (3.0 + 16.0 * 0x1p-53) * 0x1p-53;
  const double bound = kBound * ((left < 0 ? -left : left) + (right < 0 ? -right : right));
  if (det > bound) {
    return 1;
  }
  if (-det > bound) {
    return -1;
  }
  // det = ax by - ax cy - cx by - ay bx + ay cx + cy bx.
  const double ax = static_cast<double>(a.x), ay = static_cast<double>(a.y);
  const double bx = static_cast<double>(b.x), by = static_cast<double>(b.y);
  const double cx = static_cast<double>(c.x), cy = static_cast<double>(c.y);
  const double terms[6] = {ax * by, -(ax * cy), -(cx * by), -(ay * bx), ay * cx, cy * bx};
  // Grow a nonoverlapping expansion term by term; its sign is that of its largest component.
  double expansion[6];
  std::int32_t length = 0;
  for (const double t : terms) {
    double q = t;
    for (std::int32_t i = 0; i < length; ++i) {
      double sum = 0.0;
      double error = 0.0;
      two_sum(q, expansion[i], sum, error);
      expansion[i] = error;
      q = sum;
    }
    expansion[length++] = q;
  }
  for (std::int32_t i = length - 1; i >= 0; --i) {
    if (expansion[i] != 0.0) {
      return expansion[i] > 0.0 ? 1 : -1;
    }
  }
  return 0;
}

/// The sign of orientation(a, b, c): exact when every coordinate is a float (the core, and the
/// reference on a configuration's own points, so that both decide a scanner on the footprint's
/// boundary alike); otherwise the sign of the Wide value.
template <class S>
int orientation_sign(const Vec2T<S>& a, const Vec2T<S>& b, const Vec2T<S>& c) {
  if constexpr (std::is_same_v<S, float>) {
    return orientation_sign_exact(a, b, c);
  } else {
    const auto as_float = [](const S& x, float* f) {
      *f = static_cast<float>(x);
      return S(*f) == x;
    };
    Vec2 fa;
    Vec2 fb;
    Vec2 fc;
    if (as_float(a.x, &fa.x) && as_float(a.y, &fa.y) && as_float(b.x, &fb.x) &&
        as_float(b.y, &fb.y) && as_float(c.x, &fc.x) && as_float(c.y, &fc.y)) {
      return orientation_sign_exact(fa, fb, fc);
    }
    const WideOf<S> o = orientation(a, b, c);
    const WideOf<S> zero(0);
    return o > zero ? 1 : (o < zero ? -1 : 0);
  }
}

template <class S>
bool lexicographic_less(const Vec2T<S>& a, const Vec2T<S>& b) {
  return a.x < b.x || (a.x == b.x && a.y < b.y);
}

template <class S>
bool same_point(const Vec2T<S>& a, const Vec2T<S>& b) {
  return a.x == b.x && a.y == b.y;
}

/// Bottom-up natural merge sort: O(K log R) for R monotone runs, no recursion (std::sort
/// recurses), stable. A zone's points come as arcs, L + 1 points each, that are already monotone
/// in x, so a few merge passes sort them. `a` holds the result; `temp` needs the same size.
template <class S>
void natural_merge_sort(Vec2T<S>* a, Vec2T<S>* temp, std::int32_t count) {
  // Strictly descending runs (arcs of a reverse motion) are turned around first.
  for (std::int32_t i = 0; i < count;) {
    std::int32_t j = i + 1;
    if (j < count && lexicographic_less(a[j], a[i])) {
      while (j < count && lexicographic_less(a[j], a[j - 1])) {
        ++j;
      }
      for (std::int32_t lo = i, hi = j - 1; lo < hi; ++lo, --hi) {
        std::swap(a[lo], a[hi]);
      }
    } else {
      while (j < count && !lexicographic_less(a[j], a[j - 1])) {
        ++j;
      }
    }
    i = j;
  }
  Vec2T<S>* source = a;
  Vec2T<S>* target = temp;
  for (;;) {
    std::int32_t runs = 0;
    for (std::int32_t i = 0; i < count;) {
      std::int32_t middle = i + 1;
      while (middle < count && !lexicographic_less(source[middle], source[middle - 1])) {
        ++middle;
      }
      std::int32_t end = middle;
      if (middle < count) {
        ++end;
        while (end < count && !lexicographic_less(source[end], source[end - 1])) {
          ++end;
        }
      }
      std::int32_t l = i;
      std::int32_t r = middle;
      std::int32_t o = i;
      while (l < middle && r < end) {
        target[o++] = lexicographic_less(source[r], source[l]) ? source[r++] : source[l++];
      }
      while (l < middle) {
        target[o++] = source[l++];
      }
      while (r < end) {
        target[o++] = source[r++];
      }
      ++runs;
      i = end;
    }
    std::swap(source, target);
    if (runs <= 1) {
      break;
    }
  }
  if (source != a) {
    for (std::int32_t i = 0; i < count; ++i) {
      a[i] = source[i];
    }
  }
}

/// The octagon test of akl_toussaint_filter for float points with |coordinates| <= 2^60, each
/// edge decided in float where that is certain and by the exact sign elsewhere, so the points it
/// keeps are exactly the ones the exact test keeps. The edge test is (b - a) x (p - a) > 0 for the
/// edge a -> b. In float, with u = 2^-24 and M the largest |coordinate|: the edge vector, the two
/// differences, the two products and their difference are each rounded once, |p - a| <= 2 M, so
/// the error is at most about 4 u 2 M (|ex| + |ey|) + 2^-140 (underflow, 2^-149 per operation);
/// `band` = 16 u M (|ex| + |ey|) + 2^-100 covers it with room. M <= 2^60 keeps every product
/// below 2^122, far from overflow. All eight edges are computed for every point (an octagon of
/// fewer corners repeats its last edge, which changes no intersection): a fixed, branch-free
/// loop that the compiler turns into two 4-lane vector steps (kFloatVectors), since most points
/// of a zone lie inside the octagon and need all eight anyway. Without vector units the early
/// exit of the other paths is cheaper (qemu -icount: 12,500 more instructions per demo cycle on
/// Cortex-M4F, 16,000 on M7).
template <class S>
std::int32_t octagon_filter_in_float(std::span<const Vec2T<S>> points, const Vec2T<S>* polygon,
                                     std::int32_t corners, const S& largest, const S& box_x_lo,
                                     const S& box_x_hi, const S& box_y_lo, const S& box_y_hi, Vec2T<S>* out) {
  float ax[8];
  float ay[8];
  float ex[8];
  float ey[8];
  float band[8];
  for (std::int32_t i = 0; i < 8; ++i) {
    const std::int32_t e = i < corners ? i : corners - 1;
    const Vec2& a = polygon[e];
    const Vec2& b = polygon[e + 1 < corners ? e + 1 : 0];
    ax[i] = a.x;
    ay[i] = a.y;
    ex[i] = b.x - a.x;
    ey[i] = b.y - a.y;
    band[i] = 0x1p-20f * largest * ((ex[i] < 0 ? -ex[i] : ex[i]) + (ey[i] < 0 ? -ey[i] : ey[i])) + 0x1p-100f;
  }
  std::int32_t kept = 0;
  for (const Vec2T<S>& p : points) {
    if (p.x > box_x_lo && p.x < box_x_hi && p.y > box_y_lo && p.y < box_y_hi) {
      continue;
    }
    float det[8];
    for (std::int32_t i = 0; i < 8; ++i) {
      det[i] = ex[i] * (p.y - ay[i]) - ey[i] * (p.x - ax[i]);
    }
    std::int32_t certainly_inside = 0;
    std::int32_t certainly_outside = 0;
    for (std::int32_t i = 0; i < 8; ++i) {
      certainly_inside += det[i] > band[i] ? 1 : 0;
      certainly_outside += det[i] < -band[i] ? 1 : 0;
    }
    if (certainly_inside == 8) {
      continue;
    }
    bool inside = certainly_outside == 0;
    for (std::int32_t i = 0; inside && i < corners; ++i) {
      inside = det[i] > band[i] || orientation_sign(polygon[i], polygon[i + 1 < corners ? i + 1 : 0], p) > 0;
    }
    if (!inside) {
      out[kept] = p;
      ++kept;
    }
  }
  return kept;
}

/// Copies into `out`, in input order, the points not strictly inside the octagon of the extreme
/// points in the eight directions of the axes and diagonals: those cannot be hull vertices, and
/// most of a zone's points are interior. The octagon's vertices are input points, so it lies
/// inside the hull; repeated vertices are dropped so that no edge has zero length.
template <class S>
std::int32_t akl_toussaint_filter(std::span<const Vec2T<S>> points, Vec2T<S>* out) {
  // Counter-clockwise support directions: -x, -x-y, -y, x-y, x, x+y, y, y-x; each is the
  // maximum or the minimum of x, x+y, y or x-y.
  std::int32_t arg[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  // Float keys: a rounded x + y may pick a point one ulp short of the true extreme, which is
  // still an input point, so the polygon stays inside the hull.
  S lo_x = points[0].x;
  S hi_x = lo_x;
  S lo_y = points[0].y;
  S hi_y = lo_y;
  S lo_sum = lo_x + lo_y;
  S hi_sum = lo_sum;
  S lo_diff = lo_x - lo_y;
  S hi_diff = lo_diff;
  const auto n = static_cast<std::int32_t>(points.size());
  for (std::int32_t i = 1; i < n; ++i) {
    const S& x = points[static_cast<std::size_t>(i)].x;
    const S& y = points[static_cast<std::size_t>(i)].y;
    const S sum = x + y;
    const S diff = x - y;
    if (x < lo_x) { lo_x = x; arg[0] = i; }
    if (sum < lo_sum) { lo_sum = sum; arg[1] = i; }
    if (y < lo_y) { lo_y = y; arg[2] = i; }
    if (diff < lo_diff) { lo_diff = diff; arg[3] = i; }
    if (x > hi_x) { hi_x = x; arg[4] = i; }
    if (sum > hi_sum) { hi_sum = sum; arg[5] = i; }
    if (y > hi_y) { hi_y = y; arg[6] = i; }
    if (diff > hi_diff) { hi_diff = diff; arg[7] = i; }
  }
  // Slots: min x, min x+y, min y, min x-y, max x, max x+y, max y, max x-y. The ccw order of the
  // support directions is min x, min x+y, min y, max x-y, max x, max x+y, max y, min x-y.
  static constexpr int kOrder[8] = {0, 1, 2, 7, 4, 5, 6, 3};
  Vec2T<S> polygon[8];
  std::int32_t corners = 0;
  for (const int slot : kOrder) {
    const Vec2T<S>& e = points[static_cast<std::size_t>(arg[slot])];
    if (corners == 0 || !same_point(e, polygon[corners - 1])) {
      polygon[corners++] = e;
    }
  }
  while (corners > 1 && same_point(polygon[corners - 1], polygon[0])) {
    --corners;
  }
  if (corners < 3) {
    for (std::int32_t i = 0; i < n; ++i) {
      out[i] = points[static_cast<std::size_t>(i)];
    }
    return n;
  }
  // An axis-aligned box inside the octagon: x from the largest x of the three left-facing
  // corners (slots 0, 1, 3) to the smallest of the three right-facing ones (4, 5, 7), y from
  // the bottom-facing ones (1, 2, 7) to the top-facing ones (3, 5, 6). Each box corner lies on
  // the inner side of the octagon's edges, so a point strictly inside the box is interior; the
  // test is four float comparisons and settles most points without the edge tests.
  const auto corner = [&](int slot) -> const Vec2T<S>& {
    return points[static_cast<std::size_t>(arg[slot])];
  };
  const S box_x_lo = max_of(max_of(corner(0).x, corner(1).x), corner(3).x);
  const S box_x_hi = min_of(min_of(corner(4).x, corner(5).x), corner(7).x);
  const S box_y_lo = max_of(max_of(corner(1).y, corner(2).y), corner(7).y);
  const S box_y_hi = min_of(min_of(corner(5).y, corner(6).y), corner(3).y);
  if constexpr (std::is_same_v<S, float> && kFloatVectors) {
    if (const S largest = max_of(max_of(-lo_x, hi_x), max_of(-lo_y, hi_y)); largest <= 0x1p60f) {
      return octagon_filter_in_float(points, polygon, corners, largest, box_x_lo, box_x_hi, box_y_lo, box_y_hi, out);
    }
  }
  std::int32_t kept = 0;
  if constexpr (std::is_same_v<S, float> && kSoftDouble) {
    // For float points each edge is decided by the exact sign, through the float filter on
    // the edge's own vector first (orient2d of (b, p, a): (b - a) x (p - a), the same sign):
    // the Wide band below settles only what the sign would (det > band means sign > 0, det <
    // -band sign < 0), so the kept points are the same, at float cost.
    float fex[8];
    float fey[8];
    for (std::int32_t i = 0; i < corners; ++i) {
      const Vec2& b = polygon[i + 1 < corners ? i + 1 : 0];
      fex[i] = b.x - polygon[i].x;
      fey[i] = b.y - polygon[i].y;
    }
    for (const Vec2T<S>& p : points) {
      if (p.x > box_x_lo && p.x < box_x_hi && p.y > box_y_lo && p.y < box_y_hi) {
        continue;
      }
      bool inside = true;
      for (std::int32_t i = 0; inside && i < corners; ++i) {
        const Vec2& a = polygon[i];
        int sign = float_filter_sign(fex[i] * (p.y - a.y), fey[i] * (p.x - a.x));
        if (sign == 0) {
          sign = orientation_sign(a, polygon[i + 1 < corners ? i + 1 : 0], p);
        }
        inside = sign > 0;
      }
      if (!inside) {
        out[kept] = p;
        ++kept;
      }
    }
    return kept;
  }
  // Edge tests in Wide: ex (y - ay) - ey (x - ax). Each product carries at most three roundings
  // (the edge vector, the difference, the product), the difference one more, and |x - ax|,
  // |y - ay| <= 2 M (M the largest |coordinate|), so 16 eps M (|ex| + |ey|) bounds the error
  // with room. Within that band the sign is decided exactly: a hull vertex judged inside would
  // be lost from the hull.
  using W = WideOf<S>;
  using std::abs;
  const W largest = static_cast<W>(max_of(max_of(abs(lo_x), abs(hi_x)), max_of(abs(lo_y), abs(hi_y))));
  const W error_scale = W(16) * static_cast<W>(ScalarTraits<W>::epsilon()) * largest;
  W ax[8];
  W ay[8];
  W ex[8];
  W ey[8];
  W band[8];
  for (std::int32_t i = 0; i < corners; ++i) {
    const Vec2T<S>& a = polygon[i];
    const Vec2T<S>& b = polygon[i + 1 < corners ? i + 1 : 0];
    ax[i] = static_cast<W>(a.x);
    ay[i] = static_cast<W>(a.y);
    ex[i] = static_cast<W>(b.x) - ax[i];
    ey[i] = static_cast<W>(b.y) - ay[i];
    band[i] = error_scale * (abs(ex[i]) + abs(ey[i]));
  }
  for (const Vec2T<S>& p : points) {
    if (p.x > box_x_lo && p.x < box_x_hi && p.y > box_y_lo && p.y < box_y_hi) {
      continue;
    }
    const W x = static_cast<W>(p.x);
    const W y = static_cast<W>(p.y);
    bool inside = true;
    for (std::int32_t i = 0; inside && i < corners; ++i) {
      const W det = ex[i] * (y - ay[i]) - ey[i] * (x - ax[i]);
      if (!(det > band[i])) {
        inside = det >= -band[i] && orientation_sign(polygon[i], polygon[i + 1 < corners ? i + 1 : 0], p) > 0;
      }
    }
    if (!inside) {
      out[kept] = p;
      ++kept;
    }
  }
  return kept;
}

template <class S>
Status convex_hull(std::span<const Vec2T<S>> points, std::span<Vec2T<S>> scratch,
                   std::span<Vec2T<S>> hull, std::int32_t* hull_count) {
  *hull_count = 0;
  const auto n = static_cast<std::int32_t>(points.size());
  if (n == 0) {
    return Status::shape_empty;
  }
  if (static_cast<std::int32_t>(scratch.size()) < n ||
      static_cast<std::int32_t>(hull.size()) < hull_capacity(n)) {
    return Status::capacity_exceeded;
  }
  std::int32_t m = akl_toussaint_filter(points, scratch.data());
  natural_merge_sort(scratch.data(), hull.data(), m);  // hull is free until the chain
  // Exact duplicates would make the chain keep a zero-length edge.
  std::int32_t unique = 1;
  for (std::int32_t i = 1; i < m; ++i) {
    if (!same_point(scratch[static_cast<std::size_t>(i)], scratch[static_cast<std::size_t>(unique - 1)])) {
      scratch[static_cast<std::size_t>(unique)] = scratch[static_cast<std::size_t>(i)];
      ++unique;
    }
  }
  m = unique;
  if (m == 1) {
    hull[0] = scratch[0];
    *hull_count = 1;
    return Status::safe;
  }
  const Vec2T<S>* p = scratch.data();
  Vec2T<S>* h = hull.data();
  std::int32_t k = 0;
  for (std::int32_t i = 0; i < m; ++i) {  // lower chain, left to right
    while (k >= 2 && orientation_sign(h[k - 2], h[k - 1], p[i]) <= 0) {
      --k;
    }
    h[k] = p[i];
    ++k;
  }
  const std::int32_t lower = k + 1;
  for (std::int32_t i = m - 2; i >= 0; --i) {  // upper chain, right to left
    while (k >= lower && orientation_sign(h[k - 2], h[k - 1], p[i]) <= 0) {
      --k;
    }
    h[k] = p[i];
    ++k;
  }
  *hull_count = k - 1;  // the last point repeats the first
  return Status::safe;
}

}  // namespace sams::detail
