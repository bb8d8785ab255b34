// SPDX-License-Identifier: MIT
// Convex hull (Andrew's monotone chain) with an Akl-Toussaint pre-filter; no heap, no recursion.
#pragma once

#include <cstdint>
#include <span>
#include <utility>

#include "sams/detail/common.hpp"
#include "sams/types.hpp"

namespace sams::detail {

/// Twice the signed area of (a, b, c), in Wide precision: > 0 when c is left of a->b. For float
/// input the coordinate differences and products are exact in double for coordinates of similar
/// magnitude, so the sign is right even for nearly collinear points.
template <class S>
WideOf<S> orientation(const Vec2T<S>& a, const Vec2T<S>& b, const Vec2T<S>& c) {
  using W = WideOf<S>;
  const W abx = static_cast<W>(b.x) - static_cast<W>(a.x);
  const W aby = static_cast<W>(b.y) - static_cast<W>(a.y);
  const W acx = static_cast<W>(c.x) - static_cast<W>(a.x);
  const W acy = static_cast<W>(c.y) - static_cast<W>(a.y);
  return abx * acy - aby * acx;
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

/// Copies into `out`, in input order, the points not strictly inside the octagon of the extreme
/// points in the eight directions of the axes and diagonals: those cannot be hull vertices, and
/// most of a zone's points are interior. The octagon's vertices are input points, so it lies
/// inside the hull; repeated vertices are dropped so that no edge has zero length.
template <class S>
std::int32_t akl_toussaint_filter(std::span<const Vec2T<S>> points, Vec2T<S>* out) {
  using W = WideOf<S>;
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
  W ax[8];
  W ay[8];
  W ex[8];
  W ey[8];
  for (std::int32_t i = 0; i < corners; ++i) {
    const Vec2T<S>& a = polygon[i];
    const Vec2T<S>& b = polygon[i + 1 < corners ? i + 1 : 0];
    ax[i] = static_cast<W>(a.x);
    ay[i] = static_cast<W>(a.y);
    ex[i] = static_cast<W>(b.x) - ax[i];
    ey[i] = static_cast<W>(b.y) - ay[i];
  }
  const W zero(0);
  std::int32_t kept = 0;
  for (const Vec2T<S>& p : points) {
    if (p.x > box_x_lo && p.x < box_x_hi && p.y > box_y_lo && p.y < box_y_hi) {
      continue;
    }
    const W x = static_cast<W>(p.x);
    const W y = static_cast<W>(p.y);
    bool inside = true;
    for (std::int32_t i = 0; inside && i < corners; ++i) {
      inside = ex[i] * (y - ay[i]) - ey[i] * (x - ax[i]) > zero;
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
  const WideOf<S> zero(0);
  const Vec2T<S>* p = scratch.data();
  Vec2T<S>* h = hull.data();
  std::int32_t k = 0;
  for (std::int32_t i = 0; i < m; ++i) {  // lower chain, left to right
    while (k >= 2 && orientation(h[k - 2], h[k - 1], p[i]) <= zero) {
      --k;
    }
    h[k] = p[i];
    ++k;
  }
  const std::int32_t lower = k + 1;
  for (std::int32_t i = m - 2; i >= 0; --i) {  // upper chain, right to left
    while (k >= lower && orientation(h[k - 2], h[k - 1], p[i]) <= zero) {
      --k;
    }
    h[k] = p[i];
    ++k;
  }
  *hull_count = k - 1;  // the last point repeats the first
  return Status::safe;
}

}  // namespace sams::detail
