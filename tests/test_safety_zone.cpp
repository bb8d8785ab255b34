// SPDX-License-Identifier: MIT
// T(s, alpha) (SPEC §1), step 2 (sams::safety_zone) and step 2* (sams::safety_zone_interval),
// requirements BM-1-adjacent SZ-1 and SZ-2.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sams/safety_zone.hpp"
#include "test_util.hpp"

namespace sams::test {
namespace {

// Point tolerance: a float point of magnitude M carries a few ulp from the float sin/cos (1 ulp
// each), the two products and sums of the rotation, the translation product and, for step 2, the
// tangent-point construction: <= ~8 eps * M. 16 eps * M keeps margin; a wrong formula (chord
// instead of tangent point, j alpha/L for the arc length, ...) is off by 1e-3 or more.
double point_tol(double magnitude) { return 16 * kEps * std::max(1.0, magnitude); }

void expect_point(const Vec2& actual, P2 expected, const std::string& what) {
  const double tol = point_tol(std::max(std::abs(expected.x), std::abs(expected.y)));
  EXPECT_NEAR(actual.x, expected.x, tol) << what;
  EXPECT_NEAR(actual.y, expected.y, tol) << what;
}

P2 rot(double a, P2 p) { return {std::cos(a) * p.x - std::sin(a) * p.y, std::sin(a) * p.x + std::cos(a) * p.y}; }

/// Step 2 by hand (SPEC §2), for one footprint point R, written with the turning centre instead
/// of T: for alpha != 0 the motion T(lambda s, lambda alpha) is the rotation by lambda alpha about
/// c = (0, s / alpha) (rot(a) p + c - rot(a) c, and c - rot(a) c = (s/a)(sin a, 1 - cos a) =
/// s sinc(a/2) (cos a/2, sin a/2)). R moves on the circle of radius rho = |R - c|; the tangents at
/// the ends of sub-arc j (angles j b, (j+1) b, b = alpha / L) meet at angle (j + 1/2) b, at
/// distance rho / cos(b/2) from c. So the j-th point is c + rot((j + 1/2) b) (R - c) / cos(b/2)
/// and the end point c + rot(alpha) (R - c). For alpha = 0 (straight): R + ((j + 1/2) s / L, 0)
/// and R + (s, 0).
std::vector<P2> step2_hand(P2 r, double s, double alpha, int L) {
  std::vector<P2> out;
  if (alpha == 0.0) {
    for (int j = 0; j < L; ++j) out.push_back({r.x + (j + 0.5) * s / L, r.y});
    out.push_back({r.x + s, r.y});
    return out;
  }
  const P2 c{0.0, s / alpha};
  const P2 d{r.x - c.x, r.y - c.y};
  const double b = alpha / L;
  for (int j = 0; j < L; ++j) {
    const P2 e = rot((j + 0.5) * b, d);
    out.push_back({c.x + e.x / std::cos(b / 2), c.y + e.y / std::cos(b / 2)});
  }
  const P2 e = rot(alpha, d);
  out.push_back({c.x + e.x, c.y + e.y});
  return out;
}

VehicleSpec points_vehicle(std::vector<Vec2> shape, std::int32_t L) {
  VehicleSpec v = table_vehicle();
  v.shape = std::move(shape);
  v.arc_segments = L;
  return v;
}

// ----- T(s, alpha) --------------------------------------------------------------------------------

// REQ: SZ-1
TEST(ApplyMotion, Straight) {
  // alpha = 0: sinc(0) = 1, t = (s, 0), no rotation: (0.5, 0.25) -> (2.5, 0.25).
  expect_point(apply_motion(2.0f, 0.0f, Vec2{0.5f, 0.25f}), {2.5, 0.25}, "forward");
  // Reverse: s = -1 -> (-0.5, 0.25).
  expect_point(apply_motion(-1.0f, 0.0f, Vec2{0.5f, 0.25f}), {-0.5, 0.25}, "reverse");
}

// REQ: SZ-1
TEST(ApplyMotion, PureRotation) {
  // s = 0: t = 0, T is the rotation by alpha about the origin.
  const double a = 1.0;
  expect_point(apply_motion(0.0f, 1.0f, Vec2{1.0f, 0.0f}), {std::cos(a), std::sin(a)}, "(1,0)");
  expect_point(apply_motion(0.0f, 1.0f, Vec2{0.5f, -0.25f}), rot(a, {0.5, -0.25}), "(.5,-.25)");
  expect_point(apply_motion(0.0f, -2.5f, Vec2{0.0f, 2.0f}), rot(-2.5, {0.0, 2.0}), "negative");
}

// REQ: SZ-1
TEST(ApplyMotion, QuarterCircle) {
  // Radius r = 2 to the left: s = r pi / 2 = pi, alpha = pi / 2.
  // t = s sinc(pi/4) (cos pi/4, sin pi/4) = pi (sin(pi/4) / (pi/4)) (sqrt2/2)(1, 1)
  //   = pi * (4/pi) * (1/2) (1, 1) = (2, 2) = (r, r): the origin ends at (r, r).
  const float s = static_cast<float>(kPi);
  const float a = static_cast<float>(kPi / 2);
  expect_point(apply_motion(s, a, Vec2{0.0f, 0.0f}), {2.0, 2.0}, "origin");
  // The robot point (1, 0) (1 m ahead) is rotated to (0, 1) and moved: (2, 3).
  expect_point(apply_motion(s, a, Vec2{1.0f, 0.0f}), {2.0, 3.0}, "(1,0)");
  // Halfway, lambda = 1/2: the point of the circle about (0, 2) at angle pi/4:
  // (2 sin(pi/4), 2 - 2 cos(pi/4)) = (sqrt2, 2 - sqrt2).
  expect_point(apply_motion(s / 2, a / 2, Vec2{0.0f, 0.0f}), {std::sqrt(2.0), 2.0 - std::sqrt(2.0)},
               "half");
  // Reverse quarter circle s = -pi, alpha = pi/2: t = -(2, 2) (centre (0, -2)).
  expect_point(apply_motion(-s, a, Vec2{0.0f, 0.0f}), {-2.0, -2.0}, "reverse");
  // Right turn: s = pi, alpha = -pi/2: sinc is even, sin(-pi/4) < 0 -> t = (2, -2).
  expect_point(apply_motion(s, -a, Vec2{0.0f, 0.0f}), {2.0, -2.0}, "right");
}

// ----- step 2 -------------------------------------------------------------------------------------

// REQ: SZ-1
TEST(SafetyZone, PureRotationTangentPoints) {
  // R = (1, 0), s = 0, alpha = 1.2, L = 8: b = 0.15. The first tangent point is where the
  // vertical tangent x = 1 at (1, 0) meets the tangent at (cos b, sin b): (1, tan(b/2)); the
  // j-th is that rotated by j b; the end point is (cos 1.2, sin 1.2).
  auto vehicle = prepare(points_vehicle({{1.0f, 0.0f}}, 8));
  ASSERT_NE(vehicle, nullptr);
  std::vector<Vec2> out(9);
  std::int32_t count = -1;
  ASSERT_EQ(safety_zone(*vehicle, BrakingConfig{0.0f, 1.2f}, std::span(out), &count), Status::safe);
  ASSERT_EQ(count, 9);  // n (L + 1)
  const double alpha = 1.2f;
  const double b = alpha / 8;
  for (int j = 0; j < 8; ++j) {
    expect_point(out[j], rot(j * b, {1.0, std::tan(b / 2)}), "j=" + std::to_string(j));
  }
  expect_point(out[8], {std::cos(alpha), std::sin(alpha)}, "end");
}

// REQ: SZ-1
TEST(SafetyZone, PointOrderIsPerFootprintPoint) {
  // SPEC §2 step 2: for each R_i the L tangent points, then the end point.
  // Two points, pure rotation by -0.9 with L = 5.
  const std::vector<Vec2> shape{{1.0f, 0.0f}, {0.0f, 0.5f}};
  auto vehicle = prepare(points_vehicle(shape, 5));
  ASSERT_NE(vehicle, nullptr);
  std::vector<Vec2> out(12);
  std::int32_t count = -1;
  ASSERT_EQ(safety_zone(*vehicle, BrakingConfig{0.0f, -0.9f}, std::span(out), &count), Status::safe);
  ASSERT_EQ(count, 12);
  for (std::size_t i = 0; i < shape.size(); ++i) {
    const auto expected = step2_hand(to_p2(shape[i]), 0.0, double(-0.9f), 5);
    for (std::size_t j = 0; j < expected.size(); ++j) {
      expect_point(out[i * 6 + j], expected[j], "i=" + std::to_string(i) + " j=" + std::to_string(j));
    }
  }
}

// REQ: SZ-1
TEST(SafetyZone, StraightMotion) {
  // alpha = 0, s = 2, L = 8: V0 = R + (s / 2L, 0); points R + ((j + 1/2) s/L, 0), end R + (2, 0).
  const std::vector<Vec2> shape{{0.5f, 0.25f}, {-0.25f, -0.25f}};
  auto vehicle = prepare(points_vehicle(shape, 8));
  ASSERT_NE(vehicle, nullptr);
  std::vector<Vec2> out(18);
  std::int32_t count = -1;
  ASSERT_EQ(safety_zone(*vehicle, BrakingConfig{2.0f, 0.0f}, std::span(out), &count), Status::safe);
  ASSERT_EQ(count, 18);
  for (std::size_t i = 0; i < 2; ++i) {
    const P2 r = to_p2(shape[i]);
    for (int j = 0; j < 8; ++j) {
      expect_point(out[i * 9 + j], {r.x + (j + 0.5) * 0.25, r.y}, "straight j=" + std::to_string(j));
    }
    expect_point(out[i * 9 + 8], {r.x + 2.0, r.y}, "straight end");
  }
}

// REQ: SZ-1
TEST(SafetyZone, ArcsForwardAndReverse) {
  // General arcs against the turning-centre construction of step2_hand.
  const std::vector<Vec2> shape{{0.5f, 0.25f}, {-0.3f, -0.2f}, {0.1f, 0.4f}};
  auto vehicle = prepare(points_vehicle(shape, 5));
  ASSERT_NE(vehicle, nullptr);
  const BrakingConfig configs[] = {{1.0f, 1.5f}, {-1.0f, 1.5f}, {2.0f, -0.7f}, {0.3f, 7.0f}};
  for (const BrakingConfig& c : configs) {
    std::vector<Vec2> out(18);
    std::int32_t count = -1;
    ASSERT_EQ(safety_zone(*vehicle, c, std::span(out), &count), Status::safe);
    ASSERT_EQ(count, 18);
    for (std::size_t i = 0; i < shape.size(); ++i) {
      const auto expected = step2_hand(to_p2(shape[i]), c.s, c.alpha, 5);
      for (std::size_t j = 0; j < expected.size(); ++j) {
        expect_point(out[i * 6 + j], expected[j],
                     "s=" + std::to_string(c.s) + " a=" + std::to_string(c.alpha) + " i=" +
                         std::to_string(i) + " j=" + std::to_string(j));
      }
    }
  }
}

// REQ: SZ-1
TEST(SafetyZone, CoversTheWholeMotion) {
  // SZ-1: every T(lambda s, lambda alpha) R_i lies in conv(R u points). The arc touches the hull
  // at the sub-arc ends, so the excess is ~0; the slack is the float rounding of the points.
  const std::vector<Vec2> shape{{0.45f, 0.3f}, {-0.25f, 0.3f}, {-0.25f, -0.3f}, {0.45f, -0.3f}};
  auto vehicle = prepare(points_vehicle(shape, 6));
  ASSERT_NE(vehicle, nullptr);
  const BrakingConfig configs[] = {{1.0f, 1.5f}, {-0.8f, -2.0f}, {0.0f, 3.0f}, {1.5f, 0.0f}};
  for (const BrakingConfig& c : configs) {
    std::vector<Vec2> out(28);
    std::int32_t count = -1;
    ASSERT_EQ(safety_zone(*vehicle, c, std::span(out), &count), Status::safe);
    std::vector<P2> all;
    for (const Vec2& r : shape) all.push_back(to_p2(r));
    for (int k = 0; k < count; ++k) all.push_back(to_p2(out[k]));
    const Support support(all);
    double worst = -1.0;
    for (const Vec2& r : shape) {
      for (int l = 0; l <= 120; ++l) {
        const double lambda = l / 120.0;
        worst = std::max(worst, support.excess(motion_exact(lambda * c.s, lambda * c.alpha, to_p2(r)), 0.0));
      }
    }
    EXPECT_LE(worst, 1e-6) << "s=" << c.s << " alpha=" << c.alpha;
  }
}

// ----- step 2* ------------------------------------------------------------------------------------

struct IntervalResult {
  std::vector<Vec2> w;
  BufferRadius radius;
};

IntervalResult run_interval(const Vehicle& vehicle, const BrakingBox& box) {
  IntervalResult r;
  r.w.resize(static_cast<std::size_t>(zone_point_count(vehicle.shape_count, vehicle.arc_segments)));
  std::int32_t count = -1;
  EXPECT_EQ(safety_zone_interval(vehicle, box, std::span(r.w), &count, &r.radius), Status::safe);
  EXPECT_EQ(count, static_cast<std::int32_t>(r.w.size()));
  return r;
}

// REQ: SZ-2
TEST(SafetyZoneInterval, PointsAreRThenFourCornerMotions) {
  // shape with D = 1.25, L = 5: K = n + 4 n (L + 1) = 4 + 16 * 6 = 100.
  const VehicleSpec spec = points_vehicle(table_vehicle().shape, 5);
  auto vehicle = prepare(spec);
  ASSERT_NE(vehicle, nullptr);
  const BrakingBox box{0.5f, 1.5f, 0.2f, 0.6f};
  const IntervalResult r = run_interval(*vehicle, box);
  ASSERT_EQ(r.w.size(), 100u);
  for (std::size_t i = 0; i < 4; ++i) {  // W starts with R, copied
    EXPECT_EQ(r.w[i].x, spec.shape[i].x);
    EXPECT_EQ(r.w[i].y, spec.shape[i].y);
  }
  // The next four blocks of n (L + 1) = 24 points are the step-2 points of the four corners
  // {s_min, s_max} x {alpha_min, alpha_max}, each exactly once (SPEC does not fix their order).
  const BrakingConfig corners[4] = {{box.s_min, box.alpha_min}, {box.s_min, box.alpha_max},
                                    {box.s_max, box.alpha_min}, {box.s_max, box.alpha_max}};
  bool used[4] = {false, false, false, false};
  for (int block = 0; block < 4; ++block) {
    int match = -1;
    for (int c = 0; c < 4 && match < 0; ++c) {
      if (used[c]) continue;
      bool all = true;
      for (std::size_t i = 0; i < 4 && all; ++i) {
        const auto expected = step2_hand(to_p2(spec.shape[i]), corners[c].s, corners[c].alpha, 5);
        for (std::size_t j = 0; j < 6 && all; ++j) {
          const Vec2& p = r.w[4 + block * 24 + i * 6 + j];
          const double tol = point_tol(2.0);
          all = std::abs(p.x - expected[j].x) <= tol && std::abs(p.y - expected[j].y) <= tol;
        }
      }
      if (all) match = c;
    }
    ASSERT_GE(match, 0) << "block " << block << " is not the step-2 output of any corner";
    used[match] = true;
  }
}

// q parts by hand: h = (alpha_max - alpha_min) / 2; q_A = h^2/6 max(|s_min|, |s_max|);
// q_B = (1 - cos h) D; q_num = 0.001 max_k max(|W_k.x|, |W_k.y|); q = q_A + q_B + q_num.
// Tolerances: q_A, q_B are widened up by 4 ulp (core) on top of ~4 roundings (and D is 2 ulp
// high): 16 eps relative. q_num is one division: 1 eps. The sum: 3 roundings of positive terms.
constexpr double kPartRel = 16 * kEps;

void expect_radius(const BufferRadius& got, const BrakingBox& box, double d_exact, const std::vector<Vec2>& w) {
  const double h = (double(box.alpha_max) - double(box.alpha_min)) / 2.0;
  const double s_abs = std::max(std::abs(double(box.s_min)), std::abs(double(box.s_max)));
  const double q_a = h * h / 6.0 * s_abs;
  const double q_b = (1.0 - std::cos(h)) * d_exact;
  double largest = 0.0;
  for (const Vec2& p : w) largest = std::max({largest, std::abs(double(p.x)), std::abs(double(p.y))});
  const double q_num = 0.001 * largest;
  EXPECT_NEAR(got.q_a, q_a, kPartRel * q_a) << "q_A";
  EXPECT_GE(got.q_a, q_a * (1 - kEps)) << "q_A must not be below its exact value";
  EXPECT_NEAR(got.q_b, q_b, kPartRel * q_b) << "q_B";
  EXPECT_GE(got.q_b, q_b * (1 - kEps)) << "q_B must not be below its exact value";
  EXPECT_NEAR(got.q_num, q_num, 1 * kEps * q_num) << "q_num";
  const double sum = double(got.q_a) + double(got.q_b) + double(got.q_num);
  EXPECT_NEAR(got.q, sum, 2 * kEps * sum) << "q = q_A + q_B + q_num";
  EXPECT_NEAR(got.q, q_a + q_b + q_num, kPartRel * (q_a + q_b + q_num)) << "q";
}

// REQ: SZ-2
TEST(SafetyZoneInterval, BufferRadiusOnAKnownBox) {
  // box s in [0.5, 1.5], alpha in [0.2, 0.6]: h = 0.2, q_A = 0.04/6 * 1.5 = 0.01,
  // q_B = (1 - cos 0.2) 1.25 = 0.02492, q_num = 0.001 * largest coordinate of W.
  auto vehicle = prepare(points_vehicle(table_vehicle().shape, 5));
  ASSERT_NE(vehicle, nullptr);
  const BrakingBox box{0.5f, 1.5f, 0.2f, 0.6f};
  const IntervalResult r = run_interval(*vehicle, box);
  expect_radius(r.radius, box, 1.25, r.w);
  // Rounded figures (0.6f - 0.2f is not exactly 0.4; q_B carries D's and its own widening, 6
  // ulp = 7e-7 relative): 1e-7 absolute.
  EXPECT_NEAR(r.radius.q_a, 0.01, 1e-7);
  EXPECT_NEAR(r.radius.q_b, (1.0 - std::cos(0.2)) * 1.25, 1e-7);
}

// REQ: SZ-2
TEST(SafetyZoneInterval, BufferRadiusPartsAreUpperBoundsWithoutSlack) {
  // SZ-2 needs q_A >= h^2/6 max(|s_min|, |s_max|) and q_B >= (1 - cos h) D themselves (q_num is
  // numerical margin for W, not for q): each part must bound its exact value on the float box,
  // with no tolerance below. Evaluated here in long double (h and h^2 are exact there). The
  // first box was found by a search for inputs where the float evaluation of h^2/6 |s| rounds
  // down by 0.8 ulp in total, so an enclosure needs more than one ulp of widening; D = 1.25.
  auto vehicle = prepare(points_vehicle(table_vehicle().shape, 5));
  ASSERT_NE(vehicle, nullptr);
  const BrakingBox boxes[] = {{0.0f, 6.95f, -1.815f, 0.199f},
                              {0.0f, 6.933f, -2.242f, 2.3f},
                              {-0.285f, 0.1f, -0.793f, 0.366f},
                              {0.5f, 1.5f, 0.2f, 0.6f}};
  for (const BrakingBox& box : boxes) {
    const IntervalResult r = run_interval(*vehicle, box);
    const long double h = (static_cast<long double>(box.alpha_max) - box.alpha_min) / 2;
    const long double s_abs = std::max(std::abs(static_cast<long double>(box.s_min)),
                                       std::abs(static_cast<long double>(box.s_max)));
    const long double q_a = h * h / 6 * s_abs;
    const long double q_b = 2 * std::sin(h / 2) * std::sin(h / 2) * 1.25L;
    EXPECT_GE(static_cast<long double>(r.radius.q_a), q_a) << "q_A below h^2/6 max|s|, alpha_min " << box.alpha_min;
    EXPECT_GE(static_cast<long double>(r.radius.q_b), q_b) << "q_B below (1 - cos h) D, alpha_min " << box.alpha_min;
  }
}

// REQ: SZ-2
TEST(SafetyZoneInterval, BufferRadiusUsesTheLargerAbsoluteArcLength) {
  // s in [-2, 1]: max(|s_min|, |s_max|) = 2, not s_max = 1; alpha in [-0.4, 0.8]: h = 0.6.
  // q_A = 0.36 / 6 * 2 = 0.12.
  auto vehicle = prepare(points_vehicle(table_vehicle().shape, 5));
  ASSERT_NE(vehicle, nullptr);
  const BrakingBox box{-2.0f, 1.0f, -0.4f, 0.8f};
  const IntervalResult r = run_interval(*vehicle, box);
  expect_radius(r.radius, box, 1.25, r.w);
  EXPECT_NEAR(r.radius.q_a, 0.12, 1e-7);
  // Reverse only: s in [-1.5, -0.5] -> 1.5.
  const BrakingBox rev{-1.5f, -0.5f, 0.2f, 0.6f};
  const IntervalResult r2 = run_interval(*vehicle, rev);
  expect_radius(r2.radius, rev, 1.25, r2.w);
  EXPECT_NEAR(r2.radius.q_a, 0.01, 1e-8);
}

// REQ: SZ-2 NUM-2
TEST(SafetyZoneInterval, StandstillBufferIsTheNumericalMarginOnly) {
  // box = 0: every corner motion is the identity, W = R repeated, h = 0 so q_A = q_B = 0, and
  // q = q_num = 0.001 * max coordinate = 0.001 * 1 (the footprint's |y| = 1).
  const VehicleSpec spec = points_vehicle(table_vehicle().shape, 5);
  auto vehicle = prepare(spec);
  ASSERT_NE(vehicle, nullptr);
  const IntervalResult r = run_interval(*vehicle, BrakingBox{0.0f, 0.0f, 0.0f, 0.0f});
  EXPECT_EQ(r.radius.q_a, 0.0f);
  EXPECT_EQ(r.radius.q_b, 0.0f);
  EXPECT_NEAR(r.radius.q_num, 0.001, kEps * 0.001);
  EXPECT_EQ(r.radius.q, r.radius.q_num);
  for (std::size_t k = 0; k < r.w.size(); ++k) {
    // W[k] = R_k for k < 4, then per corner block of 24: R_i repeated L + 1 = 6 times.
    const Vec2& expected = spec.shape[k < 4 ? k : ((k - 4) % 24) / 6];
    EXPECT_EQ(r.w[k].x, expected.x) << k;
    EXPECT_EQ(r.w[k].y, expected.y) << k;
  }
}

// REQ: NUM-2
TEST(SafetyZoneInterval, NumericalMarginIsTheSpecFormulaForASmallZone) {
  // SPEC §2 step 2*: q_num = 0.001 * max_k max(|W_k.x|, |W_k.y|), with no other term. A footprint
  // of the smallest size SPEC §3 allows (a square of half-side 1 mm, D = 1.41 mm) at standstill:
  // W = R, largest coordinate 1e-3 (float), q_num = 1e-6 m, and q = q_num (h = 0). NUM-1 bounds
  // |q - q_ref| by 0.1 % of the largest coordinate = 1e-6 m.
  const float a = 1e-3f;
  auto vehicle = prepare(points_vehicle({{a, a}, {-a, a}, {-a, -a}, {a, -a}}, 5));
  ASSERT_NE(vehicle, nullptr);
  const IntervalResult r = run_interval(*vehicle, BrakingBox{0.0f, 0.0f, 0.0f, 0.0f});
  const double q_num = 0.001 * double(a);
  EXPECT_NEAR(r.radius.q_num, q_num, kEps * q_num);
  EXPECT_NEAR(r.radius.q, q_num, 2 * kEps * q_num);
}

// REQ: SZ-2
TEST(SafetyZoneInterval, FootprintRadiusIsAnUpperBound) {
  // q_B = (1 - cos h) D needs an upper bound of D = max_i |R_i| (SPEC §1; SZ-2). For R = (1, 2^-30)
  // D = sqrt(1 + 2^-60) > 1, but 1 + 2^-60 rounds to 1 in double: the prepared D must still be
  // above 1, i.e. at least the next float 1 + 2^-23, and never below the long double value.
  auto vehicle = prepare(points_vehicle({{1.0f, 0x1p-30f}, {-0.5f, 0.0f}}, 5));
  ASSERT_NE(vehicle, nullptr);
  EXPECT_GT(vehicle->max_radius, 1.0f);
  EXPECT_GE(static_cast<long double>(vehicle->max_radius), std::sqrt(1.0L + 0x1p-60L));
}

// REQ: NUM-2
TEST(SafetyZoneInterval, NumericalMarginCountsTheFootprintItself) {
  // SPEC §2 step 2*: q_num = 0.001 max_k max(|W_k.x|, |W_k.y|) over all of W, and W starts with
  // R. Here the largest coordinate is R_0 itself: R_0 = (-2, 0.25) is the rearmost point and the
  // box only drives straight ahead by 1 m, so every moved point has |x| <= 1.9 (and |y| = 0.25).
  // So q_num = 0.001 * 2, and q = q_num (h = 0).
  auto vehicle = prepare(points_vehicle({{-2.0f, 0.25f}, {0.5f, 0.25f}, {0.5f, -0.25f}}, 5));
  ASSERT_NE(vehicle, nullptr);
  const IntervalResult r = run_interval(*vehicle, BrakingBox{1.0f, 1.0f, 0.0f, 0.0f});
  EXPECT_NEAR(r.radius.q_num, 0.002, kEps * 0.002);
  EXPECT_NEAR(r.radius.q, 0.002, kEps * 0.002);
}

// REQ: SZ-2
TEST(SafetyZoneInterval, CoversEveryMotionOfTheBox) {
  // SZ-2: for (s, alpha) on a grid of the box and lambda in [0, 1], T(lambda s, lambda alpha) R_i
  // lies in A(W; q). Vertices suffice: T is affine and A(W; q) convex. Checked with q without
  // q_num too: q_A + q_B alone must cover the interior motions (q_num is numerical margin only).
  const std::vector<Vec2> shape{{0.45f, 0.3f}, {-0.25f, 0.3f}, {-0.25f, -0.3f}, {0.45f, -0.3f}};
  auto vehicle = prepare(points_vehicle(shape, 8));
  ASSERT_NE(vehicle, nullptr);
  const BrakingBox boxes[] = {{0.5f, 1.5f, 0.2f, 1.0f}, {-1.0f, 2.0f, -0.8f, 0.8f}, {0.0f, 0.0f, -2.0f, 3.0f}};
  for (const BrakingBox& box : boxes) {
    const IntervalResult r = run_interval(*vehicle, box);
    std::vector<P2> w;
    for (const Vec2& p : r.w) w.push_back(to_p2(p));
    const Support support(w);
    const double q = double(r.radius.q_a) + double(r.radius.q_b);
    double worst = -1.0;
    for (int is = 0; is <= 6; ++is) {
      for (int ia = 0; ia <= 6; ++ia) {
        const double s = box.s_min + (double(box.s_max) - box.s_min) * is / 6;
        const double a = box.alpha_min + (double(box.alpha_max) - box.alpha_min) * ia / 6;
        for (const Vec2& p : shape) {
          for (int l = 0; l <= 24; ++l) {
            worst = std::max(worst, support.excess(motion_exact(l / 24.0 * s, l / 24.0 * a, to_p2(p)), q));
          }
        }
      }
    }
    EXPECT_LE(worst, 1e-6) << "box s [" << box.s_min << ", " << box.s_max << "] alpha [" << box.alpha_min
                           << ", " << box.alpha_max << "]";
  }
}

}  // namespace
}  // namespace sams::test
