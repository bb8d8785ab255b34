// SPDX-License-Identifier: MIT
// Unit tests of step 3*'s fallbacks (SC-1), on the production instantiation W = double of the
// float core (WideOf<float>). The file includes the core's sampling headers and nothing that
// instantiates them for another scalar, so that the MC/DC build (scripts/mcdc.sh) may instrument
// it like the core's own objects (tests/CMakeLists.txt): its calls then reach the instrumented
// helpers, and the decisions these tests drive count for the core, unit-level, as they are.
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <vector>
#include "sams/sampling.hpp"

namespace sams::test {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRefSlack = 1e-9;  // the bisection's reference extent is this close

// ----- the sweep's fallbacks, called directly ------------------------------------------------------
// The walk reaches these only where rounding has put the zone's features out of order, which no
// known input does since 772ac21 (the walk starts after the wrap) and 4aae658 (a zero-length edge
// takes its predecessor's normal): the scenes above cannot tell them from a wrong copy. Each is
// checked here against its contract (SC-1): an upper bound of the zone's extent along the ray,
// and the value documented for it, on a 4 x 2 rectangle seen from its centre. These call the
// templates from this file's own instantiation: they check the source the core is built from,
// not the float core's objects (which the mutation run's overlay mode mutates alone).

constexpr double kHalfWidth = 2;   // the rectangle [-2, 2] x [-1, 1]
constexpr double kHalfHeight = 1;

/// The rectangle's corners counter-clockwise from (2, -1), prepared as the sweep prepares its
/// vertices: the outward unit normal of the edge to the next corner, |P| and n . P + q.
std::vector<SamplingVertexT<double>> rectangle_vertices(double q) {
  const double xs[4] = {kHalfWidth, kHalfWidth, -kHalfWidth, -kHalfWidth};
  const double ys[4] = {-kHalfHeight, kHalfHeight, kHalfHeight, -kHalfHeight};
  // Right, top, left, bottom: the edges from each corner face these directions.
  const double nxs[4] = {1, 0, -1, 0};
  const double nys[4] = {0, 1, 0, -1};
  std::vector<SamplingVertexT<double>> v(4);
  for (std::size_t i = 0; i < 4; ++i) {
    v[i].x = xs[i];
    v[i].y = ys[i];
    v[i].nx = nxs[i];
    v[i].ny = nys[i];
    v[i].norm = std::hypot(xs[i], ys[i]);
    v[i].support = (nxs[i] != 0 ? kHalfWidth : kHalfHeight) + q;
  }
  return v;
}

/// The rectangle's support function plus q: max over the corners of P . u, + q.
double rectangle_support(double q, double ux, double uy) {
  return kHalfWidth * std::abs(ux) + kHalfHeight * std::abs(uy) + q;
}

/// Extent of A(rectangle; q) along the unit ray t u from the centre, by bisection on the
/// distance to the rectangle (independent of the sweep's features).
double rectangle_extent(double q, double ux, double uy) {
  const auto distance = [](double x, double y) {
    return std::hypot(std::max(std::abs(x) - kHalfWidth, 0.0), std::max(std::abs(y) - kHalfHeight, 0.0));
  };
  double inside = 0;
  double outside = kHalfWidth + kHalfHeight + q + 1;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (inside + outside);
    (distance(mid * ux, mid * uy) <= q ? inside : outside) = mid;
  }
  return inside;
}

using CVertices = std::span<const SamplingVertexT<double>>;

/// One direction u of the fallback tests, for one buffer radius q, with the rectangle's
/// vertices, its exact extent along u and its support bound.
struct FallbackRay {
  double q, phi, ux, uy, extent, support;
  const std::vector<SamplingVertexT<double>>& v;
};

/// Calls f(ray) for q = 0.5, 1.5, 2.5 and directions every 1/8 degree (none on an axis or a
/// diagonal: those are the exact cases).
template <class F>
void for_each_fallback_ray(F&& f) {
  for (const double q : {0.5, 1.5, 2.5}) {
    const std::vector<SamplingVertexT<double>> v = rectangle_vertices(q);
    for (int k = 0; k < 2880; ++k) {
      const double phi = -kPi + (k + 0.37) * kPi / 1440;
      const double ux = std::cos(phi), uy = std::sin(phi);
      f(FallbackRay{q, phi, ux, uy, rectangle_extent(q, ux, uy), rectangle_support(q, ux, uy), v});
    }
  }
}

// REQ: SC-1
TEST(SamplingFallback, DiskExtentIsTheFarIntersectionOrTheSupportBound) {
  int hits = 0, misses = 0;
  for_each_fallback_ray([&](const FallbackRay& r) {
    for (const SamplingVertexT<double>& p : r.v) {
      const double t = detail::disk_extent<double>(CVertices(r.v), p, r.ux, r.uy, r.q);
      // The ray passes the corner at distance |u x P|: within q it leaves the corner's disk at
      // the far root, at distance q from the corner and beyond the foot of the perpendicular; the
      // disk lies in the zone, so that is at most the zone's extent. On a miss, the support
      // bound is at least the extent.
      if (std::abs(r.ux * p.y - r.uy * p.x) < r.q) {
        ++hits;
        EXPECT_LE(t, r.extent + kRefSlack) << "q " << r.q << " phi " << r.phi;
        EXPECT_NEAR(std::hypot(t * r.ux - p.x, t * r.uy - p.y), r.q, 1e-12) << "phi " << r.phi;
        EXPECT_GE(t, p.x * r.ux + p.y * r.uy) << "phi " << r.phi;
      } else {
        ++misses;
        EXPECT_GE(t, r.extent - kRefSlack) << "q " << r.q << " phi " << r.phi;
        EXPECT_NEAR(t, r.support, 1e-12) << "q " << r.q << " phi " << r.phi;
      }
    }
  });
  EXPECT_GT(hits, 1000);
  EXPECT_GT(misses, 1000);
  // A ray tangent to the disk (q = 1 from the corner (2, 1) along +x, exact in double) touches
  // it at its foot: t = 2, not the support bound 3.
  const std::vector<SamplingVertexT<double>> v = rectangle_vertices(1);
  EXPECT_EQ(detail::disk_extent<double>(CVertices(v), v[1], 1.0, 0.0, 1.0), 2.0);
}

// REQ: SC-1
TEST(SamplingFallback, CheckedDiskExtentKeepsOnlyAnExitInsideTheNormalCone) {
  int kept = 0, replaced = 0, by_a_line = 0;
  for_each_fallback_ray([&](const FallbackRay& r) {
    for (std::size_t i = 0; i < 4; ++i) {
      const SamplingVertexT<double>& before = r.v[(i + 3) % 4];
      const SamplingVertexT<double>& p = r.v[i];
      if (!(std::abs(r.ux * p.y - r.uy * p.x) < r.q)) continue;  // the ray misses this disk
      const double t = detail::disk_extent<double>(CVertices(r.v), p, r.ux, r.uy, r.q);
      const double got = detail::checked_disk_extent<double>(CVertices(r.v), before, p, r.ux, r.uy, r.q, t);
      EXPECT_GE(got, r.extent - kRefSlack) << "q " << r.q << " phi " << r.phi << " corner " << i;
      // The corner's normal cone is the quarter turn from the normal before it to its own: an
      // exit point there is on the zone's boundary, and t is the extent.
      const double exit_angle = std::atan2(t * r.uy - p.y, t * r.ux - p.x);
      const double turn = std::remainder(exit_angle - std::atan2(before.ny, before.nx), 2 * kPi);
      if (turn > 0 && turn < kPi / 2) {
        ++kept;
        EXPECT_EQ(got, t) << "q " << r.q << " phi " << r.phi << " corner " << i;
        EXPECT_NEAR(got, r.extent, 1e-9) << "q " << r.q << " phi " << r.phi << " corner " << i;
        continue;
      }
      // Elsewhere t is inside the zone only: the bound is the least of the support bound and
      // the offset lines of the two edges at the corner that face the ray.
      ++replaced;
      double expected = r.support;
      for (const SamplingVertexT<double>* e : {&before, &p}) {
        const double facing = e->nx * r.ux + e->ny * r.uy;
        if (facing > 0) expected = std::min(expected, e->support / facing);
      }
      by_a_line += expected < r.support ? 1 : 0;
      EXPECT_NEAR(got, expected, 1e-12) << "q " << r.q << " phi " << r.phi << " corner " << i;
    }
  });
  EXPECT_GT(kept, 1000);
  EXPECT_GT(replaced, 1000);
  EXPECT_GT(by_a_line, 500);
}

// REQ: SC-1
TEST(SamplingFallback, EdgeExtentCapsAHitBeyondTheEdgeByTheSupportBound) {
  int on_edge = 0, capped = 0, away = 0;
  for_each_fallback_ray([&](const FallbackRay& r) {
    for (std::size_t i = 0; i < 4; ++i) {
      const SamplingVertexT<double>& p = r.v[i];
      const double got = detail::edge_extent<double>(CVertices(r.v), p, r.v[(i + 1) % 4], r.ux, r.uy, r.q);
      EXPECT_GE(got, r.extent - kRefSlack) << "q " << r.q << " phi " << r.phi << " edge " << i;
      const double facing = p.nx * r.ux + p.ny * r.uy;
      if (!(facing > 0)) {  // the ray runs away from the edge's line
        ++away;
        EXPECT_NEAR(got, r.support, 1e-12) << "q " << r.q << " phi " << r.phi << " edge " << i;
        continue;
      }
      // The offset edge reaches |P| + q = sqrt(5) + q from the centre at most: a farther line
      // hit is off the edge, and the support bound is the tighter bound there.
      const double line = p.support / facing;
      if (line > std::sqrt(5.0) + r.q) {
        ++capped;
        EXPECT_NEAR(got, std::min(line, r.support), 1e-12) << "q " << r.q << " phi " << r.phi << " edge " << i;
        EXPECT_LT(got, line) << "q " << r.q << " phi " << r.phi << " edge " << i;
      } else {
        ++on_edge;
        EXPECT_NEAR(got, line, 1e-12) << "q " << r.q << " phi " << r.phi << " edge " << i;
      }
    }
  });
  EXPECT_GT(on_edge, 1000);
  EXPECT_GT(capped, 1000);
  EXPECT_GT(away, 1000);
}

}  // namespace
}  // namespace sams::test
