// SPDX-License-Identifier: MIT
// REQ-FILE: SZ-2 OVF-1
// Target `hull`: the convex hull alone. Input: u16 count (at most 64: the footprint's limit; the
// zone's hulls of up to 16,704 points come through zone_diff and sampling), then count
// (f32 x, f32 y) raw bit pairs; non-finite points are dropped (the pipeline never passes them).
// Findings: a point outside the hull, a vertex not from the input, a collinear, clockwise or
// reflex turn, a duplicate vertex, a first vertex that is not the lexicographically smallest, a
// write past a buffer (sentinels), a crash or trapped FP exception. The core's predicate is exact
// for float points, so every check is exact too: judge::hull_problem, the one hull check.
//
// Cost (>= 50,000 exec/s on one core): the judge runs without coverage or sanitizer
// instrumentation (judge/ objects are built plain), in O(n log k) orientations.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "fuzz/fuzz_input.hpp"
#include "judge/core_run.hpp"
#include "judge/hull.hpp"
#include "sams/convex_hull.hpp"


namespace {

constexpr std::size_t kMaxPoints = 64;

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
  const sams::judge::HullProblem f =
      sams::judge::hull_problem(std::span<const Vec2>(points, n), std::span<const Vec2>(hull, static_cast<std::size_t>(std::clamp(k, 0, static_cast<std::int32_t>(n) + 1))));
  if (!f.ok()) {
    std::fprintf(stderr, "at (%a, %a)\n", f.point.x, f.point.y);
    std::fprintf(stderr, "%zu points, hull of %d:", n, k);
    for (std::int32_t i = 0; i < k && i < 2 * static_cast<std::int32_t>(n); ++i) std::fprintf(stderr, " (%a, %a)", hull[i].x, hull[i].y);
    std::fprintf(stderr, "\n");
    sams::fuzz::report_finding("hull", f.what);
  }
  return 0;
}
