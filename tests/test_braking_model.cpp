// SPDX-License-Identifier: MIT
// Step 1 (tau, BM) and step 1* (braking box of a velocity box), SPEC §2, requirements BM-1, BM-2.
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <iomanip>
#include <sstream>
#include <string>

#include "sams/braking_model.hpp"
#include "test_util.hpp"

namespace sams::test {
namespace {

// Tolerances (relative, in units of float epsilon 2^-23):
// - tau on an exactly representable u: at most 4 float roundings (fraction, product, sum,
//   division by u), each <= 1/2 ulp  ->  4 eps is a safe bound.
constexpr double kTauRel = 4 * kEps;
// - BM: D is stored 2 ulp above |R| (an upper bound, as the core documents), so u is up to
//   ~2 eps + 3 roundings high; tau's relative sensitivity d ln tau / d ln u is <= 1 on these
//   tables; plus time + latency and the two products  ->  <= ~8 eps; 16 eps leaves margin and is
//   still 2e-6 relative: any wrong branch or formula is off by percent.
constexpr double kBmRel = 16 * kEps;
// - step-1* box bounds: the core widens outward by up to 16 ulp on top of the evaluation error.
constexpr double kBoxRel = 32 * kEps;

void expect_rel(double actual, double expected, double rel, const char* what) {
  EXPECT_NEAR(actual, expected, rel * std::abs(expected) + 1e-30) << what;
}

// ----- hand formulas in double for the table of table_vehicle() --------------------------------
// Table (0,0) implied, (1, 0.5), (2, 1.5), (4, 5); latency 0.25; D = 1.25.
constexpr double kD = 1.25;
constexpr double kLatency = 0.25;

double tau_hand(double u) {
  if (u <= 1.0) return 0.5 / 1.0;                          // s_1 / v_1
  if (u <= 2.0) return (0.5 + (1.5 - 0.5) * (u - 1.0) / (2.0 - 1.0)) / u;
  if (u <= 4.0) return (1.5 + (5.0 - 1.5) * (u - 2.0) / (4.0 - 2.0)) / u;
  return 5.0 * u * u / (4.0 * 4.0 * 4.0);                  // s_m u^2 / v_m^3
}

struct Bm {
  double s;
  double alpha;
};

Bm bm_hand(double v, double w) {
  const double u = std::sqrt(v * v + kD * kD * w * w);
  const double t = tau_hand(u) + kLatency;
  return {t * v, t * w};
}

class BrakingModel : public ::testing::Test {
 protected:
  void SetUp() override {
    vehicle_ = prepare(table_vehicle());
    ASSERT_NE(vehicle_, nullptr);
  }
  std::unique_ptr<Vehicle> vehicle_;
};

// ----- tau(u): the three branches ---------------------------------------------------------------

// REQ: BM-1
TEST_F(BrakingModel, TauBelowFirstMeasurementIsS1OverV1) {
  // u <= v_1 = 1: tau = s_1 / v_1 = 0.5, independent of u (and u = 0 must not divide by u).
  for (float u : {0.0f, 0.25f, 0.5f, 1.0f}) {
    expect_rel(characteristic_time(*vehicle_, u), 0.5, kTauRel, "u <= v1");
  }
}

// REQ: BM-1
TEST_F(BrakingModel, TauInterpolatesTheTable) {
  // u = 1.5 in (1, 2]: s_hat = 0.5 + 1.0 * 0.5 / 1 = 1.0, tau = 1 / 1.5 = 2/3.
  expect_rel(characteristic_time(*vehicle_, 1.5f), 2.0 / 3.0, kTauRel, "u=1.5");
  // u = 2 (a table speed): s_hat = s_2 = 1.5, tau = 0.75.
  expect_rel(characteristic_time(*vehicle_, 2.0f), 0.75, kTauRel, "u=2");
  // u = 3 in (2, 4]: s_hat = 1.5 + 3.5 * 1 / 2 = 3.25, tau = 3.25 / 3.
  expect_rel(characteristic_time(*vehicle_, 3.0f), 3.25 / 3.0, kTauRel, "u=3");
  // u = 4 = v_m: s_hat = 5, tau = 1.25.
  expect_rel(characteristic_time(*vehicle_, 4.0f), 1.25, kTauRel, "u=4");
}

// REQ: BM-1
TEST_F(BrakingModel, TauExtrapolatesCubicallyAboveLastMeasurement) {
  // u > v_m = 4: tau = s_m u^2 / v_m^3 = 5 u^2 / 64.
  expect_rel(characteristic_time(*vehicle_, 5.0f), 5.0 * 25.0 / 64.0, kTauRel, "u=5");   // 1.953125
  expect_rel(characteristic_time(*vehicle_, 6.0f), 5.0 * 36.0 / 64.0, kTauRel, "u=6");   // 2.8125
  // Continuity at v_m: just above 4 the value is 5/4 * (u/4)^2 -> 1.25.
  const float above = std::nextafter(4.0f, 5.0f);
  const double ua = above;
  expect_rel(characteristic_time(*vehicle_, above), 5.0 * ua * ua / 64.0, kTauRel, "u=4+");
}

// REQ: BM-1
TEST(BrakingModelSingle, OneMeasurementTable) {
  // Table {(2, 1)}: tau = 1/2 for u <= 2, u^2 * 1 / 8 above; limit 1.5 * 2 = 3.
  VehicleSpec spec = table_vehicle();
  spec.braking = {{2.0f, 1.0f}};
  spec.latency = 0.25f;
  auto vehicle = prepare(spec);
  ASSERT_NE(vehicle, nullptr);
  expect_rel(characteristic_time(*vehicle, 1.0f), 0.5, kTauRel, "u=1");
  expect_rel(characteristic_time(*vehicle, 2.0f), 0.5, kTauRel, "u=2");
  expect_rel(characteristic_time(*vehicle, 3.0f), 9.0 / 8.0, kTauRel, "u=3");
  // Straight braking, w = 0 so u = |v|: s = (tau(v) + 0.25) v.
  BrakingConfig c;
  ASSERT_EQ(braking_model(*vehicle, 1.5f, 0.0f, &c), Status::safe);
  expect_rel(c.s, 1.5 * (0.5 + 0.25), kBmRel, "v=1.5");   // 1.125
  EXPECT_EQ(c.alpha, 0.0f);                                // 0 * time is exactly 0
  ASSERT_EQ(braking_model(*vehicle, 3.0f, 0.0f, &c), Status::safe);
  expect_rel(c.s, 3.0 * (9.0 / 8.0 + 0.25), kBmRel, "v=3");  // 4.125
}

// ----- BM(v, w) ----------------------------------------------------------------------------------

// REQ: BM-1
TEST_F(BrakingModel, StraightBrakingSeveralMeasurements) {
  struct Case {
    float v;
    double s;
  };
  // s = (tau(|v|) + 0.25) v; tau from the hand values above.
  const Case cases[] = {
      {0.5f, 0.5 * (0.5 + 0.25)},             // 0.375, first branch
      {1.5f, 1.5 * (2.0 / 3.0 + 0.25)},       // 1.375, interpolation
      {3.0f, 3.0 * (3.25 / 3.0 + 0.25)},      // 4.0, interpolation
      {5.0f, 5.0 * (1.953125 + 0.25)},        // 11.015625, extrapolation
      {-3.0f, -3.0 * (3.25 / 3.0 + 0.25)},    // reverse: -4.0
  };
  for (const Case& c : cases) {
    BrakingConfig out;
    ASSERT_EQ(braking_model(*vehicle_, c.v, 0.0f, &out), Status::safe) << c.v;
    expect_rel(out.s, c.s, kBmRel, "straight s");
    EXPECT_EQ(out.alpha, 0.0f) << "w = 0 must give alpha = 0 exactly, v = " << c.v;
  }
}

// REQ: BM-1
TEST_F(BrakingModel, CurvedBrakingUsesEquivalentSpeed) {
  // v = 1.5, w = 1.6: u = sqrt(2.25 + 1.5625 * 2.56) = sqrt(6.25) = 2.5;
  // tau = (1.5 + 1.75 * 0.5) / 2.5 = 0.95; time = 1.2; BM = (1.8, 1.92).
  BrakingConfig out;
  ASSERT_EQ(braking_model(*vehicle_, 1.5f, 1.6f, &out), Status::safe);
  const double w = 1.6f;  // the float input, exactly
  const double u = std::sqrt(2.25 + kD * kD * w * w);
  const double t = (1.5 + 1.75 * (u - 2.0)) / u + kLatency;
  expect_rel(out.s, 1.5 * t, kBmRel, "s");
  expect_rel(out.alpha, w * t, kBmRel, "alpha");
  EXPECT_NEAR(out.s, 1.8, 1e-5);
  EXPECT_NEAR(out.alpha, 1.92, 1e-5);
}

// REQ: BM-1
TEST_F(BrakingModel, TurningOnTheSpot) {
  // v = 0: s = 0 exactly; u = D |w|.
  BrakingConfig out;
  // w = 2: u = 2.5 -> tau 0.95, alpha = 2 * 1.2 = 2.4.
  ASSERT_EQ(braking_model(*vehicle_, 0.0f, 2.0f, &out), Status::safe);
  EXPECT_EQ(out.s, 0.0f);
  expect_rel(out.alpha, 2.4, kBmRel, "w=2");
  // w = 4: u = 5 (extrapolation) -> tau = 1.953125, alpha = 4 * 2.203125 = 8.8125.
  ASSERT_EQ(braking_model(*vehicle_, 0.0f, 4.0f, &out), Status::safe);
  expect_rel(out.alpha, 8.8125, kBmRel, "w=4");
  // w = -4.79: u = 1.25 * 4.79 = 5.9875, in the extrapolation branch and below 1.5 v_m = 6
  // (w = -4.8 would put u exactly on the limit, which the 2-ulp-high D pushes just over it):
  // tau = 5 u^2 / 64, alpha = w (tau + 0.25).
  ASSERT_EQ(braking_model(*vehicle_, 0.0f, -4.79f, &out), Status::safe);
  const double w = -4.79f;
  const double u = kD * std::abs(w);
  expect_rel(out.alpha, w * (5.0 * u * u / 64.0 + kLatency), kBmRel, "w=-4.79");
}

// REQ: IN-1
TEST_F(BrakingModel, BeyondTableIsRejectedNotExtrapolated) {
  // v = 6.5 > 1.5 v_m = 6: speed_beyond_braking_table, never a configuration.
  BrakingConfig out{-1.0f, -1.0f};
  EXPECT_EQ(braking_model(*vehicle_, 6.5f, 0.0f, &out), Status::speed_beyond_braking_table);
}

// ----- step 1*: candidates and the box -------------------------------------------------------------

// BM-2: the box contains BM(v, w), evaluated in double with the exact D, on a grid over the box
// (including its corners and, when inside, v = 0 and w = 0).
void expect_box_contains_grid(const BrakingBox& box, const VelocityBox& vb) {
  const int n = 24;
  std::vector<double> vs;
  std::vector<double> ws;
  for (int i = 0; i <= n; ++i) {
    vs.push_back(vb.v_min + (double(vb.v_max) - vb.v_min) * i / n);
    ws.push_back(vb.w_min + (double(vb.w_max) - vb.w_min) * i / n);
  }
  if (vb.v_min < 0 && vb.v_max > 0) vs.push_back(0.0);
  if (vb.w_min < 0 && vb.w_max > 0) ws.push_back(0.0);
  for (double v : vs) {
    for (double w : ws) {
      const Bm b = bm_hand(v, w);
      EXPECT_LE(box.s_min, b.s) << "v=" << v << " w=" << w;
      EXPECT_GE(box.s_max, b.s) << "v=" << v << " w=" << w;
      EXPECT_LE(box.alpha_min, b.alpha) << "v=" << v << " w=" << w;
      EXPECT_GE(box.alpha_max, b.alpha) << "v=" << v << " w=" << w;
    }
  }
}

// Box bound close to (and on the safe side of) the hand value.
std::string digits(float actual, double exact) {
  std::ostringstream o;
  o << std::setprecision(17) << ": bound " << double(actual) << ", exact BM " << exact;
  return o.str();
}
void expect_lower(float actual, double exact, const char* what) {
  EXPECT_LE(actual, exact) << what << digits(actual, exact) << " (the box must contain it, BM-2)";
  EXPECT_GE(actual, exact - kBoxRel * std::abs(exact) - 1e-30) << what << digits(actual, exact);
}
void expect_upper(float actual, double exact, const char* what) {
  EXPECT_GE(actual, exact) << what << digits(actual, exact) << " (the box must contain it, BM-2)";
  EXPECT_LE(actual, exact + kBoxRel * std::abs(exact) + 1e-30) << what << digits(actual, exact);
}
/// Each end of the box close to and outside its hand value: [s_min, s_max] around [s_lo, s_hi],
/// [alpha_min, alpha_max] around [alpha_lo, alpha_hi].
void expect_box_near(const BrakingBox& box, double s_lo, double s_hi, double alpha_lo, double alpha_hi) {
  expect_lower(box.s_min, s_lo, "s_min");
  expect_upper(box.s_max, s_hi, "s_max");
  expect_lower(box.alpha_min, alpha_lo, "alpha_min");
  expect_upper(box.alpha_max, alpha_hi, "alpha_max");
}

/// Step 1* accepts vb, each end of its box is near the hand value given and outside it, and the
/// box contains BM on a grid over vb.
void expect_interval(const Vehicle& vehicle, const VelocityBox& vb, double s_lo, double s_hi, double alpha_lo,
                     double alpha_hi) {
  BrakingBox box;
  ASSERT_EQ(braking_model_interval(vehicle, vb, &box), Status::safe);
  expect_box_near(box, s_lo, s_hi, alpha_lo, alpha_hi);
  expect_box_contains_grid(box, vb);
}

// REQ: BM-2
TEST_F(BrakingModel, BoxNeedsTheZeroTurnRateCandidate) {
  // v in [1, 1], w in [-0.8, 0.8]: candidates w in {-0.8, 0, 0.8}.
  // BM(1, 0): u = 1, tau = 0.5, s = 0.75 -> s_min (the smallest |w| gives the smallest u).
  // BM(1, +-0.8): u = sqrt(1 + 1.5625 * 0.64) = sqrt 2; tau = (0.5 + (sqrt2 - 1)) / sqrt2;
  //   s = tau + 0.25 = 0.8964 -> s_max; alpha = +-0.8 s -> alpha extremes +-0.7172.
  // Without the w = 0 candidate s_min would be 0.8964: BM(1, 0) would lie outside the box.
  const VelocityBox vb{1.0f, 1.0f, -0.8f, 0.8f};
  BrakingBox box;
  ASSERT_EQ(braking_model_interval(*vehicle_, vb, &box), Status::safe);
  const Bm corner = bm_hand(1.0, double(0.8f));
  expect_lower(box.s_min, 0.75, "s_min = BM(1, 0).s");
  expect_upper(box.s_max, corner.s, "s_max");
  expect_lower(box.alpha_min, -corner.alpha, "alpha_min");
  expect_upper(box.alpha_max, corner.alpha, "alpha_max");
  EXPECT_LT(box.s_min, corner.s - 0.1) << "s_min must come from the w = 0 candidate";
  expect_box_contains_grid(box, vb);
}

// REQ: BM-2
TEST_F(BrakingModel, BoxNeedsTheZeroSpeedCandidateAndReverse) {
  // v in [-1, 2], w = 0.4 (D w = 0.5): candidates v in {-1, 0, 2}.
  // BM(-1, .4): u = sqrt(1.25), tau = (u - 0.5) / u; s = -(tau + .25) < 0 -> s_min (reverse).
  // BM(0, .4): u = 0.5 <= v_1, tau = 0.5, alpha = 0.4 * 0.75 = 0.3 -> alpha_min; s = 0.
  // BM(2, .4): u = sqrt(4.25), tau = (1.5 + 1.75 (u - 2)) / u -> s_max and alpha_max.
  // Without the v = 0 candidate alpha_min would be 0.4 (tau(sqrt 1.25) + .25) = 0.3211.
  const VelocityBox vb{-1.0f, 2.0f, 0.4f, 0.4f};
  BrakingBox box;
  ASSERT_EQ(braking_model_interval(*vehicle_, vb, &box), Status::safe);
  const double w = 0.4f;
  const Bm rev = bm_hand(-1.0, w);
  const Bm fwd = bm_hand(2.0, w);
  expect_lower(box.s_min, rev.s, "s_min from v = -1");
  EXPECT_LT(box.s_min, -0.8);
  expect_upper(box.s_max, fwd.s, "s_max from v = 2");
  expect_lower(box.alpha_min, w * 0.75, "alpha_min = BM(0, w).alpha");
  expect_upper(box.alpha_max, fwd.alpha, "alpha_max");
  EXPECT_LT(box.alpha_min, rev.alpha - 0.01) << "alpha_min must come from the v = 0 candidate";
  expect_box_contains_grid(box, vb);
}

// REQ: BM-2
TEST_F(BrakingModel, BoxWithZeroInBothIntervals) {
  // v in [-1, 2], w in [-1, 1]: nine candidates. |s| and |alpha| grow with |v| and |w|
  // (tau is nondecreasing in u), so s_min = BM(-1, +-1).s, s_max = BM(2, +-1).s,
  // alpha_max = BM(2, 1).alpha, alpha_min = BM(2, -1).alpha = -alpha_max.
  expect_interval(*vehicle_, {-1.0f, 2.0f, -1.0f, 1.0f}, bm_hand(-1.0, 1.0).s, bm_hand(2.0, 1.0).s,
                  bm_hand(2.0, -1.0).alpha, bm_hand(2.0, 1.0).alpha);
}

// REQ: BM-2
TEST_F(BrakingModel, BoxWithoutZeroCandidates) {
  // v in [1.5, 3], w in [0.2, 0.6]: no 0 inside; s and alpha grow with v and w here, so the
  // extremes are the corners: s_min = BM(1.5, .2).s, s_max = BM(3, .6).s,
  // alpha_min = BM(1.5, .2).alpha, alpha_max = BM(3, .6).alpha.
  const Bm lo = bm_hand(1.5, double(0.2f));
  const Bm hi = bm_hand(3.0, double(0.6f));
  expect_interval(*vehicle_, {1.5f, 3.0f, 0.2f, 0.6f}, lo.s, hi.s, lo.alpha, hi.alpha);
}

// REQ: BM-2
TEST_F(BrakingModel, BoxTurningOnTheSpot) {
  // v = [0, 0], w in [0.4, 0.8]: s = 0 * time = 0 for every candidate -> box s = [0, 0]
  // (zero needs no widening); u = 1.25 w in [0.5, 1] <= v_1 -> tau = 0.5, time = 0.75,
  // alpha in [0.3, 0.6].
  const VelocityBox vb{0.0f, 0.0f, 0.4f, 0.8f};
  BrakingBox box;
  ASSERT_EQ(braking_model_interval(*vehicle_, vb, &box), Status::safe);
  EXPECT_LE(box.s_min, 0.0f);
  EXPECT_GE(box.s_max, 0.0f);
  EXPECT_LE(box.s_max - box.s_min, 1e-6f) << "a spin has no arc length";
  expect_lower(box.alpha_min, double(0.4f) * 0.75, "alpha_min");
  expect_upper(box.alpha_max, double(0.8f) * 0.75, "alpha_max");
  expect_box_contains_grid(box, vb);
}

// REQ: BM-2
TEST_F(BrakingModel, BoxLowerBoundUsesTheExactFootprintRadius) {
  // Turning on the spot in the interpolation branch, every number exact: v = [0, 0], w = [2, 2],
  // D = |(0.75, 1)| = 1.25 exactly, u = D w = 2.5, tau = (1.5 + 1.75 * 0.5) / 2.5 = 0.95,
  // alpha = 2 * (0.95 + 0.25) = 2.4. BM-2: alpha_min <= 2.4 <= alpha_max. (A box evaluated with
  // an upper bound of D for both ends overestimates u, hence tau, hence alpha_min.)
  const VelocityBox vb{0.0f, 0.0f, 2.0f, 2.0f};
  BrakingBox box;
  ASSERT_EQ(braking_model_interval(*vehicle_, vb, &box), Status::safe);
  expect_lower(box.alpha_min, 2.4, "alpha_min");
  expect_upper(box.alpha_max, 2.4, "alpha_max");
  // The same with v > 0: v = 1.5, w = 2 (u = sqrt(2.25 + 6.25) = sqrt 8.5, interpolation).
  const VelocityBox vc{1.5f, 1.5f, 2.0f, 2.0f};
  ASSERT_EQ(braking_model_interval(*vehicle_, vc, &box), Status::safe);
  const Bm b = bm_hand(1.5, 2.0);
  expect_lower(box.s_min, b.s, "s_min");
  expect_lower(box.alpha_min, b.alpha, "alpha_min");
}

// REQ: BM-2
TEST_F(BrakingModel, BoxReverse) {
  // v in [-2, -1], w = 0: s_min = BM(-2, 0).s = -2 (tau(2) + .25) = -2,
  // s_max = BM(-1, 0).s = -(0.5 + .25) = -0.75; alpha = 0.
  const VelocityBox vb{-2.0f, -1.0f, 0.0f, 0.0f};
  BrakingBox box;
  ASSERT_EQ(braking_model_interval(*vehicle_, vb, &box), Status::safe);
  expect_lower(box.s_min, -2.0, "s_min");
  expect_upper(box.s_max, -0.75, "s_max");
  EXPECT_LE(box.alpha_min, 0.0f);
  EXPECT_GE(box.alpha_max, 0.0f);
  EXPECT_LE(box.alpha_max - box.alpha_min, 1e-6f);
  expect_box_contains_grid(box, vb);
}

// REQ: BM-2 BM-1
TEST_F(BrakingModel, BoxOfAPointIsTheBmOfThatPoint) {
  // A degenerate box [v, v] x [w, w] encloses BM(v, w) tightly.
  const VelocityBox vb{1.5f, 1.5f, 1.6f, 1.6f};
  BrakingBox box;
  ASSERT_EQ(braking_model_interval(*vehicle_, vb, &box), Status::safe);
  const Bm b = bm_hand(1.5, double(1.6f));
  expect_box_near(box, b.s, b.s, b.alpha, b.alpha);
}

// REQ: BM-2
TEST_F(BrakingModel, BoxAcrossTheExtrapolationBranch) {
  // v in [3.5, 5.5], w = 0: u crosses v_m = 4. s_min = BM(3.5, 0).s with tau = (1.5 + 1.75*1.5)/3.5,
  // s_max = BM(5.5, 0).s with tau = 5 * 5.5^2 / 64.
  const VelocityBox vb{3.5f, 5.5f, 0.0f, 0.0f};
  BrakingBox box;
  ASSERT_EQ(braking_model_interval(*vehicle_, vb, &box), Status::safe);
  expect_lower(box.s_min, 3.5 * ((1.5 + 1.75 * 1.5) / 3.5 + 0.25), "s_min");
  expect_upper(box.s_max, 5.5 * (5.0 * 5.5 * 5.5 / 64.0 + 0.25), "s_max");
  expect_box_contains_grid(box, vb);
}

}  // namespace
}  // namespace sams::test
