// SPDX-License-Identifier: MIT
// Target `hull`: the convex hull alone. Input: u16 count, then count (f32 x, f32 y) raw bit
// pairs; non-finite points are dropped (the pipeline never passes them). Findings: a point
// outside the hull, a vertex not from the input, a non-convex or clockwise turn, a duplicate
// vertex, a write past a buffer (sentinels), a crash or trapped FP exception.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "fuzz/fuzz_input.hpp"
#include "sams/convex_hull.hpp"

namespace {

using LD = long double;

// Orientation in long double: products of floats are exact (48 bits), so only the final
// difference rounds.
LD orientation(const sams::Vec2& a, const sams::Vec2& b, const sams::Vec2& c) {
  return (static_cast<LD>(b.x) - a.x) * (static_cast<LD>(c.y) - a.y) -
         (static_cast<LD>(b.y) - a.y) * (static_cast<LD>(c.x) - a.x);
}

// What the double predicate of core/ may get wrong: its coordinate differences and products
// round at ~2^-53 of the largest coordinate M of the input, so a chain decision can misjudge a
// point lying within ~2^-50 M of a hull line. Every check is therefore a distance and allows
// delta = 2^-45 M (far below q_num = 1e-3 M, which absorbs it in the zone): a vertex may dent the
// polygon by at most delta from the chord of its neighbours, and an input point may lie outside
// the polygon by at most delta.
LD segment_distance(const sams::Vec2& a, const sams::Vec2& b, const sams::Vec2& p) {
  const LD ex = static_cast<LD>(b.x) - a.x, ey = static_cast<LD>(b.y) - a.y;
  const LD px = static_cast<LD>(p.x) - a.x, py = static_cast<LD>(p.y) - a.y;
  const LD len2 = ex * ex + ey * ey;
  const LD t = len2 > 0 ? std::clamp((px * ex + py * ey) / len2, 0.0L, 1.0L) : 0.0L;
  return std::hypot(px - t * ex, py - t * ey);
}

// Winding number of the closed polygon around p (0 outside).
int winding(const std::vector<sams::Vec2>& h, std::int32_t k, const sams::Vec2& p) {
  int w = 0;
  for (std::int32_t i = 0; i < k; ++i) {
    const sams::Vec2& a = h[static_cast<std::size_t>(i)];
    const sams::Vec2& b = h[static_cast<std::size_t>((i + 1) % k)];
    if (a.y <= p.y) {
      if (b.y > p.y && orientation(a, b, p) > 0) ++w;
    } else if (b.y <= p.y && orientation(a, b, p) < 0) {
      --w;
    }
  }
  return w;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using sams::Vec2;
  if (size < 2) return -1;
  const std::size_t count = std::min<std::size_t>(data[0] | (data[1] << 8), 512);
  std::vector<Vec2> points;
  for (std::size_t i = 0; i < count; ++i) {
    const Vec2 p{sams::fuzz::float_at(data, size, 2 + 8 * i), sams::fuzz::float_at(data, size, 2 + 8 * i + 4)};
    // |coordinate| <= 1e18 keeps the long double check free of overflow; zone points are < 1e4.
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::fabs(p.x) < 1e18f && std::fabs(p.y) < 1e18f) {
      points.push_back(p);
    }
  }
  if (points.empty()) return -1;
  LD scale = 0;
  for (const Vec2& p : points) scale = std::fmax(scale, std::fmax(std::fabs(p.x), std::fabs(p.y)));
  constexpr float kSentinel = -12345.0f;
  const std::size_t n = points.size();
  std::vector<Vec2> scratch(n + 4, Vec2{kSentinel, kSentinel});
  std::vector<Vec2> hull(2 * n + 4, Vec2{kSentinel, kSentinel});
  std::int32_t k = 0;
  sams::Status st;
  {
    sams::fuzz::FpTrap trap;
    st = sams::convex_hull(std::span<const Vec2>(points), std::span<Vec2>(scratch.data(), n),
                           std::span<Vec2>(hull.data(), 2 * n), &k);
  }
  if (st != sams::Status::safe) sams::fuzz::report_finding("hull", "a non-empty point set was refused");
  for (std::size_t i = n; i < scratch.size(); ++i) {
    if (scratch[i].x != kSentinel) sams::fuzz::report_finding("IN-1", "scratch written past its capacity");
  }
  for (std::size_t i = 2 * n; i < hull.size(); ++i) {
    if (hull[i].x != kSentinel) sams::fuzz::report_finding("IN-1", "hull written past its capacity");
  }
  if (k < 1 || static_cast<std::size_t>(k) > n) sams::fuzz::report_finding("hull", "vertex count out of range");
  std::vector<Vec2> sorted = points;
  const auto less = [](const Vec2& a, const Vec2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); };
  std::sort(sorted.begin(), sorted.end(), less);
  for (std::int32_t i = 0; i < k; ++i) {
    if (!std::binary_search(sorted.begin(), sorted.end(), hull[i], less)) {
      sams::fuzz::report_finding("hull", "a hull vertex is not an input point");
    }
    for (std::int32_t j = i + 1; j < k; ++j) {
      if (hull[i].x == hull[j].x && hull[i].y == hull[j].y) sams::fuzz::report_finding("hull", "duplicate vertex");
    }
  }
  const LD delta = scale * 0x1p-45L;
  if (k >= 3) {
    for (std::int32_t i = 0; i < k; ++i) {
      const Vec2& a = hull[i];
      const Vec2& b = hull[(i + 1) % k];
      const Vec2& c = hull[(i + 2) % k];
      const LD chord = std::hypot(static_cast<LD>(c.x) - a.x, static_cast<LD>(c.y) - a.y);
      if (orientation(a, b, c) < -delta * chord) sams::fuzz::report_finding("hull", "a clockwise turn");
    }
  }
  for (const Vec2& p : points) {
    if (k >= 3 && winding(hull, k, p) != 0) continue;
    LD nearest = std::numeric_limits<LD>::infinity();
    for (std::int32_t i = 0; i < k; ++i) nearest = std::fmin(nearest, segment_distance(hull[i], hull[(i + 1) % k], p));
    if (nearest > delta) {
      std::fprintf(stderr, "point (%a, %a) is %Lg outside the hull (allowed %Lg)\n", p.x, p.y, nearest, delta);
      sams::fuzz::report_finding("hull", "an input point outside the hull");
    }
  }
  return 0;
}
