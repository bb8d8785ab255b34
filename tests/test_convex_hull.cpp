// SPDX-License-Identifier: MIT
// sams::convex_hull: counter-clockwise vertices from the lexicographically smallest, duplicates and
// collinear points dropped, caller buffers never overrun.
#include <gtest/gtest.h>

#include <boost/multiprecision/cpp_int.hpp>

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "reference/oracle_geometry.hpp"
#include "sams/convex_hull.hpp"
#include "test_util.hpp"

namespace sams::test {
namespace {

constexpr Vec2 kSentinel{-12345.0f, 6789.0f};

bool is_sentinel(const Vec2& p) { return p.x == kSentinel.x && p.y == kSentinel.y; }

struct HullRun {
  Status status;
  std::vector<Vec2> hull;  // the vertices written, hull_count of them
};

/// Runs convex_hull with exactly the documented buffer sizes inside vectors that are larger by
/// `guard` sentinel elements, and checks the sentinels past each span survive.
HullRun run_hull(const std::vector<Vec2>& points, std::size_t guard = 8) {
  const std::size_t n = points.size();
  std::vector<Vec2> scratch(n + guard, kSentinel);
  std::vector<Vec2> hull(static_cast<std::size_t>(hull_capacity(static_cast<std::int32_t>(n))) + guard, kSentinel);
  std::int32_t count = -1;
  const Status st = convex_hull<float>(points, std::span<Vec2>(scratch.data(), n),
                                       std::span<Vec2>(hull.data(), hull.size() - guard), &count);
  for (std::size_t i = n; i < scratch.size(); ++i) EXPECT_TRUE(is_sentinel(scratch[i])) << "scratch[" << i << "]";
  for (std::size_t i = hull.size() - guard; i < hull.size(); ++i) EXPECT_TRUE(is_sentinel(hull[i])) << "hull[" << i << "]";
  HullRun r{st, {}};
  if (st == Status::safe) {
    EXPECT_GE(count, 1);
    r.hull.assign(hull.begin(), hull.begin() + count);
  } else {
    EXPECT_EQ(count, 0);
  }
  return r;
}

void expect_vertices(const std::vector<Vec2>& got, const std::vector<Vec2>& expected) {
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].x, expected[i].x) << "vertex " << i;
    EXPECT_EQ(got[i].y, expected[i].y) << "vertex " << i;
  }
}

// REQ: SZ-2
TEST(ConvexHull, SquareWithInteriorCollinearAndDuplicatePoints) {
  // Square [0, 2]^2 plus interior points, edge midpoints (collinear with hull edges), and repeats
  // of corners. Hull: the four corners, counter-clockwise from the lexicographically smallest
  // (0, 0): (0,0) -> (2,0) -> (2,2) -> (0,2). Hull vertices are input points: compared exactly.
  const std::vector<Vec2> points{{1, 1}, {2, 2}, {1, 0}, {0.5f, 1.5f}, {0, 2}, {2, 1}, {2, 0},
                                 {2, 2}, {0, 1}, {1, 2}, {0, 0}, {0, 0}, {1.5f, 0.25f}, {2, 2}};
  const HullRun r = run_hull(points);
  ASSERT_EQ(r.status, Status::safe);
  expect_vertices(r.hull, {{0, 0}, {2, 0}, {2, 2}, {0, 2}});
}

// REQ: SZ-2
TEST(ConvexHull, AllIdenticalPointsGiveOneVertex) {
  const std::vector<Vec2> points(7, Vec2{3.0f, -1.0f});
  const HullRun r = run_hull(points);
  ASSERT_EQ(r.status, Status::safe);
  expect_vertices(r.hull, {{3.0f, -1.0f}});
}

// REQ: SZ-2
TEST(ConvexHull, SinglePoint) {
  const HullRun r = run_hull({{0.25f, 0.5f}});
  ASSERT_EQ(r.status, Status::safe);
  expect_vertices(r.hull, {{0.25f, 0.5f}});
}

// REQ: SZ-2
TEST(ConvexHull, TwoDistinctPointsGiveTwoVertices) {
  // {(1,1), (-1,2)} with a repeat: a segment; lexicographically smallest first.
  const HullRun r = run_hull({{1, 1}, {-1, 2}, {1, 1}});
  ASSERT_EQ(r.status, Status::safe);
  expect_vertices(r.hull, {{-1, 2}, {1, 1}});
}

// REQ: SZ-2
TEST(ConvexHull, CollinearPointsGiveTheirEndPoints) {
  // Points on the line y = x (exact in float): the hull is the segment (0,0)-(3,3).
  const HullRun r = run_hull({{2, 2}, {0, 0}, {3, 3}, {1, 1}, {0.5f, 0.5f}});
  ASSERT_EQ(r.status, Status::safe);
  expect_vertices(r.hull, {{0, 0}, {3, 3}});
  // A vertical line: same x, ordered by y.
  const HullRun v = run_hull({{1, 5}, {1, -2}, {1, 0}});
  ASSERT_EQ(v.status, Status::safe);
  expect_vertices(v.hull, {{1, -2}, {1, 5}});
}

// REQ: SZ-2
TEST(ConvexHull, PointOnADiagonalEdgeIsDropped) {
  // Triangle (0,0), (4,0), (4,4); (2,2) lies exactly on the edge (4,4)-(0,0); (3,1) inside.
  const HullRun r = run_hull({{2, 2}, {4, 4}, {3, 1}, {0, 0}, {4, 0}});
  ASSERT_EQ(r.status, Status::safe);
  expect_vertices(r.hull, {{0, 0}, {4, 0}, {4, 4}});
}

// REQ: SZ-2
TEST(ConvexHull, CounterClockwiseAndContainsEveryPoint) {
  // 100 points on a circle of radius 1 (all hull vertices: the sagitta between neighbours,
  // 1 - cos(pi/100) = 5e-4, is far above float rounding) plus 50 interior points.
  std::vector<Vec2> points;
  for (int i = 0; i < 100; ++i) {
    const double a = 2 * kPi * (i * 37 % 100) / 100.0;  // shuffled order
    points.push_back({static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a))});
  }
  for (int i = 0; i < 50; ++i) {
    const double a = 0.7 * i;
    const double r = 0.9 * (i % 7) / 7.0;
    points.push_back({static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a))});
  }
  const HullRun r = run_hull(points);
  ASSERT_EQ(r.status, Status::safe);
  ASSERT_EQ(r.hull.size(), 100u);
  // Starts at the lexicographically smallest point: (-1, 0) (a = pi, cos exactly -1 in float).
  for (const Vec2& p : points) {
    EXPECT_FALSE(p.x < r.hull[0].x || (p.x == r.hull[0].x && p.y < r.hull[0].y));
  }
  // Strictly left turns at every vertex (counter-clockwise, no collinear vertex).
  const std::size_t n = r.hull.size();
  for (std::size_t i = 0; i < n; ++i) {
    const P2 a = to_p2(r.hull[i]);
    const P2 b = to_p2(r.hull[(i + 1) % n]);
    const P2 c = to_p2(r.hull[(i + 2) % n]);
    EXPECT_GT((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x), 0.0) << "turn at " << i;
  }
  // Every input point inside or on the hull.
  std::vector<P2> poly;
  for (const Vec2& p : r.hull) poly.push_back(to_p2(p));
  for (const Vec2& p : points) EXPECT_LE(distance_to_convex(poly, to_p2(p)), 0.0);
}

/// The exact sign of orient(a, b, c) for float points: each coordinate times 2^172 is an integer.
int exact_orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  using boost::multiprecision::cpp_int;
  const auto big = [](float v) {
    int e = 0;
    const double m = std::frexp(static_cast<double>(v), &e);  // v = m 2^e, |m| in [0.5, 1)
    cpp_int i(static_cast<std::int64_t>(std::ldexp(m, 24)));   // exact: 24 significant bits
    return cpp_int(i << (e - 24 + 172));                         // e >= -148 (2^-149 = 0.5 2^-148)
  };
  const cpp_int det = (big(a.x) - big(c.x)) * (big(b.y) - big(c.y)) - (big(a.y) - big(c.y)) * (big(b.x) - big(c.x));
  return det > 0 ? 1 : (det < 0 ? -1 : 0);
}

/// orient2d's double determinant as orientation_sign's filter computes it: (left - right, left, right).
struct DoubleDet {
  double det, left, right;
};
DoubleDet double_det(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double left = (static_cast<double>(a.x) - c.x) * (static_cast<double>(b.y) - c.y);
  const double right = (static_cast<double>(a.y) - c.y) * (static_cast<double>(b.x) - c.x);
  return {left - right, left, right};
}

// REQ: SZ-2
TEST(ConvexHull, TriplesThatDoubleOrientsWronglyAreOrientedExactly) {
  // orientation_sign's orient2d filter trusts the double determinant when |det| exceeds
  // (3 + 16 eps) eps (|left| + |right|), eps = 2^-53, and otherwise sums exact products. For float
  // points whose coordinate differences round in double (magnitudes 2^25 to 2^45 apart) the
  // bound is needed almost in full: c = mu a (mu ~ 2^-35) beside the line through a and
  // b = lambda a has a determinant of about 2^-64 |a|^2, below double's rounding, and the double
  // sign comes out wrong on about one triple in eight with |det| up to about 2 eps (|left| +
  // |right|). A filter with a smaller bound would return those signs, and the hull of the three
  // points would come out clockwise. The hull must be the exact counter-clockwise triangle.
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<float> coordinate(-2.0f, 2.0f);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::uniform_int_distribution<int> exponent(-45, -25);
  const float lambdas[] = {2.0f, -1.0f, 0.5f, 3.0f, -2.0f, 4.0f, -0.5f, 1.5f};
  int wrong_in_double = 0;
  double largest_ratio = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec2 a{coordinate(rng), coordinate(rng)};
    const float lambda = lambdas[i % 8];
    const Vec2 b{a.x * lambda, a.y * lambda};
    const float mu = std::ldexp(unit(rng), exponent(rng));
    const Vec2 c{a.x * mu, a.y * mu};
    const int exact = exact_orientation(a, b, c);
    if (exact == 0) continue;
    const DoubleDet d = double_det(a, b, c);
    if ((d.det > 0 ? 1 : (d.det < 0 ? -1 : 0)) != exact) {
      ++wrong_in_double;
      largest_ratio = std::max(largest_ratio, std::abs(d.det) / (0x1p-53 * (std::abs(d.left) + std::abs(d.right))));
    }
    const HullRun r = run_hull({a, b, c});
    ASSERT_EQ(r.status, Status::safe);
    ASSERT_EQ(r.hull.size(), 3U) << "three points that are not collinear, case " << i;
    EXPECT_EQ(exact_orientation(r.hull[0], r.hull[1], r.hull[2]), 1) << "clockwise hull, case " << i;
  }
  // The premise: the family reaches far into the filter's band.
  EXPECT_GT(wrong_in_double, 1000);
  EXPECT_GT(largest_ratio, 1.5);
}

// REQ: SZ-2
TEST(ConvexHull, FloatFilterReturnsOnlyExactSigns) {
  // orientation_sign_exact decides in float first (detail::float_filter_sign: |det| above
  // 4 eps (|left| + |right|), eps = 2^-24, and |left| + |right| >= 2^-100). Nearly collinear
  // triples c = a + t (b - a) nudged by an ulp, at scales from the subnormal range to 2^100, put
  // the float determinant deep into its rounding, and every third triple is a general one: every
  // sign the filter returns must be the exact one (cpp_int), and orientation_sign_exact's result
  // too. The premise: float's own sign is wrong on many of them, with |det| above eps (|left| +
  // |right|), so a filter with a bound below that would return wrong signs.
  std::mt19937 rng(20261218);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::uniform_int_distribution<int> exponent(-160, 100);
  int decided = 0;
  int wrong_in_float = 0;
  double largest_ratio = 0;
  for (int i = 0; i < 40000; ++i) {
    const float s = std::ldexp(1.0f, exponent(rng));
    const Vec2 a{unit(rng) * s, unit(rng) * s};
    const Vec2 b{unit(rng) * s, unit(rng) * s};
    const float t = unit(rng) * 2.0f;
    Vec2 c{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
    if (i % 3 == 2) c = Vec2{unit(rng) * s, unit(rng) * s};
    if (i % 2 == 0) c.x = std::nextafter(c.x, i % 4 == 0 ? INFINITY : -INFINITY);
    if (!std::isfinite(c.x) || !std::isfinite(c.y)) continue;
    const int exact = exact_orientation(a, b, c);
    const float left = (a.x - c.x) * (b.y - c.y);
    const float right = (a.y - c.y) * (b.x - c.x);
    const int filtered = detail::float_filter_sign(left, right);
    if (filtered != 0) {
      ++decided;
      ASSERT_EQ(filtered, exact) << "case " << i << ": " << a.x << " " << a.y << " " << b.x << " " << b.y << " "
                                 << c.x << " " << c.y;
    }
    const float det = left - right;
    const double sum = std::abs(static_cast<double>(left)) + std::abs(static_cast<double>(right));
    if (exact != 0 && (det > 0 ? 1 : (det < 0 ? -1 : 0)) != exact && sum >= 0x1p-100) {
      ++wrong_in_float;
      largest_ratio = std::max(largest_ratio, std::abs(static_cast<double>(det)) / (0x1p-24 * sum));
    }
    EXPECT_EQ(detail::orientation_sign_exact(a, b, c), exact) << "case " << i;
  }
  EXPECT_GT(decided, 5000);
  EXPECT_GT(wrong_in_float, 1000);
  EXPECT_GT(largest_ratio, 1.0);
}

// REQ: SZ-2
TEST(ConvexHull, NearlyCollinearTripleWhoseOnlyExactPartIsTheSmallestProduct) {
  // (e, 1), (0.5, e), (1, -1) bends left by exactly e^2 (the exact determinant is
  // (0.5 - e)(-2) - (e - 1)(1 - e) = e^2), while double's left - right is (e^2 - 1) - (-1) = 0 for
  // e <= 2^-27: only the exact expansion sees the turn. Its six products are e^2, e, -e, -0.5, 1
  // and -0.5; all but e^2 cancel exactly, so the expansion's one nonzero component is its lowest,
  // expansion[0], and a sign scan that stopped above it would call the triple collinear and
  // drop (0.5, e). Mirrored in y the middle point bends the upper chain instead. The hull of three
  // non-collinear points is all three, counter-clockwise from the lexicographically smallest,
  // checked against exact_orientation (cpp_int). Serves the exact hull conv(W) of SZ-2 and SC-1.
  for (const float e : {0x1p-30f, 0x1.8p-100f, 0x1p-126f, 0x1p-149f}) {
    for (const float flip : {1.0f, -1.0f}) {
      const Vec2 p0{e, flip};
      const Vec2 p1{0.5f, flip * e};
      const Vec2 p2{1.0f, -flip};
      ASSERT_EQ(double_det(p0, p1, p2).det, 0.0) << "the premise: double calls it collinear, e = " << e;
      const int turn = exact_orientation(p0, p1, p2);
      ASSERT_EQ(turn, flip > 0 ? 1 : -1) << "e = " << e;
      for (const std::vector<Vec2>& points : {std::vector<Vec2>{p0, p1, p2}, std::vector<Vec2>{p2, p1, p0}}) {
        const HullRun r = run_hull(points);
        ASSERT_EQ(r.status, Status::safe);
        ASSERT_EQ(r.hull.size(), 3U) << "e = " << e << " flip " << flip;
        EXPECT_EQ(exact_orientation(r.hull[0], r.hull[1], r.hull[2]), 1) << "e = " << e << " flip " << flip;
        expect_vertices(r.hull, turn > 0 ? std::vector<Vec2>{p0, p1, p2} : std::vector<Vec2>{p0, p2, p1});
      }
    }
  }
}

// REQ: IN-1
TEST(ConvexHull, ScannerCheckUsesTheExactSignJustOutsideAFootprintEdge) {
  // validate_vehicle decides "scanner inside conv(shape) or on its boundary" (SPEC §3, IN-1)
  // with the hull's orientation predicate: a scanner strictly right of a counter-clockwise edge
  // is outside and must get scanner_outside_shape, never "safe", however little it is outside.
  // The scanner S = (0.5, e) and the edge (e, 1) -> (1, -1) of the triangle with (2, 2): the
  // exact orientation is -e^2 (see the test above; checked with exact_orientation), where double
  // computes 0, so only the exact expansion says "outside"; a predicate that returned 0 for a
  // negative expansion would let S pass as on the edge. The same edge of the two-point footprint
  // (segment case: orientation must be exactly 0) and of the triangle with (-1, -1), which has S
  // inside by e^2 and must be accepted, complete the picture.
  for (const float e : {0x1p-30f, 0x1.8p-100f, 0x1p-149f}) {
    const Vec2 a{e, 1.0f};
    const Vec2 b{1.0f, -1.0f};
    const Vec2 scanner{0.5f, e};
    ASSERT_EQ(exact_orientation(a, b, scanner), -1) << "e = " << e;
    VehicleSpec spec = square_vehicle(0.3f);
    spec.has_scanner = true;
    spec.scanner = ScannerConfig{scanner.x, scanner.y, 0.0f, -1.0f, 1.0f, 16, 0.001f};
    spec.shape = {a, b, {2.0f, 2.0f}};
    ASSERT_EQ(exact_orientation(a, b, {2.0f, 2.0f}), 1);
    EXPECT_EQ(validate_vehicle(spec.config()), Status::scanner_outside_shape) << "triangle, e = " << e;
    spec.shape = {a, b};
    EXPECT_EQ(validate_vehicle(spec.config()), Status::scanner_outside_shape) << "segment, e = " << e;
    spec.shape = {a, b, {-1.0f, -1.0f}};
    ASSERT_EQ(exact_orientation(b, a, {-1.0f, -1.0f}), 1);
    EXPECT_EQ(validate_vehicle(spec.config()), Status::safe) << "inside by e^2, e = " << e;
  }
}

// REQ: IN-1
TEST(ConvexHull, EmptyInputIsShapeEmpty) {
  std::vector<Vec2> scratch(4, kSentinel);
  std::vector<Vec2> hull(8, kSentinel);
  std::int32_t count = -1;
  EXPECT_EQ(convex_hull<float>(std::span<const Vec2>(), scratch, hull, &count), Status::shape_empty);
  EXPECT_EQ(count, 0);
  for (const Vec2& p : scratch) EXPECT_TRUE(is_sentinel(p));
  for (const Vec2& p : hull) EXPECT_TRUE(is_sentinel(p));
}

// REQ: IN-1
TEST(ConvexHull, CapacityExceededWritesNothing) {
  // Documented sizes: scratch >= n, hull >= hull_capacity(n) = 2n. One element short of either
  // -> capacity_exceeded, hull_count 0 and every element of both vectors (inside and past the
  // span) still the sentinel.
  const std::vector<Vec2> points{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5f, 0.5f}};
  const std::size_t n = points.size();
  for (int which = 0; which < 2; ++which) {
    const std::size_t scratch_size = which == 0 ? n - 1 : n;
    const std::size_t hull_size = which == 1 ? 2 * n - 1 : 2 * n;
    std::vector<Vec2> scratch(scratch_size + 4, kSentinel);
    std::vector<Vec2> hull(hull_size + 4, kSentinel);
    std::int32_t count = -1;
    EXPECT_EQ(convex_hull<float>(points, std::span<Vec2>(scratch.data(), scratch_size),
                                 std::span<Vec2>(hull.data(), hull_size), &count),
              Status::capacity_exceeded)
        << (which == 0 ? "scratch" : "hull");
    EXPECT_EQ(count, 0);
    for (const Vec2& p : scratch) EXPECT_TRUE(is_sentinel(p));
    for (const Vec2& p : hull) EXPECT_TRUE(is_sentinel(p));
  }
}

// REQ: IN-1 OVF-1
TEST(ConvexHull, ExactCapacityNeverWritesPastTheEnd) {
  // The worst case for the chain's temporary use of the hull buffer: all points on a circle
  // (every point is pushed once per chain). run_hull checks the guard sentinels.
  for (int n : {3, 4, 17, 64}) {
    std::vector<Vec2> points;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * kPi * i / n;
      points.push_back({static_cast<float>(10 * std::cos(a)), static_cast<float>(10 * std::sin(a))});
    }
    const HullRun r = run_hull(points, 16);
    ASSERT_EQ(r.status, Status::safe);
    EXPECT_EQ(r.hull.size(), static_cast<std::size_t>(n));
  }
}

// ----- randomised comparison with an exact reference ---------------------------------------------

/// Exact reference for integer points (|coordinate| <= 2^22, so the cross products fit int64 and
/// the points are exact in float): Andrew's monotone chain with the integer orientation, strict
/// left turns only, counter-clockwise from the lexicographically smallest point.
std::vector<std::array<std::int64_t, 2>> exact_hull(std::vector<std::array<std::int64_t, 2>> p) {
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() <= 1) return p;
  // The oracle's monotone chain (reference/oracle_geometry.hpp) with the integer sign, exact here.
  const auto sign = [](const auto& o, const auto& a, const auto& b) {
    const std::int64_t cross = (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    return cross > 0 ? 1 : cross < 0 ? -1 : 0;
  };
  return sams::oracle::monotone_chain(p, sign);
}

// REQ: SZ-2 NUM-1
TEST(ConvexHull, MatchesAnExactReferenceOnRandomIntegerPoints) {
  // Point sets of many shapes: small grids (duplicates and collinear points everywhere), large
  // coordinates, points on a few lines, and monotone runs in both directions (a zone's arcs, which
  // the sort may treat specially), each optionally scaled by a power of two (exact in float).
  Rng rng{12345};
  int cases = 0;
  for (int round = 0; round < 600; ++round) {
    const int kind = round % 6;
    const int n = static_cast<int>(rng.in(1, round % 50 == 0 ? 1500 : 70));
    std::vector<std::array<std::int64_t, 2>> pts;
    for (int i = 0; i < n; ++i) {
      std::int64_t x = 0;
      std::int64_t y = 0;
      switch (kind) {
        case 0: x = rng.in(-3, 3); y = rng.in(-3, 3); break;                          // tiny grid
        case 1: x = rng.in(-(1 << 22), 1 << 22); y = rng.in(-(1 << 22), 1 << 22); break;  // large
        case 2: {  // on one of three lines through the origin
          const std::int64_t t = rng.in(-50, 50);
          const int line = static_cast<int>(rng.in(0, 2));
          x = line == 0 ? t : (line == 1 ? 0 : t);
          y = line == 0 ? 2 * t : (line == 1 ? t : -t);
          break;
        }
        case 3: x = i; y = (i * 7919) % 13; break;                                      // ascending x
        case 4: x = n - i; y = (i * 31) % 5 - (i % 2); break;                           // descending x
        default: {  // arcs: runs of 9 points ascending or descending, repeating values
          const int run = i / 9;
          const int j = i % 9;
          x = (run % 2 == 0 ? j : 8 - j) + run;
          y = (j * j) % 11 + ((run * 3) % 7);
          break;
        }
      }
      pts.push_back({x, y});
    }
    const int shift = static_cast<int>(rng.in(-30, 0)) * (round % 3 == 0 ? 1 : 0);
    std::vector<Vec2> points;
    for (const auto& p : pts) {
      points.push_back({std::ldexp(static_cast<float>(p[0]), shift), std::ldexp(static_cast<float>(p[1]), shift)});
    }
    const auto expected = exact_hull(pts);
    const HullRun r = run_hull(points, 4);
    ASSERT_EQ(r.status, Status::safe) << "round " << round;
    ASSERT_EQ(r.hull.size(), expected.size()) << "round " << round << " kind " << kind << " n " << n;
    for (std::size_t i = 0; i < expected.size(); ++i) {
      EXPECT_EQ(r.hull[i].x, std::ldexp(static_cast<float>(expected[i][0]), shift)) << "round " << round << " v " << i;
      EXPECT_EQ(r.hull[i].y, std::ldexp(static_cast<float>(expected[i][1]), shift)) << "round " << round << " v " << i;
    }
    ++cases;
  }
  EXPECT_EQ(cases, 600);
}

/// n Vec2 in their own mapping, with an inaccessible page right after the last element (or right
/// before the first), so that reading or writing one element outside the span faults: the
/// sentinels of run_hull catch stray writes only, this catches stray reads (OVF-1).
class GuardedPoints {
 public:
  GuardedPoints(const std::vector<Vec2>& values, bool guard_front) : n_(values.size()) {
    const auto page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
    const std::size_t bytes = (n_ * sizeof(Vec2) + page - 1) / page * page;
    size_ = bytes + page;
    void* base = mmap(nullptr, size_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    EXPECT_NE(base, MAP_FAILED);
    base_ = static_cast<unsigned char*>(base);
    EXPECT_EQ(mprotect(guard_front ? base_ : base_ + bytes, page, PROT_NONE), 0);
    data_ = guard_front ? reinterpret_cast<Vec2*>(base_ + page) : reinterpret_cast<Vec2*>(base_ + bytes) - n_;
    std::copy(values.begin(), values.end(), data_);
  }
  GuardedPoints(const GuardedPoints&) = delete;
  GuardedPoints& operator=(const GuardedPoints&) = delete;
  ~GuardedPoints() { munmap(base_, size_); }
  [[nodiscard]] std::span<Vec2> span() const { return {data_, n_}; }

 private:
  std::size_t n_;
  std::size_t size_ = 0;
  unsigned char* base_ = nullptr;
  Vec2* data_ = nullptr;
};

// REQ: OVF-1
TEST(ConvexHull, ReadsNothingOutsideItsBuffers) {
  // Input, scratch (n) and hull (hull_capacity(n)) each exactly as large as documented and
  // each against an inaccessible page, once behind its end and once before its start: an access
  // outside them (OVF-1: no out-of-bounds access) ends the test with a fault. The point sets are
  // ones the prefilter passes through whole (every point a hull vertex, or fewer than three octagon
  // corners), so the sort and the chain work on all n points, up to the buffers' last elements:
  // the three orders of a triangle whose sort starts a run at the last element, shuffles of the
  // twelve integer points on the circle of radius 5, and points on one line. Results against
  // exact_hull (integers).
  std::vector<std::vector<std::array<std::int64_t, 2>>> sets{
      {{0, 0}, {2, 0}, {1, 1}}, {{2, 0}, {0, 0}, {1, 1}}, {{1, 1}, {2, 0}, {0, 0}}, {{0, 0}, {3, 3}, {1, 1}, {2, 2}}};
  const std::vector<std::array<std::int64_t, 2>> circle{{5, 0}, {4, 3}, {3, 4}, {0, 5}, {-3, 4}, {-4, 3},
                                                       {-5, 0}, {-4, -3}, {-3, -4}, {0, -5}, {3, -4}, {4, -3}};
  Rng rng{4242};
  for (int shuffle = 0; shuffle < 40; ++shuffle) {
    std::vector<std::array<std::int64_t, 2>> p = circle;
    for (std::size_t i = p.size() - 1; i > 0; --i) std::swap(p[i], p[static_cast<std::size_t>(rng.in(0, static_cast<std::int64_t>(i)))]);
    sets.push_back(p);
  }
  for (const auto& set : sets) {
    std::vector<Vec2> points;
    for (const auto& q : set) points.push_back({static_cast<float>(q[0]), static_cast<float>(q[1])});
    const auto expected = exact_hull(set);
    const std::size_t n = points.size();
    for (const bool front : {false, true}) {
      const GuardedPoints input(points, front);
      const GuardedPoints scratch(std::vector<Vec2>(n, kSentinel), front);
      const GuardedPoints hull(std::vector<Vec2>(static_cast<std::size_t>(hull_capacity(static_cast<std::int32_t>(n))), kSentinel), front);
      std::int32_t count = -1;
      ASSERT_EQ(convex_hull<float>(input.span(), scratch.span(), hull.span(), &count), Status::safe);
      ASSERT_EQ(static_cast<std::size_t>(count), expected.size());
      for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(hull.span()[i].x, static_cast<float>(expected[i][0])) << "vertex " << i;
        EXPECT_EQ(hull.span()[i].y, static_cast<float>(expected[i][1])) << "vertex " << i;
      }
      std::int32_t kept = -1;
      ASSERT_EQ(hull_prefilter<float>(input.span(), scratch.span(), &kept), Status::safe);
      EXPECT_EQ(static_cast<std::size_t>(kept), n) << "the prefilter passes these sets through whole";
    }
  }
}

// ----- the Akl-Toussaint prefilter: removes what it may, keeps what it must ------------------------

/// The contract of hull_prefilter, from its documentation alone: the octagon's corners, then the
/// points not strictly left of each of its edges, in input order.
std::vector<Vec2> expected_prefilter(const std::vector<Vec2>& p) {
  // In counter-clockwise order; a maximum is the minimum of the negated key (negation is exact).
  const auto key = [](const Vec2& v, int corner) -> float {
    switch (corner) {
      case 0: return v.x;             // min x
      case 1: return v.x + v.y;       // min x+y
      case 2: return v.y;             // min y
      case 3: return -(v.x - v.y);    // max x-y
      case 4: return -v.x;            // max x
      case 5: return -(v.x + v.y);    // max x+y
      case 6: return -v.y;            // max y
      default: return v.x - v.y;      // min x-y
    }
  };
  std::vector<Vec2> corners;
  for (int corner = 0; corner < 8; ++corner) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < p.size(); ++i) {
      if (key(p[i], corner) < key(p[best], corner)) best = i;
    }
    const Vec2& e = p[best];
    if (corners.empty() || !(e.x == corners.back().x && e.y == corners.back().y)) corners.push_back(e);
  }
  while (corners.size() > 1 && corners.back().x == corners.front().x && corners.back().y == corners.front().y) {
    corners.pop_back();
  }
  if (corners.size() < 3) return p;
  std::vector<Vec2> kept;
  for (const Vec2& v : p) {
    bool inside = true;
    for (std::size_t i = 0; i < corners.size(); ++i) {
      inside = inside && exact_orientation(corners[i], corners[(i + 1) % corners.size()], v) > 0;
    }
    if (!inside) kept.push_back(v);
  }
  return kept;
}

/// hull_prefilter on `points` as given and scaled by 2^64 (exact for these sets), which puts
/// them past the 2^60 up to which float points take the float path (octagon_filter_in_float on a
/// host with float vectors); beyond it they take the Wide path, the one of a target with a double
/// FPU. Each result is checked against expected_prefilter, with nothing written past `kept`
/// points; returns the expectation for the unscaled points.
std::vector<Vec2> check_prefilter_on_both_paths(const std::vector<Vec2>& points, const std::string& where) {
  std::vector<Vec2> unscaled;
  for (const int scale : {0, 64}) {
    std::vector<Vec2> p = points;
    for (std::size_t i = 0; i < p.size(); ++i) {
      p[i] = {std::ldexp(points[i].x, scale), std::ldexp(points[i].y, scale)};
      EXPECT_TRUE(std::ldexp(p[i].x, -scale) == points[i].x && std::ldexp(p[i].y, -scale) == points[i].y)
          << where << ": point " << i << " does not scale exactly";
    }
    std::vector<Vec2> out(p.size() + 4, kSentinel);
    std::int32_t kept = -1;
    EXPECT_EQ(hull_prefilter<float>(p, std::span<Vec2>(out.data(), p.size()), &kept), Status::safe) << where;
    for (std::size_t i = p.size(); i < out.size(); ++i) EXPECT_TRUE(is_sentinel(out[i])) << where << " out[" << i << "]";
    const std::vector<Vec2> expected = expected_prefilter(p);
    EXPECT_EQ(static_cast<std::size_t>(kept), expected.size()) << where << " scaled by 2^" << scale;
    for (std::size_t i = 0; i < expected.size() && i < static_cast<std::size_t>(kept); ++i) {
      EXPECT_TRUE(out[i].x == expected[i].x && out[i].y == expected[i].y) << where << " scaled by 2^" << scale << " point " << i;
    }
    if (scale == 0) unscaled = expected;
  }
  return unscaled;
}

// REQ: SZ-2
TEST(HullPrefilter, KeepsExactlyThePointsNotStrictlyInsideTheOctagon) {
  // Clouds in a disk, a square, a diamond and a triangle (integer points up to 2^20, so many
  // lie exactly on an octagon edge), then a diagonal edge through the origin, once the octagon's
  // last edge and once its first, with points on it and a 2^-40 step inside it: there the float
  // test is too coarse and the exact one decides.
  Rng rng{777};
  int near_edge_inside = 0;
  int on_edge = 0;
  for (int round = 0; round < 400; ++round) {
    const int kind = round % 6;
    const int n = static_cast<int>(rng.in(3, round % 40 == 0 ? 2000 : 120));
    const std::int64_t r = std::int64_t{1} << rng.in(2, 20);
    std::vector<Vec2> points;
    const bool diagonal = kind >= 4;  // the diagonal from (-r, -r) to (r, r) is an edge
    if (diagonal) {  // the last edge of the octagon below it (kind 4), the first above it (5)
      points.push_back({static_cast<float>(-r), static_cast<float>(-r)});
      points.push_back({static_cast<float>(r), static_cast<float>(r)});
      points.push_back({static_cast<float>(kind == 4 ? r : -r), static_cast<float>(kind == 4 ? -r : r)});
    }
    while (static_cast<int>(points.size()) < n) {
      const std::int64_t x = rng.in(-r, r);
      const std::int64_t y = rng.in(-r, r);
      const bool in_shape = kind == 0 ? x * x + y * y <= r * r
                          : kind == 1 ? true
                          : kind == 2 ? std::abs(x) + std::abs(y) <= r
                          : kind == 3 ? y >= -r / 2 && 2 * std::abs(x) <= r - y
                          : kind == 4 ? y <= x
                                      : y >= x;
      if (in_shape) points.push_back({static_cast<float>(x), static_cast<float>(y)});
      if (diagonal && rng.in(0, 3) == 0) {
        const float t = std::ldexp(static_cast<float>(rng.in(-(1 << 16), 1 << 16)), -40);  // t + step is exact
        const float step = std::ldexp(1.0f, -static_cast<int>(rng.in(0, 1)) - 40) * static_cast<float>(rng.in(0, 2));
        // On the diagonal, or a step inside it.
        const Vec2 v = kind == 4 ? Vec2{t + step, t} : Vec2{t, t + step};
        points.push_back(v);
      }
    }
    check_prefilter_on_both_paths(points, "round " + std::to_string(round) + " kind " + std::to_string(kind));
    if (HasFailure()) return;
    if (diagonal) {
      for (const Vec2& v : points) {
        if (std::fabs(v.x) <= 2.0f && v.x != v.y && std::fabs(v.x - v.y) < 0x1p-30f) ++near_edge_inside;
        if (std::fabs(v.x) <= 2.0f && v.x == v.y) ++on_edge;
      }
    }
  }
  // The exact decision was exercised both ways.
  EXPECT_GT(near_edge_inside, 500);
  EXPECT_GT(on_edge, 200);
}

// REQ: SZ-2
TEST(HullPrefilter, NeedleWithATiedDiagonalKeepsThePointsBesideItsTopEdge) {
  // The fast box inside the octagon reaches right to the nearest of the right-facing corners
  // (max x, max x+y, max x-y), not to another corner. A needle 2^20 m tall and 2^-3 m wide:
  // L = (0, 0), R = (2^-3, 0) (max x, max x-y), P5 = (2^-5, 2^20 - 2^-4) and P6 = (2^-4, 2^20)
  // (max y), whose float sums x + y both round to 2^20 (ties to even), so P5, first in input
  // order, is the max-(x+y) corner although it lies left of P6; T = (0, 2^20) (min x-y). The
  // points (x, y) with 2^-5 < x < 2^-4 just right of the edge R -> P5 are outside the octagon
  // and must be kept; a box bounded by P6 instead of P5 (x < 2^-4) would drop them unchecked.
  // Such a point is never a hull vertex (a box from any of those corners lies inside the
  // hull's chords between them), so convex_hull's output cannot show the slip: only the
  // prefilter's documented output, against expected_prefilter (exact signs). Checked
  // in all eight symmetries of the square (negation is exact and rounding symmetric), which
  // move the tie to each side of the box. The prefilter serves the exact hull conv(W) that
  // A(W; q) of SZ-2 and SC-1 is built on.
  const float top = 0x1p20f;
  ASSERT_EQ(0x1p-5f + (top - 0x1p-4f), top);  // the tie: both sums round to 2^20
  ASSERT_EQ(0x1p-4f + top, top);
  std::vector<Vec2> needle{{0.0f, 0.0f}, {0x1p-3f, 0.0f}, {0x1p-5f, top - 0x1p-4f}, {0x1p-4f, top}, {0.0f, top}};
  // Beside the edge R -> P5 (where it passes x = 0.0412 .. 0.0325), left of P6.
  const std::vector<Vec2> beside{{0.046875f, 937500.0f}, {0.0546875f, 1000000.0f}, {0.0390625f, 1040000.0f}};
  needle.insert(needle.end(), beside.begin(), beside.end());
  int kept_beside = 0;
  for (int symmetry = 0; symmetry < 8; ++symmetry) {
    std::vector<Vec2> points = needle;
    for (Vec2& v : points) {
      if (symmetry & 1) v.x = -v.x;
      if (symmetry & 2) v.y = -v.y;
      if (symmetry & 4) std::swap(v.x, v.y);
    }
    const std::vector<Vec2> expected = check_prefilter_on_both_paths(points, "symmetry " + std::to_string(symmetry));
    for (std::size_t i = needle.size() - beside.size(); i < points.size(); ++i) {
      for (const Vec2& e : expected) kept_beside += (e.x == points[i].x && e.y == points[i].y) ? 1 : 0;
    }
  }
  EXPECT_EQ(kept_beside, 8 * static_cast<int>(beside.size())) << "every point beside the edge is outside the octagon";
}

/// The prefilter's error band for an edge (ex, ey) of a point set whose largest |coordinate| is
/// `largest` (convex_hull_impl.hpp): 16 eps M (|ex| + |ey|), eps = 2^-52.
double prefilter_band(double largest, double ex, double ey) {
  return 16 * 0x1p-52 * largest * (std::abs(ex) + std::abs(ey));
}

// REQ: SZ-2
TEST(HullPrefilter, PointsOnAnEdgeKeepTheirPlaceWhereTheFloatOrDoubleTestRoundsInward) {
  // The edge L -> R = -L passes through the origin; p = t L with t = m 2^-k (k from 40 to 90) lies
  // exactly on it, so it is not strictly inside the octagon and must be kept. Its differences
  // p - L span more than 53 bits, so the float and the Wide determinants are rounded and come
  // out nonzero, of either sign, up to about 2^-23 M^2 and 2^-52 M^2: each path's error band
  // (16 eps M (|ex| + |ey|)) must cover it and hand the sign to the exact test. A band scaled
  // wrongly (by 1 / M^2, or by 1 / (|ex| + |ey|)^2 instead of (|ex| + |ey|)) is far narrower for
  // a zone of metres to kilometres, and would drop the points whose rounded determinant came out
  // positive. The points as given take the float path, scaled by 2^64 the Wide one.
  Rng rng{4242};
  int rounded_inward = 0;
  int rounded_inward_float = 0;
  for (int round = 0; round < 200; ++round) {
    // Integer corners of at most 10 bits, so that t L is exact in float for m of 13 bits.
    const float lx = -static_cast<float>(rng.in(500, 1000));
    const float ly = -static_cast<float>(rng.in(300, 600));
    // L is min x, min x+y and min y; R = -L max x-y, max x and max x+y; T max y and min x-y.
    std::vector<Vec2> points{{lx, ly}, {-lx, -ly}, {0.875f * lx, -1.25f * ly}};
    const double largest = std::max(-static_cast<double>(lx), -1.25 * static_cast<double>(ly));
    const double ex = -2.0 * lx;
    const double ey = -2.0 * ly;
    const double band = prefilter_band(largest, ex, ey);
    for (int i = 0; i < 45; ++i) {
      // k from 40 to 90 rounds the double differences p - L; from 15 to 30 only the float ones.
      const std::int64_t k = i < 30 ? rng.in(40, 90) : rng.in(15, 30);
      const float t = std::ldexp(static_cast<float>(2 * rng.in(0, 4095) + 1), -static_cast<int>(k));
      const Vec2 v{t * lx, t * ly};
      ASSERT_EQ(static_cast<double>(v.x), static_cast<double>(t) * lx);  // exact: on the line
      ASSERT_EQ(static_cast<double>(v.y), static_cast<double>(t) * ly);
      points.push_back(v);
      const double det = ex * (static_cast<double>(v.y) - ly) - ey * (static_cast<double>(v.x) - lx);
      ASSERT_LE(std::abs(det), band) << "the band covers the rounding";
      // Inward by more than 2^-20 of the band: what a band narrowed by 1 / M^2 would drop.
      rounded_inward += det > 0x1p-20 * band ? 1 : 0;
      // The float path's determinant, as octagon_filter_in_float rounds it.
      const float det_f = (-lx - lx) * (v.y - ly) - (-ly - ly) * (v.x - lx);
      rounded_inward_float += static_cast<double>(det_f) > 0x1p8 * band ? 1 : 0;
    }
    const std::vector<Vec2> expected = check_prefilter_on_both_paths(points, "round " + std::to_string(round));
    ASSERT_EQ(expected.size(), points.size()) << "every point is a corner or on the edge L -> R";
  }
  EXPECT_GT(rounded_inward, 200) << "points whose Wide determinant rounded to the inside";
  // Inward by more than 2^-20 of the float band (2^-20 M (|ex| + |ey|), 2^28 times the double one).
  EXPECT_GT(rounded_inward_float, 200) << "points whose float determinant rounded to the inside";
}

// REQ: SZ-2
TEST(HullPrefilter, PointsOnEveryEdgeOfAnOffCentreOctagonAreKept) {
  // An octagon of integer corners (multiples of 4) around a random centre away from the origin,
  // and the points a quarter, a half and three quarters along each edge: exactly on it, with an
  // exact (zero) Wide determinant, so the exact orientation of the edge's own two corners decides
  // (a slip in which corner ends an edge, the last edge's wrap to the first corner above all,
  // shows as a dropped point). Corner k lies on a circle in the k-th support direction (within
  // 10 degrees), so it is that direction's only extreme and the prefilter's octagon is exactly
  // these eight; corners first, so that a point on an edge never takes an extreme from them.
  // Every other round centres the octagon so that edge (round / 2) mod 8 passes through the
  // origin at its midpoint, and adds points m 2^-64 n (n the edge's inner normal, m odd, of
  // either sign) beside it: the Wide determinant is then inside the error band and the exact
  // test of that edge decides that they are inside or outside.
  Rng rng{8080};
  int beside_inside = 0;
  for (int round = 0; round < 300; ++round) {
    const double radius = static_cast<double>(rng.in(400, 4000));
    // The support directions in the prefilter's counter-clockwise order: min x, min x+y, min y,
    // max x-y, max x, max x+y, max y, min x-y.
    std::int64_t corner[8][2];
    for (int k = 0; k < 8; ++k) {
      const double angle = kPi * (1 + k / 4.0) + static_cast<double>(rng.in(-10, 10)) * kPi / 180;
      corner[k][0] = 4 * std::llround(radius * std::cos(angle) / 4);
      corner[k][1] = 4 * std::llround(radius * std::sin(angle) / 4);
    }
    const bool through_origin = round % 2 == 0;
    const int edge = (round / 2) % 8;
    const std::int64_t* e0 = corner[edge];
    const std::int64_t* e1 = corner[(edge + 1) % 8];
    const std::int64_t cx = through_origin ? -(e0[0] + e1[0]) / 2 : 4 * rng.in(-5000, 5000);
    const std::int64_t cy = through_origin ? -(e0[1] + e1[1]) / 2 : 4 * rng.in(-5000, 5000);
    std::vector<Vec2> points;
    for (const auto& c : corner) {
      points.push_back({static_cast<float>(cx + c[0]), static_cast<float>(cy + c[1])});
    }
    for (int i = 0; i < 8; ++i) {
      const auto& c0 = corner[i];
      const auto& c1 = corner[(i + 1) % 8];
      for (int k = 1; k <= 3; ++k) {
        points.push_back({static_cast<float>(cx + c0[0] + k * (c1[0] - c0[0]) / 4),
                          static_cast<float>(cy + c0[1] + k * (c1[1] - c0[1]) / 4)});
      }
    }
    // And a few interior points, which go.
    const auto inner = static_cast<std::int64_t>(radius / 2);
    for (int i = 0; i < 5; ++i) {
      points.push_back({static_cast<float>(cx + rng.in(-inner, inner)), static_cast<float>(cy + rng.in(-inner, inner))});
    }
    std::size_t inside_beside = 0;
    if (through_origin) {
      const double nx = -static_cast<double>(e1[1] - e0[1]);
      const double ny = static_cast<double>(e1[0] - e0[0]);
      double largest = 0;
      for (const Vec2& v : points) largest = std::max({largest, std::fabs(static_cast<double>(v.x)), std::fabs(static_cast<double>(v.y))});
      const double band = prefilter_band(largest, nx, ny);
      for (const int m : {1, -1, 3, -3, 4095, -4095}) {
        const Vec2 v{static_cast<float>(std::ldexp(m * nx, -64)), static_cast<float>(std::ldexp(m * ny, -64))};
        ASSERT_EQ(static_cast<double>(v.x), std::ldexp(m * nx, -64));  // exact
        ASSERT_EQ(static_cast<double>(v.y), std::ldexp(m * ny, -64));
        // Its determinant m 2^-64 |e|^2 against the edge through the origin is inside the band.
        ASSERT_LT(std::ldexp(std::abs(m) * (nx * nx + ny * ny), -64), band);
        points.push_back(v);
        inside_beside += m > 0 ? 1 : 0;
      }
      beside_inside += static_cast<int>(inside_beside);
    }
    const std::vector<Vec2> expected = check_prefilter_on_both_paths(points, "round " + std::to_string(round));
    ASSERT_EQ(expected.size(), through_origin ? 35u : 32u)
        << "round " << round << ": the corners, the points on the edges, those just outside";
  }
  EXPECT_EQ(beside_inside, 150 * 3);
}

// REQ: IN-1
TEST(HullPrefilter, RefusesEmptyInputAndShortBuffers) {
  const std::vector<Vec2> points{{0, 0}, {1, 0}, {0, 1}};
  std::vector<Vec2> out(3, kSentinel);
  std::int32_t kept = -1;
  EXPECT_EQ(hull_prefilter<float>(std::span<const Vec2>(), std::span<Vec2>(out), &kept), Status::shape_empty);
  EXPECT_EQ(kept, 0);
  kept = -1;
  EXPECT_EQ(hull_prefilter<float>(points, std::span<Vec2>(out.data(), 2), &kept), Status::capacity_exceeded);
  EXPECT_EQ(kept, 0);
  for (const Vec2& v : out) EXPECT_TRUE(is_sentinel(v));
}

}  // namespace
}  // namespace sams::test
