// SPDX-License-Identifier: MIT
// The oracles checked against each other and against hand-computed values, so that an oracle
// bug does not pass for a core success.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "reference/inputs.hpp"
#include "reference/oracle_braking.hpp"
#include "reference/oracle_geometry.hpp"
#include "reference/oracle_scan.hpp"
#include "reference/oracle_points.hpp"
#include "reference/reference.hpp"

namespace sams::oracle {
namespace {

std::vector<P2> random_points(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<P2> p;
  for (int i = 0; i < n; ++i) {
    if (i > 2 && i % 7 == 0) {
      p.push_back(p[static_cast<std::size_t>(i / 2)]);  // duplicate
    } else if (i > 2 && i % 5 == 0) {
      p.push_back({p[0].x + (p[1].x - p[0].x) * 0.5L, p[0].y + (p[1].y - p[0].y) * 0.5L});  // collinear
    } else {
      p.push_back({static_cast<float>(u(rng)), static_cast<float>(u(rng))});
    }
  }
  return p;
}

// REQ: SZ-1 SZ-2
TEST(OracleSelfTest, ExactHullIsTheConvexHull) {
  // A convex counter-clockwise polygon whose vertices are input points and which contains every
  // input point is the convex hull.
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const std::vector<P2> p = random_points(rng, 3 + trial % 60);
    const std::vector<P2> h = exact_hull(p);
    ASSERT_GE(h.size(), 3U);
    for (std::size_t i = 0; i < h.size(); ++i) {
      const P2 a = h[i];
      const P2 b = h[(i + 1) % h.size()];
      const P2 c = h[(i + 2) % h.size()];
      EXPECT_GT(cross(b - a, c - b), 0) << "not strictly convex at " << i;
      EXPECT_TRUE(std::any_of(p.begin(), p.end(), [&](P2 q) { return q.x == a.x && q.y == a.y; }));
    }
    for (const P2& q : p) {
      EXPECT_EQ(hull_distance(h, q), 0) << "a point outside its hull";
    }
  }
  EXPECT_EQ(exact_hull(std::vector<P2>{{1, 2}, {1, 2}}).size(), 1U);
  EXPECT_EQ(exact_hull(std::vector<P2>{{0, 0}, {1, 1}, {2, 2}, {0.5L, 0.5L}}).size(), 2U);
}

// REQ: SZ-1 SZ-2
TEST(OracleSelfTest, ExactHullOfANearlyCollinearFootprintsMotion) {
  // A nightly property finding (corpus/regressions/properties/SZ1_..._collinear_footprint.json):
  // three nearly collinear footprint points moved by (s_max, alpha_min); the old gift wrapping
  // with a long double predicate walked back and forth between two points of this cloud and
  // returned a "hull" 1.49 m short of its own end points.
  VehicleConfig c;
  const std::vector<Vec2> shape{{-0.4058671f, 0.646469355f}, {-1.22960424f, -0.590851903f}, {-2.05334139f, -1.82817316f}};
  const std::vector<BrakingMeasurement> braking{{1.62461758f, 1.09096026f}, {1.80781364f, 1.32031155f}};
  c.shape = shape;
  c.braking = braking;
  c.latency = 0.138734072f;
  c.arc_segments = 5;
  c.has_scanner = false;
  const reference::ReferenceZone<reference::Mp> ref =
      reference::reference_zone_mpfr(c, VelocityBox{0.554564178f, 1.76771021f, -0.199616686f, 0.0f});
  ASSERT_EQ(ref.status, Status::safe);
  const std::vector<P2> w = to_oracle_points(ref.points);
  const std::size_t per_motion = shape.size() * 6;
  for (std::size_t block = 0; block < 4; ++block) {
    std::vector<P2> p = to_oracle_points(shape);
    const auto first = w.begin() + static_cast<std::ptrdiff_t>(shape.size() + block * per_motion);
    p.insert(p.end(), first, first + static_cast<std::ptrdiff_t>(per_motion));
    const std::vector<P2> h = exact_hull(p);
    ASSERT_GE(h.size(), 3U) << "block " << block;
    for (std::size_t i = 0; i < h.size(); ++i) {
      EXPECT_GT(orientation_sign(h[i], h[(i + 1) % h.size()], h[(i + 2) % h.size()]), 0) << "block " << block;
    }
    for (const P2& q : p) EXPECT_EQ(hull_distance(h, q), 0) << "block " << block << ": a point outside its hull";
  }
}

// REQ: SZ-2
TEST(OracleSelfTest, DistanceToAHull) {
  const std::vector<P2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const ConvexZone z(square, 0.5L);
  EXPECT_EQ(hull_distance(z.hull(), {0.5L, 0.5L}), 0);
  EXPECT_NEAR(static_cast<double>(hull_distance(z.hull(), {2, 0.5L})), 1.0, 1e-18);
  EXPECT_NEAR(static_cast<double>(hull_distance(z.hull(), {2, 2})), std::sqrt(2.0), 1e-15);
  EXPECT_TRUE(z.contains({1.5L, 0.5L}));
  EXPECT_FALSE(z.contains({1.5L + 1e-12L, 0.5L}));
  EXPECT_TRUE(z.contains({1 + 0.5L / std::sqrt(2.0L), 1 + 0.5L / std::sqrt(2.0L)}));
  EXPECT_FALSE(z.contains({1.36L, 1.36L}));
}

// REQ: SZ-1
TEST(OracleSelfTest, TheTwoFormsOfTheMotionAgree) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 2000; ++i) {
    const Real s = 20 * u(rng);
    const Real alpha = (i % 3 == 0 ? 0.5 : 6.0) * u(rng);
    const P2 p{u(rng), u(rng)};
    const P2 a = motion(s, alpha, p);
    const P2 b = motion_about_centre(s, alpha, p);
    const Real scale = 1 + std::fabs(s / alpha);  // the centre form loses |s/alpha| eps
    EXPECT_LT(norm(a - b), 1e-17L * scale) << s << " " << alpha;
  }
  EXPECT_EQ(norm(motion(0, 0, {1, 2}) - P2{1, 2}), 0);
  EXPECT_LT(norm(motion(3, 0, {1, 2}) - P2{4, 2}), 1e-18L);
  // A quarter turn of radius 1 about (0, 1): the origin goes to (1, 1).
  EXPECT_LT(norm(motion(kPi / 2, kPi / 2, {0, 0}) - P2{1, 1}), 1e-18L);
}

// REQ: SC-1
TEST(OracleSelfTest, RayExtentIsWhereTheDistanceReachesQ) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<P2> p = random_points(rng, 12);
    p.push_back({0, 0});  // the scanner (origin) inside
    const Real q = 0.01L + 0.3L * std::fabs(u(rng));
    const std::vector<P2> h = exact_hull(p);
    for (int k = 0; k < 50; ++k) {
      const Real phi = kPi * u(rng);
      const Real t = ray_extent(h, q, phi);
      const P2 dir{std::cos(phi), std::sin(phi)};
      EXPECT_NEAR(static_cast<double>(hull_distance(h, t * dir)), static_cast<double>(q), 1e-15);
      EXPECT_GT(hull_distance(h, (t + 1e-9L) * dir), q);
      EXPECT_LE(hull_distance(h, (t - 1e-9L) * dir), q);
    }
  }
}

// REQ: NUM-2
TEST(OracleSelfTest, BufferedBoundaryLiesOnTheBoundary) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    const std::vector<P2> h = exact_hull(random_points(rng, 3 + trial));
    const Real r = 0.05L + 0.01L * trial;
    for (const P2& p : buffered_boundary(h, r, 0, 0.05L, 5)) {
      EXPECT_NEAR(static_cast<double>(hull_distance(h, p)), static_cast<double>(r), 1e-15);
    }
  }
}

// REQ: SC-1
TEST(OracleSelfTest, ExactSectorExtentsAgreeWithDenseSampling) {
  // The exact per-sector extent against many rays per sector, on the demo zones and random ones.
  std::vector<reference::Input> inputs = reference::demo_inputs();
  for (int i = 0; i < 20; ++i) {
    inputs.push_back(reference::random_input(5000 + static_cast<std::uint64_t>(i)));
  }
  int checked = 0;
  for (reference::Input in : inputs) {
    if (!in.has_scanner) {
      continue;
    }
    in.scanner.sectors = std::min(in.scanner.sectors, 90);
    const reference::ReferenceZone<float> z = reference::core_zone_f32(in.config(), in.velocity);
    if (z.status != Status::safe) {
      continue;
    }
    const std::vector<P2> hull = exact_hull(to_scanner_frame(to_oracle_points(z.points), in.scanner));
    const std::vector<Real> extents = sector_extents(hull, z.radius.q, in.scanner);
    const Real gap = sampling_gap(hull, z.radius.q, in.scanner, extents, 256);
    EXPECT_LE(gap, 0) << gap << " m for " << in.to_json();
    ++checked;
  }
  EXPECT_GE(checked, 15);
}

// REQ: BM-1 BM-2
TEST(OracleSelfTest, BrakingModelByHand) {
  // The demo table (1.25, 0.30), (2.5, 1.05), latency 0.1, D = |(0.45, 0.3)|.
  reference::Input in = reference::demo_inputs()[0];
  in.has_physics = false;  // the paper's BM, by hand (BM* is BmStar.*'s)
  const BrakingOracle bm(in.config());
  const auto near = [](const Mp& x, double expected) { return std::fabs(static_cast<double>(x) - expected) < 1e-7; };
  const double s1 = 0.30f, v1 = 1.25f, s2 = 1.05f, v2 = 2.5f;
  EXPECT_TRUE(near(bm.tau(Mp(1)), s1 / v1));
  EXPECT_TRUE(near(bm.tau(Mp(2)), (s1 + (s2 - s1) * (2 - v1) / (v2 - v1)) / 2));
  EXPECT_TRUE(near(bm.tau(Mp(3)), s2 * 9 / (v2 * v2 * v2)));
  const BrakingConfigT<Mp> c = bm.bm(Mp(2), Mp(0));
  EXPECT_TRUE(near(c.s, ((s1 + (s2 - s1) * (2 - v1) / (v2 - v1)) / 2 + 0.1f) * 2));
  EXPECT_EQ(c.alpha, 0);
  // Turning on the spot: u = D |w| = 1.62, in the second segment.
  const double d = std::hypot(0.45f, 0.3f);
  const BrakingConfigT<Mp> spin = bm.bm(Mp(0), Mp(3));
  EXPECT_EQ(spin.s, 0);
  EXPECT_TRUE(near(spin.alpha, ((s1 + (s2 - s1) * (3 * d - v1) / (v2 - v1)) / (3 * d) + 0.1f) * 3));
}

// REQ: BM-2
TEST(OracleSelfTest, BrakingCoverageSeesTheExactExtremes) {
  // The box from the oracle's own extremes passes; moved inward by 1e-9 at any side, it fails.
  const reference::Input in = reference::demo_inputs()[2];
  const BrakingOracle bm(in.config());
  const VelocityBox& v = in.velocity;
  BrakingBoxT<Mp> box{Mp(1e9), Mp(-1e9), Mp(1e9), Mp(-1e9)};
  for (const float a : {v.v_min, v.v_max}) {
    for (const float b : {v.w_min, v.w_max}) {
      const BrakingConfigT<Mp> c = bm.bm(Mp(a), Mp(b));
      box = {std::min(box.s_min, c.s), std::max(box.s_max, c.s), std::min(box.alpha_min, c.alpha),
             std::max(box.alpha_max, c.alpha)};
    }
  }
  const auto as_float = [](const Mp& x, float towards) { return std::nextafter(static_cast<float>(x), towards); };
  const BrakingBox outer{as_float(box.s_min, -1e9f), as_float(box.s_max, 1e9f), as_float(box.alpha_min, -1e9f),
                         as_float(box.alpha_max, 1e9f)};
  EXPECT_TRUE(check_braking_box(in.config(), v, outer).holds);
  for (int side = 0; side < 4; ++side) {
    BrakingBox inner = outer;
    float* f[4] = {&inner.s_min, &inner.s_max, &inner.alpha_min, &inner.alpha_max};
    const float inward = side % 2 == 0 ? 1e9f : -1e9f;
    *f[side] = std::nextafter(std::nextafter(*f[side], inward), inward);
    EXPECT_FALSE(check_braking_box(in.config(), v, inner).holds) << side;
  }
}

}  // namespace
}  // namespace sams::oracle
