// SPDX-License-Identifier: MIT
// REQ-FILE: SZ-2 OVF-1
// Target `hull`: the convex hull alone. Input: u16 count (at most 64: the footprint's limit; the
// zone's hulls of up to 16,704 points come through zone_diff and sampling), then count
// (f32 x, f32 y) raw bit pairs; non-finite points are dropped (the pipeline never passes them).
// Findings: a point outside the hull, a vertex not from the input, a collinear, clockwise or
// reflex turn, a duplicate vertex, a first vertex that is not the lexicographically smallest, a
// write past a buffer (sentinels), a crash or trapped FP exception. The core's predicate is exact
// for float points, so every check is exact too: judge::orientation_sign_exact (long double with
// Shewchuk's error bound, then an exact expansion of the determinant; no core code).
//
// Cost (>= 50,000 exec/s on one core): the oracle runs without coverage or sanitizer
// instrumentation (SAMS_FUZZ_JUDGE; no std:: algorithm, no allocation), the vertex checks sort instead of
// comparing all pairs, and each input point is located in the hull's fan around hull[0] by a
// binary search: O(n log k) orientations.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "fuzz/fuzz_input.hpp"
#include "judge/core_run.hpp"
#include "judge/domain.hpp"
#include "sams/convex_hull.hpp"


namespace {

constexpr std::size_t kMaxPoints = 64;

SAMS_FUZZ_JUDGE int orientation(const sams::Vec2& a, const sams::Vec2& b, const sams::Vec2& c) {
  return sams::judge::orientation_sign_exact(a, b, c);
}

SAMS_FUZZ_JUDGE bool less(const sams::Vec2& a, const sams::Vec2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

// Insertion sort and binary search of at most 64 points, written here so that no instrumented
// std:: template runs in the oracle.
SAMS_FUZZ_JUDGE void sort_points(sams::Vec2* a, std::size_t n) {
  for (std::size_t i = 1; i < n; ++i) {
    const sams::Vec2 x = a[i];
    std::size_t j = i;
    for (; j > 0 && less(x, a[j - 1]); --j) a[j] = a[j - 1];
    a[j] = x;
  }
}

SAMS_FUZZ_JUDGE bool contains_point(const sams::Vec2* a, std::size_t n, const sams::Vec2& x) {
  std::size_t lo = 0, hi = n;  // first index with !(a[i] < x)
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    if (less(a[mid], x)) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  return lo < n && !less(x, a[lo]);
}

/// Whether p lies in the strictly convex, counter-clockwise polygon h (k >= 3) or on its
/// boundary: p must be in the cone at h[0], then on the inner side of the edge that closes the
/// fan wedge (h[0], h[lo], h[hi]) it falls in.
SAMS_FUZZ_JUDGE bool in_convex_polygon(const sams::Vec2* h, std::int32_t k, const sams::Vec2& p) {
  if (orientation(h[0], h[1], p) < 0 || orientation(h[0], h[k - 1], p) > 0) return false;
  std::int32_t lo = 1, hi = k - 1;  // orientation(h0, h[lo], p) >= 0, and p is not beyond h[hi]
  while (hi - lo > 1) {
    const std::int32_t mid = (lo + hi) / 2;
    if (orientation(h[0], h[mid], p) >= 0) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return orientation(h[lo], h[hi], p) >= 0;
}

struct Failure {
  const char* requirement = nullptr;
  const char* what = nullptr;
  sams::Vec2 point{};
};

/// Every check on the result; the first failure, or requirement == nullptr.
SAMS_FUZZ_JUDGE Failure judge(const sams::Vec2* points, std::size_t n, const sams::Vec2* hull, std::int32_t k) {
  using sams::Vec2;
  if (k < 1 || static_cast<std::size_t>(k) > n) return {"hull", "vertex count out of range"};
  Vec2 sorted[kMaxPoints];
  Vec2 vertices[kMaxPoints];
  for (std::size_t i = 0; i < n; ++i) sorted[i] = points[i];
  for (std::int32_t i = 0; i < k; ++i) vertices[i] = hull[i];
  sort_points(sorted, n);
  sort_points(vertices, static_cast<std::size_t>(k));
  for (std::int32_t i = 0; i < k; ++i) {
    if (!contains_point(sorted, n, vertices[i])) {
      return {"hull", "a hull vertex is not an input point", vertices[i]};
    }
    if (i > 0 && vertices[i].x == vertices[i - 1].x && vertices[i].y == vertices[i - 1].y) {
      return {"hull", "duplicate vertex", vertices[i]};
    }
  }
  if (hull[0].x != sorted[0].x || hull[0].y != sorted[0].y) {
    return {"hull", "the first vertex is not the lexicographically smallest point", hull[0]};
  }
  for (std::int32_t i = 0; k >= 3 && i < k; ++i) {
    if (orientation(hull[i], hull[(i + 1) % k], hull[(i + 2) % k]) <= 0) {
      return {"hull", "a collinear, clockwise or reflex turn", hull[(i + 1) % k]};
    }
  }
  for (std::size_t j = 0; j < n; ++j) {
    const Vec2& p = points[j];
    if (contains_point(vertices, static_cast<std::size_t>(k), p)) continue;  // a vertex
    bool inside;
    if (k == 1) {
      inside = p.x == hull[0].x && p.y == hull[0].y;
    } else if (k == 2) {  // on the segment from the smallest point to the largest
      inside = orientation(hull[0], hull[1], p) == 0 && !less(p, hull[0]) && !less(hull[1], p);
    } else {
      inside = in_convex_polygon(hull, k, p);
    }
    if (!inside) return {"hull", "an input point outside the hull", p};
  }
  return {};
}

// Decoding, sentinels and their checks stay out of the coverage instrumentation too: their
// size_t loops cost a traced 64-bit compare per element and add no feature of the core.
SAMS_FUZZ_JUDGE std::size_t decode(const std::uint8_t* data, std::size_t size, sams::Vec2* points) {
  const std::size_t count = std::min<std::size_t>(data[0] | (data[1] << 8), kMaxPoints);
  std::size_t n = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const sams::Vec2 p{sams::fuzz::float_at(data, size, 2 + 8 * i), sams::fuzz::float_at(data, size, 2 + 8 * i + 4)};
    // |coordinate| < 1e18: the Akl-Toussaint keys x + y and x - y are float sums, which overflow
    // beyond 1.7e38 (the pipeline's points are below 1e4: SPEC §3 bounds them).
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::fabs(p.x) < 1e18f && std::fabs(p.y) < 1e18f) {
      points[n++] = p;
    }
  }
  return n;
}

constexpr float kSentinel = -12345.0f;

SAMS_FUZZ_JUDGE void fill_sentinels(sams::Vec2* a, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) a[i] = sams::Vec2{kSentinel, kSentinel};
}

SAMS_FUZZ_JUDGE bool sentinels_intact(const sams::Vec2* a, std::size_t from, std::size_t to) {
  for (std::size_t i = from; i < to; ++i) {
    if (a[i].x != kSentinel) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using sams::Vec2;
  if (size < 2) return -1;
  Vec2 points[kMaxPoints];
  const std::size_t n = decode(data, size, points);
  if (n == 0) return -1;
  Vec2 scratch[kMaxPoints + 4];
  Vec2 hull[2 * kMaxPoints + 4];
  fill_sentinels(scratch, n + 4);
  fill_sentinels(hull, 2 * n + 4);
  std::int32_t k = 0;
  sams::Status st;
  {
    sams::judge::FpTrap trap;
    st = sams::convex_hull(std::span<const Vec2>(points, n), std::span<Vec2>(scratch, n), std::span<Vec2>(hull, 2 * n), &k);
  }
  if (st != sams::Status::safe) sams::fuzz::report_finding("hull", "a non-empty point set was refused");
  if (!sentinels_intact(scratch, n, n + 4)) sams::fuzz::report_finding("IN-1", "scratch written past its capacity");
  if (!sentinels_intact(hull, 2 * n, 2 * n + 4)) sams::fuzz::report_finding("IN-1", "hull written past its capacity");
  const Failure f = judge(points, n, hull, k);
  if (f.requirement != nullptr) {
    std::fprintf(stderr, "at (%a, %a)\n", f.point.x, f.point.y);
    std::fprintf(stderr, "%zu points, hull of %d:", n, k);
    for (std::int32_t i = 0; i < k && i < 2 * static_cast<std::int32_t>(n); ++i) std::fprintf(stderr, " (%a, %a)", hull[i].x, hull[i].y);
    std::fprintf(stderr, "\n");
    sams::fuzz::report_finding(f.requirement, f.what);
  }
  return 0;
}
