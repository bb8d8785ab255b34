// SPDX-License-Identifier: MIT
// Target `hull`: the convex hull alone. Input: u16 count (at most 64: the footprint's limit; the
// zone's hulls of up to 16,704 points come through zone_diff and sampling), then count
// (f32 x, f32 y) raw bit pairs; non-finite points are dropped (the pipeline never passes them).
// Findings: a point outside the hull, a vertex not from the input, a non-convex or clockwise
// turn, a duplicate vertex, a write past a buffer (sentinels), a crash or trapped FP exception.
//
// Cost (>= 50,000 exec/s on one core): the oracle runs without coverage or sanitizer
// instrumentation (kOracle; no std:: algorithm, no allocation), the duplicate check sorts
// instead of comparing all pairs, every
// distance test compares squares (no hypot), and, when every turn of the hull is certainly
// convex, an input point strictly inside a fan triangle (hull[0], hull[i], hull[i+1]) of the
// hull's own vertices (then inside the polygon) is accepted after a binary search;
// only points on or near the boundary (and the hull's vertices, found by binary search) get the
// full winding-number and point-to-polygon distance test. What is checked is unchanged.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "fuzz/fuzz_input.hpp"
#include "sams/convex_hull.hpp"

#if defined(__clang__)
#define kOracle __attribute__((no_sanitize("coverage", "address", "undefined")))
#else
#define kOracle
#endif

namespace {

using LD = long double;
constexpr std::size_t kMaxPoints = 64;

// Orientation in long double: products of floats are exact (48 bits), so only the final
// difference rounds.
kOracle LD orientation(const sams::Vec2& a, const sams::Vec2& b, const sams::Vec2& c) {
  return (static_cast<LD>(b.x) - a.x) * (static_cast<LD>(c.y) - a.y) -
         (static_cast<LD>(b.y) - a.y) * (static_cast<LD>(c.x) - a.x);
}

// What the double predicate of core/ may get wrong: its coordinate differences and products
// round at ~2^-53 of the largest coordinate M of the input, so a chain decision can misjudge a
// point lying within ~2^-50 M of a hull line. Every check is therefore a distance and allows
// delta = 2^-45 M (far below q_num = 1e-3 M, which absorbs it in the zone): a vertex may dent the
// polygon by at most delta from the chord of its neighbours, and an input point may lie outside
// the polygon by at most delta.
kOracle LD segment_distance2(const sams::Vec2& a, const sams::Vec2& b, const sams::Vec2& p) {
  const LD ex = static_cast<LD>(b.x) - a.x, ey = static_cast<LD>(b.y) - a.y;
  const LD px = static_cast<LD>(p.x) - a.x, py = static_cast<LD>(p.y) - a.y;
  const LD len2 = ex * ex + ey * ey;
  const LD t = len2 > 0 ? std::clamp((px * ex + py * ey) / len2, 0.0L, 1.0L) : 0.0L;
  const LD dx = px - t * ex, dy = py - t * ey;
  return dx * dx + dy * dy;
}

// Winding number of the closed polygon around p (0 outside).
kOracle int winding(const sams::Vec2* h, std::int32_t k, const sams::Vec2& p) {
  int w = 0;
  for (std::int32_t i = 0; i < k; ++i) {
    const sams::Vec2& a = h[i];
    const sams::Vec2& b = h[(i + 1) % k];
    if (a.y <= p.y) {
      if (b.y > p.y && orientation(a, b, p) > 0) ++w;
    } else if (b.y <= p.y && orientation(a, b, p) < 0) {
      --w;
    }
  }
  return w;
}

kOracle bool less(const sams::Vec2& a, const sams::Vec2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

// Insertion sort and binary search of at most 64 points, written here so that no instrumented
// std:: template runs in the oracle.
kOracle void sort_points(sams::Vec2* a, std::size_t n) {
  for (std::size_t i = 1; i < n; ++i) {
    const sams::Vec2 x = a[i];
    std::size_t j = i;
    for (; j > 0 && less(x, a[j - 1]); --j) a[j] = a[j - 1];
    a[j] = x;
  }
}

kOracle bool contains_point(const sams::Vec2* a, std::size_t n, const sams::Vec2& x) {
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

/// Whether p lies strictly inside the fan triangle (h[0], h[i], h[i+1]) that the binary search
/// on orientations about h[0] picks; `band` is an absolute orientation margin.
kOracle bool strictly_in_fan(const sams::Vec2* h, std::int32_t k, const sams::Vec2& p, LD band) {
  if (k < 3) return false;
  if (!(orientation(h[0], h[1], p) > band) || !(orientation(h[0], h[k - 1], p) < -band)) return false;
  std::int32_t lo = 1, hi = k - 1;  // orientation(h0, h[lo], p) > 0 >= orientation(h0, h[hi], p)
  while (hi - lo > 1) {
    const std::int32_t mid = (lo + hi) / 2;
    if (orientation(h[0], h[mid], p) > 0) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return orientation(h[0], h[lo], p) > band && orientation(h[lo], h[hi], p) > band && orientation(h[hi], h[0], p) > band;
}

struct Failure {
  const char* requirement = nullptr;
  const char* what = nullptr;
  sams::Vec2 point{};
  LD distance = 0;
};

/// Every check on the result; the first failure, or requirement == nullptr.
kOracle Failure judge(const sams::Vec2* points, std::size_t n, const sams::Vec2* hull, std::int32_t k, LD scale) {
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
      return {"hull", "a hull vertex is not an input point"};
    }
    if (i > 0 && vertices[i].x == vertices[i - 1].x && vertices[i].y == vertices[i - 1].y) {
      return {"hull", "duplicate vertex"};
    }
  }
  const LD delta = scale * 0x1p-45L;
  // A fan triangle's orientations are twice its area; 2^-40 M^2 is far above the rounding of
  // long double (~2^-59 M^2) and keeps the shortcut away from any decision a dent could change.
  const LD band = scale * scale * 0x1p-40L;
  bool strictly_convex = k >= 3;  // every turn certainly left: the fan triangles lie in the polygon
  if (k >= 3) {
    for (std::int32_t i = 0; i < k; ++i) {
      const Vec2& a = hull[i];
      const Vec2& b = hull[(i + 1) % k];
      const Vec2& c = hull[(i + 2) % k];
      const LD o = orientation(a, b, c);  // o < -delta |ac|  <=>  o < 0 and o^2 > delta^2 |ac|^2
      const LD cx = static_cast<LD>(c.x) - a.x, cy = static_cast<LD>(c.y) - a.y;
      if (o < 0 && o * o > delta * delta * (cx * cx + cy * cy)) return {"hull", "a clockwise turn"};
      if (!(o > band)) strictly_convex = false;
    }
  }
  for (std::size_t j = 0; j < n; ++j) {
    const Vec2& p = points[j];
    if (contains_point(vertices, static_cast<std::size_t>(k), p)) continue;  // a vertex: distance 0
    if (strictly_convex && strictly_in_fan(hull, k, p, band)) continue;
    if (k >= 3 && winding(hull, k, p) != 0) continue;
    LD nearest = std::numeric_limits<LD>::infinity();
    for (std::int32_t i = 0; i < k && nearest > delta * delta; ++i) {
      nearest = std::fmin(nearest, segment_distance2(hull[i], hull[(i + 1) % k], p));
    }
    if (nearest > delta * delta) return {"hull", "an input point outside the hull", p, std::sqrt(nearest)};
  }
  return {};
}

// Decoding, sentinels and their checks stay out of the coverage instrumentation too: their
// size_t loops cost a traced 64-bit compare per element and add no feature of the core.
kOracle std::size_t decode(const std::uint8_t* data, std::size_t size, sams::Vec2* points, LD* scale) {
  const std::size_t count = std::min<std::size_t>(data[0] | (data[1] << 8), kMaxPoints);
  std::size_t n = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const sams::Vec2 p{sams::fuzz::float_at(data, size, 2 + 8 * i), sams::fuzz::float_at(data, size, 2 + 8 * i + 4)};
    // |coordinate| <= 1e18 keeps the long double check free of overflow; zone points are < 1e4.
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::fabs(p.x) < 1e18f && std::fabs(p.y) < 1e18f) {
      points[n++] = p;
    }
  }
  *scale = 0;
  for (std::size_t i = 0; i < n; ++i) *scale = std::fmax(*scale, std::fmax(std::fabs(points[i].x), std::fabs(points[i].y)));
  return n;
}

constexpr float kSentinel = -12345.0f;

kOracle void fill_sentinels(sams::Vec2* a, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) a[i] = sams::Vec2{kSentinel, kSentinel};
}

kOracle bool sentinels_intact(const sams::Vec2* a, std::size_t from, std::size_t to) {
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
  LD scale = 0;
  const std::size_t n = decode(data, size, points, &scale);
  if (n == 0) return -1;
  Vec2 scratch[kMaxPoints + 4];
  Vec2 hull[2 * kMaxPoints + 4];
  fill_sentinels(scratch, n + 4);
  fill_sentinels(hull, 2 * n + 4);
  std::int32_t k = 0;
  sams::Status st;
  {
    sams::fuzz::FpTrap trap;
    st = sams::convex_hull(std::span<const Vec2>(points, n), std::span<Vec2>(scratch, n), std::span<Vec2>(hull, 2 * n), &k);
  }
  if (st != sams::Status::safe) sams::fuzz::report_finding("hull", "a non-empty point set was refused");
  if (!sentinels_intact(scratch, n, n + 4)) sams::fuzz::report_finding("IN-1", "scratch written past its capacity");
  if (!sentinels_intact(hull, 2 * n, 2 * n + 4)) sams::fuzz::report_finding("IN-1", "hull written past its capacity");
  const Failure f = judge(points, n, hull, k, scale);
  if (f.requirement != nullptr) {
    if (f.distance > 0) {
      std::fprintf(stderr, "point (%a, %a) is %Lg outside the hull (allowed %Lg)\n", f.point.x, f.point.y, f.distance,
                   scale * 0x1p-45L);
    }
    std::fprintf(stderr, "%zu points, hull of %d:", n, k);
    for (std::int32_t i = 0; i < k && i < 2 * static_cast<std::int32_t>(n); ++i) std::fprintf(stderr, " (%a, %a)", hull[i].x, hull[i].y);
    std::fprintf(stderr, "\n");
    sams::fuzz::report_finding(f.requirement, f.what);
  }
  return 0;
}
