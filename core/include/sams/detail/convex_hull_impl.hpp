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

/// Heapsort: O(K log K) in the worst case, in place, no recursion (std::sort recurses).
template <class S>
void heap_sort(Vec2T<S>* a, std::int32_t count) {
  const auto sift_down = [a](std::int32_t root, std::int32_t end) {
    for (;;) {
      std::int32_t child = 2 * root + 1;
      if (child >= end) {
        return;
      }
      if (child + 1 < end && lexicographic_less(a[child], a[child + 1])) {
        ++child;
      }
      if (!lexicographic_less(a[root], a[child])) {
        return;
      }
      std::swap(a[root], a[child]);
      root = child;
    }
  };
  for (std::int32_t start = count / 2 - 1; start >= 0; --start) {
    sift_down(start, count);
  }
  for (std::int32_t end = count - 1; end > 0; --end) {
    std::swap(a[0], a[end]);
    sift_down(0, end);
  }
}

/// Copies into `out` the points not strictly inside the quadrilateral of the four extreme points:
/// those cannot be hull vertices, and most of a zone's points are interior.
template <class S>
std::int32_t akl_toussaint_filter(std::span<const Vec2T<S>> points, Vec2T<S>* out) {
  Vec2T<S> left = points[0];
  Vec2T<S> right = points[0];
  Vec2T<S> bottom = points[0];
  Vec2T<S> top = points[0];
  for (const Vec2T<S>& p : points) {
    if (lexicographic_less(p, left)) {
      left = p;
    }
    if (lexicographic_less(right, p)) {
      right = p;
    }
    if (p.y < bottom.y || (p.y == bottom.y && p.x < bottom.x)) {
      bottom = p;
    }
    if (p.y > top.y || (p.y == top.y && p.x > top.x)) {
      top = p;
    }
  }
  const WideOf<S> zero(0);
  std::int32_t kept = 0;
  for (const Vec2T<S>& p : points) {
    const bool inside = orientation(left, bottom, p) > zero && orientation(bottom, right, p) > zero &&
                        orientation(right, top, p) > zero && orientation(top, left, p) > zero;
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
  heap_sort(scratch.data(), m);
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
