// SPDX-License-Identifier: MIT
// The §6.2 braking simulator (reference/simulator.hpp) and BM-3.
//
//  - SimulatorFootprint, SimulatorAnalytic: closed forms (exact polygon moments; Coulomb
//    s = m v^2 / (2 sum c) and alpha = J_c w^2 / (2 sum c_i r_i); proportional s = m v / K and
//    alpha = J_c w / sum k_i r_i^2; power with its creep cap s = m v^3 / (3 P) + m w_c^3 / (6 P)).
//  - SimulatorStepHalving, SimulatorTimeDomain: halving the step moves the stop by < 1e-6 m (the
//    adaptive result by < 1e-10 m); RK4 in time with an event-located final step agrees.
//  - SimulatorTable, SimulatorFile: the measured table and the SPEC §5 vehicle file.
//  - BM3.*: the simulated stop never exceeds BM (from the table measured in the same simulator) on
//    a (v, w) grid with spins, both turn directions and reverse, for the layouts where it holds.
//  - BM3Finding.*: where it does not hold. A3a ("the same dissipation rate for every motion state
//    of the same kinetic energy") is an approximation, and the paper's eq. (12)-(13) drop a term;
//    each counterexample is kept with its numbers and, where one exists, the closed form that
//    explains it. These tests pass while the violation is as documented: they are findings, not
//    fixes (reference/SIMULATOR.md).
//  - BM3Viscous.*: the negative control: viscous braking (excluded by A3b) violates BM.
//  - SweptArea.*, AV1.*: the true braking area (exact for translations and a spinning square;
//    bracketed and cross-checked by exact point membership otherwise), the zone area, and AV-1 on
//    the demo AGV against the paper's figures.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reference/availability.hpp"
#include "reference/simulator.hpp"
#include "reference/tests/bm3_grid.hpp"

namespace {

using sams::BrakingMeasurement;
using sams::Status;
using sams::Vec2;
using namespace sams::sim;
using sams::sim::testing::GridReport;
using sams::sim::testing::scan;
using sams::sim::testing::describe;
using namespace sams::sim::testing;

constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------------------------------------

// REQ: BM-3
TEST(SimulatorFootprint, RectangleMomentsAreExact) {
  const Footprint fp = footprint_of(demo_shape());
  EXPECT_NEAR(fp.area, 0.42, 1e-8);
  EXPECT_NEAR(fp.cx, 0.1, 1e-7);
  EXPECT_NEAR(fp.cy, 0.0, 1e-12);
  // mean x^2 = var + mean^2 = 0.7^2 / 12 + 0.1^2; mean y^2 = 0.6^2 / 12.
  EXPECT_NEAR(fp.mean_xx, 0.49 / 12 + 0.01, 1e-7);
  EXPECT_NEAR(fp.mean_yy, 0.36 / 12, 1e-7);
  // J about (0, 2): m (mean x^2 + mean y^2 + 4).
  EXPECT_NEAR(fp.inertia_about(80, 0, 2), 80 * (0.49 / 12 + 0.01 + 0.03 + 4), 1e-5);
  EXPECT_NEAR(fp.max_radius, std::hypot(0.45, 0.3), 1e-7);
}

// REQ: BM-3
TEST(SimulatorFootprint, InteriorAndRepeatedPointsDoNotChangeTheMass) {
  std::vector<Vec2> cloud = demo_shape();
  cloud.insert(cloud.begin() + 1, {{0.1f, 0.0f}, {0.45f, 0.3f}, {0.2f, 0.3f}, {-0.25f, 0.0f}});
  const Footprint a = footprint_of(demo_shape()), b = footprint_of(cloud);
  EXPECT_EQ(b.hull.size(), 4u);
  EXPECT_DOUBLE_EQ(a.area, b.area);
  EXPECT_NEAR(a.mean_xx, b.mean_xx, 1e-15);
  EXPECT_NEAR(a.mean_yy, b.mean_yy, 1e-15);
}

// REQ: BM-3
TEST(SimulatorAnalytic, CoulombStraightBrakingIsMvSquaredOverTwiceTheForce) {
  const SimVehicle v = vehicle_with(BrakeKind::coulomb, kAxle3to1, 240);
  for (const double speed : {0.01, 0.5, 1.25, 2.5, 3.7, -1.5}) {
    const StopResult r = simulate_stop(v, speed, 0);
    ASSERT_EQ(r.status, SimStatus::ok);
    EXPECT_NEAR(r.s, std::copysign(80 * speed * speed / (2 * 240), speed), 1e-12) << speed;
    EXPECT_EQ(r.alpha, 0.0);
    EXPECT_NEAR(r.time, std::fabs(speed) * 80 / 240, 1e-9);
  }
}

// REQ: BM-3
TEST(SimulatorAnalytic, CoulombCurvedBrakingAndSpinMatchTheClosedForm) {
  // alpha = J_c w^2 / (2 sum c_i r_i), s = alpha v / w, J_c = m mean |p - c|^2, c = (0, v / w).
  const SimVehicle veh = vehicle_with(BrakeKind::coulomb, kAxle3to1, 240);
  const Footprint fp = footprint_of(veh.shape);
  for (const auto& [v, w] : std::vector<std::pair<double, double>>{
           {0, 1.5}, {0, -3}, {1, 0.5}, {1, -0.5}, {0.3, 3}, {2.5, 0.2}, {-1, 0.7}, {0.2, 4}}) {
    const double cy = v / w;
    double torque = 0;
    for (const Brake& b : veh.brakes) torque += b.c * std::hypot(b.x, b.y - cy);
    const double alpha = fp.inertia_about(80, 0, cy) * w * std::fabs(w) / (2 * torque);
    const StopResult r = simulate_stop(veh, v, w);
    ASSERT_EQ(r.status, SimStatus::ok);
    EXPECT_NEAR(r.alpha, alpha, 1e-12 * (1 + std::fabs(alpha))) << v << " " << w;
    EXPECT_NEAR(r.s, alpha * cy, 1e-12 * (1 + std::fabs(alpha * cy))) << v << " " << w;
  }
}

// REQ: BM-3
TEST(SimulatorAnalytic, ProportionalBrakingMatchesTheClosedForm) {
  // Straight: s = m v / K. Curved: alpha = J_c w / sum k_i r_i^2 (exponential decay; infinite time).
  const SimVehicle veh = vehicle_with(BrakeKind::proportional, kFrontBack, 96);
  const Footprint fp = footprint_of(veh.shape);
  EXPECT_NEAR(simulate_stop(veh, 2.0, 0).s, 80 * 2.0 / 96, 1e-12);
  EXPECT_TRUE(std::isinf(simulate_stop(veh, 2.0, 0).time));
  for (const auto& [v, w] : std::vector<std::pair<double, double>>{{0, 2}, {1, -0.5}, {0.4, 1.6}}) {
    const double cy = v / w;
    double k = 0;
    for (const Brake& b : veh.brakes) k += b.c * (b.x * b.x + (b.y - cy) * (b.y - cy));
    const StopResult r = simulate_stop(veh, v, w);
    EXPECT_NEAR(r.alpha, fp.inertia_about(80, 0, cy) * w / k, 1e-12) << v << " " << w;
  }
}

// REQ: BM-3
TEST(SimulatorAnalytic, PowerBrakingMatchesTheClosedForm) {
  // Constant power P: the energy falls linearly, E = m v^2 / 2 - P t, and s = m v^3 / (3 P).
  const SimVehicle veh = vehicle_with(BrakeKind::power, kAxle, 600);
  for (const double v : {0.005, 0.05, 1.0, 2.5}) {
    const StopResult r = simulate_stop(veh, v, 0);
    EXPECT_NEAR(r.s, 80 * v * v * v / (3 * 600), 1e-11) << v;
  }
  // Spin: the torque sum P_i / W does not depend on the levers: alpha = J w^3 / (3 P).
  const Footprint fp = footprint_of(veh.shape);
  const double w = 2.0;
  const StopResult spin = simulate_stop(veh, 0, w);
  const double j = fp.inertia_about(80, 0, 0);
  EXPECT_NEAR(spin.alpha, j * w * w * w / (3 * 600), 1e-11);
  // A pivot about one brake: it stands still and does no work; the other brakes alone.
  const StopResult pivot = simulate_stop(veh, 0.25 * w, w);
  EXPECT_NEAR(pivot.alpha, fp.inertia_about(80, 0, 0.25) * w * w * w / (3 * 300), 1e-11);
}

// REQ: BM-3
TEST(SimulatorAnalytic, HugeTurningRadiiTendToStraightBrakingWithoutOverflow) {
  const SimVehicle veh = vehicle_with(BrakeKind::coulomb, kAxle60to40, 240);
  const double straight = simulate_stop(veh, 2.0, 0).s;
  for (const double w : {1e-6, -1e-9, 1e-200, 5e-324}) {
    const StopResult r = simulate_stop(veh, 2.0, w);
    ASSERT_EQ(r.status, SimStatus::ok) << w;
    EXPECT_NEAR(r.s, straight, 1e-5 * std::fabs(w) * 2e6 + 1e-12) << w;
    EXPECT_TRUE(std::isfinite(r.alpha));
    EXPECT_EQ(std::signbit(r.alpha), std::signbit(w));
  }
}

// REQ: BM-3
TEST(SimulatorAnalytic, TurnDirectionsAreMirrorImagesForASymmetricVehicle) {
  for (const BrakeKind k : {BrakeKind::coulomb, BrakeKind::proportional, BrakeKind::power}) {
    const SimVehicle veh = vehicle_with(k, kAxle, total_for(k));
    for (const double v : {0.0, 0.7, 2.2}) {
      const StopResult l = simulate_stop(veh, v, 1.3), r = simulate_stop(veh, v, -1.3);
      EXPECT_NEAR(l.s, r.s, 1e-12);
      EXPECT_NEAR(l.alpha, -r.alpha, 1e-12);
      const StopResult back = simulate_stop(veh, -v, 1.3);
      EXPECT_NEAR(back.s, -l.s, 1e-12);
      EXPECT_NEAR(back.alpha, l.alpha, 1e-12);
    }
  }
}

// ---------------------------------------------------------------------------------------------

struct HalvingCase {
  const char* name;
  SimVehicle vehicle;
};

std::vector<HalvingCase> halving_cases() {
  SimVehicle mixed = vehicle_with(BrakeKind::coulomb, kAxle, 120);
  mixed.brakes.push_back({0.3, 0.0, BrakeKind::proportional, 40});
  mixed.brakes.push_back({-0.2, 0.1, BrakeKind::power, 300});
  mixed.brakes.push_back({0.1, -0.2, BrakeKind::viscous, 20});
  SimVehicle viscous = vehicle_with(BrakeKind::viscous, kAxle, 38.4);
  viscous.brakes.push_back({0, 0.25, BrakeKind::coulomb, 2});
  viscous.brakes.push_back({0, -0.25, BrakeKind::coulomb, 2});
  return {{"coulomb", vehicle_with(BrakeKind::coulomb, kAxle3to1, 240)},
          {"proportional", vehicle_with(BrakeKind::proportional, kCorners, 96)},
          {"power", vehicle_with(BrakeKind::power, kFrontBack, 600)},
          {"mixed", mixed},
          {"viscous+coulomb", viscous}};
}

// REQ: BM-3
TEST(SimulatorStepHalving, HalvingTheStepMovesTheStopByLessThanOneMicrometre) {
  // BM-3 asks for an ODE step such that halving it changes the stop position by < 1e-6 m. The
  // adaptive integration halves until the change is < 1e-10 m; here the result is re-run with that
  // many steps and with twice as many, independently, and the displacement of the farthest
  // footprint point is compared.
  double worst_adaptive = 0, worst_rerun = 0;
  for (const auto& c : halving_cases()) {
    for (const auto& [v, w] : std::vector<std::pair<double, double>>{
             {2.5, 0}, {0.3, 0}, {0, 3}, {1.5, -1}, {3.5, 0.5}, {0.25, 1}, {-2, 2}}) {
      const StopResult r = simulate_stop(c.vehicle, v, w);
      ASSERT_EQ(r.status, SimStatus::ok) << c.name;
      EXPECT_LT(r.halving_change, 1e-10) << c.name << " " << v << " " << w;
      worst_adaptive = std::max(worst_adaptive, r.halving_change);
      // Same number of steps per piece as the result (at least the last doubling), then twice.
      SimOptions fixed;
      fixed.fixed_steps = 64;
      while (true) {
        const StopResult a = simulate_stop(c.vehicle, v, w, fixed);
        if (a.halving_change < 1e-6) {
          fixed.fixed_steps *= 2;
          const StopResult b = simulate_stop(c.vehicle, v, w, fixed);
          const double moved = std::fabs(b.s - a.s) + std::fabs(b.alpha - a.alpha) * r.lever_bound;
          EXPECT_LT(moved, 1e-6) << c.name << " " << v << " " << w;
          // and the adaptive result is within the same micrometre of both
          EXPECT_LT(std::fabs(r.s - b.s) + std::fabs(r.alpha - b.alpha) * r.lever_bound, 1e-6);
          worst_rerun = std::max(worst_rerun, moved);
          break;
        }
        fixed.fixed_steps *= 2;
        ASSERT_LT(fixed.fixed_steps, 1 << 22);
      }
    }
  }
  std::printf("step halving: adaptive results moved by <= %.3g m at their last halving; an independent "
              "N -> 2N re-run moved them by <= %.3g m\n",
              worst_adaptive, worst_rerun);
}

// REQ: BM-3
TEST(SimulatorStepHalving, CoarseStepsAreMeasurablyWorseOnlyForNonPolynomialForceLaws) {
  // 16 RK4 steps: exact for Coulomb (the integrand is a cubic in y) and proportional (linear);
  // power and viscous laws need the halving loop.
  SimOptions coarse;
  coarse.fixed_steps = 16;
  const auto cases = halving_cases();
  EXPECT_LT(simulate_stop(cases[0].vehicle, 2.5, 0.4, coarse).halving_change, 1e-15);
  EXPECT_LT(simulate_stop(cases[1].vehicle, 2.5, 0.4, coarse).halving_change, 1e-15);
  EXPECT_GT(simulate_stop(cases[2].vehicle, 2.5, 0.4, coarse).halving_change, 1e-9);
  EXPECT_GT(simulate_stop(cases[4].vehicle, 2.5, 0.4, coarse).halving_change, 1e-6);
}

// REQ: BM-3
TEST(SimulatorTimeDomain, Rk4InTimeWithAnEventLocatedStopAgrees) {
  // The speed-domain integration is a change of variables; RK4 in time with a bisected final step
  // must agree with it, and itself converge under step halving.
  for (const auto& c : halving_cases()) {
    if (std::string(c.name) == "proportional") {
      EXPECT_EQ(simulate_stop_in_time(c.vehicle, 1, 0, 100).status, SimStatus::never_stops);  // infinite time
      continue;
    }
    for (const auto& [v, w] : std::vector<std::pair<double, double>>{{2.5, 0}, {0, 3}, {1.5, -1}, {0.25, 1}}) {
      const StopResult q = simulate_stop(c.vehicle, v, w);
      const StopResult t1 = simulate_stop_in_time(c.vehicle, v, w, 20000);
      const StopResult t2 = simulate_stop_in_time(c.vehicle, v, w, 40000);
      ASSERT_EQ(t1.status, SimStatus::ok);
      const double halving = std::fabs(t2.s - t1.s) + std::fabs(t2.alpha - t1.alpha) * q.lever_bound;
      const double agree = std::fabs(t2.s - q.s) + std::fabs(t2.alpha - q.alpha) * q.lever_bound;
      EXPECT_LT(halving, 1e-6) << c.name << " " << v << " " << w;
      EXPECT_LT(agree, 2e-6) << c.name << " " << v << " " << w;
    }
  }
}

// REQ: BM-3
TEST(SimulatorLimits, ViscousBrakingAloneNeverStops) {
  const SimVehicle veh = vehicle_with(BrakeKind::viscous, kAxle, 38.4);
  EXPECT_EQ(simulate_stop(veh, 1, 0).status, SimStatus::never_stops);
  EXPECT_EQ(simulate_stop(veh, 0, 1).status, SimStatus::never_stops);
  EXPECT_EQ(measure_table(veh, default_table_speeds(veh)).status, SimStatus::never_stops);
}

// REQ: BM-3
TEST(SimulatorLimits, ABrakeAtTheCentreOfRotationDoesNotBrake) {
  // One Coulomb brake at (0, 0.25): turning about it (v / w = 0.25) it has no lever.
  SimVehicle veh = vehicle_with(BrakeKind::coulomb, {{0, 0.25, 1}}, 120);
  EXPECT_EQ(simulate_stop(veh, 0.25, 1.0).status, SimStatus::never_stops);
  EXPECT_EQ(simulate_stop(veh, 0.26, 1.0).status, SimStatus::ok);
  EXPECT_EQ(simulate_stop(veh, 0, 0).status, SimStatus::ok);
  EXPECT_EQ(simulate_stop(veh, 0, 0).s, 0.0);
}

// REQ: BM-3
TEST(SimulatorTable, TheMeasuredTableIsTheStraightStopRoundedUpToFloat) {
  const SimVehicle veh = vehicle_with(BrakeKind::coulomb, kAxle, 240);
  const std::vector<double> speeds = default_table_speeds(veh);
  ASSERT_EQ(speeds, (std::vector<double>{1.25, 2.5}));
  const MeasuredTable t = measure_table(veh, speeds);
  ASSERT_EQ(t.status, SimStatus::ok);
  for (std::size_t j = 0; j < speeds.size(); ++j) {
    EXPECT_EQ(t.s[j], simulate_stop(veh, speeds[j], 0).s);
    EXPECT_GE(double{t.core[j].s}, t.s[j]);
    EXPECT_LT(double{t.core[j].s}, t.s[j] * (1 + 1.2e-7));
  }
  EXPECT_EQ(equally_spaced_speeds(veh, 9).size(), 9u);
  EXPECT_EQ(equally_spaced_speeds(veh, 9).back(), 2.5);
}

// REQ: BM-3
TEST(SimulatorTable, ALinearTableIsRepairedByAFewUlpsAndAcceptedByTheCore) {
  // Proportional braking: s = m v / K is linear, so float rounding alone can make the slopes
  // decrease by an ulp; the repair raises entries by at most 32 ulps and the core accepts them.
  const SimVehicle veh = vehicle_with(BrakeKind::proportional, kAxle, 96);
  const MeasuredTable t = measure_table(veh, equally_spaced_speeds(veh, 9));
  for (std::size_t j = 0; j < t.core.size(); ++j) {
    EXPECT_GE(double{t.core[j].s}, t.s[j]);
    EXPECT_LT(double{t.core[j].s}, t.s[j] * (1 + 32 * 1.2e-7));
  }
  EXPECT_EQ(core_braking_model(veh, t.core, 1.0f, 0.0f).status, Status::safe);
}

// REQ: BM-3 IN-1
TEST(SimulatorTable, AViscousTableIsLeftAsMeasuredAndTheCoreRejectsIt) {
  SimVehicle veh = vehicle_with(BrakeKind::viscous, kAxle, 80);
  veh.brakes.push_back({0, 0, BrakeKind::coulomb, 20});
  const MeasuredTable t = measure_table(veh, default_table_speeds(veh));
  ASSERT_EQ(t.status, SimStatus::ok);
  EXPECT_LT(t.s[1], 2 * t.s[0]);  // s(v_max) < 2 s(v_max / 2): slopes decrease (A3b broken)
  const CoreBm bm = core_braking_model(veh, t.core, 1.0f, 0.0f);
  EXPECT_EQ(bm.status, Status::braking_table_not_convex);
  EXPECT_EQ(bm.diagnostic.index, 1);
}

// ---------------------------------------------------------------------------------------------

std::string read_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return {};
  std::string s;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) s.append(buf, n);
  std::fclose(f);
  return s;
}

// REQ: BM-3
TEST(SimulatorFile, TheDemoVehicleFileHasTheSpecExampleValues) {
  SimVehicle v;
  const auto e = load_vehicle_file(std::string(SAMS_REPO_ROOT_DIR) + "/scenes/sim_demo.json", &v);
  ASSERT_FALSE(e) << e->message;
  EXPECT_EQ(v.shape.size(), 4u);
  EXPECT_EQ(v.mass, 80.0);
  EXPECT_EQ(v.v_max, 2.5);
  ASSERT_EQ(v.brakes.size(), 2u);
  EXPECT_EQ(v.brakes[0].kind, BrakeKind::coulomb);
  EXPECT_EQ(v.brakes[0].c, 120.0);
  EXPECT_EQ(v.brakes[1].y, -0.25);
  // The file round-trips through vehicle_json.
  SimVehicle back;
  ASSERT_FALSE(parse_vehicle_json(vehicle_json(v), "json", &back));
  EXPECT_EQ(vehicle_json(back), vehicle_json(v));
  EXPECT_FALSE(read_file(std::string(SAMS_REPO_ROOT_DIR) + "/reference/data/paper_like_vehicle.json").empty());
}

// REQ: BM-3
TEST(SimulatorFile, MalformedFilesAreRejectedWithTheirStatus) {
  const std::string brakes = R"("brakes": [{"at": [0, 0.25], "kind": "coulomb", "c": 120}])";
  const std::string shape = R"("shape": [[0.45, 0.3], [-0.25, 0.3], [-0.25, -0.3], [0.45, -0.3]])";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{" + shape + R"(, "mass": 80, "v_max": 2.5, )" + brakes + "}", ""},
      {"{" + shape + R"(, "mass": 80, "v_max": 2.5, "latency": 0.1, )" + brakes + "}", "config_field_unknown"},
      {"{" + shape + R"(, "mass": 80, "mass": 81, "v_max": 2.5, )" + brakes + "}", "config_field_duplicate"},
      {"{" + shape + R"(, "v_max": 2.5, )" + brakes + "}", "config_field_missing"},
      {"{" + shape + R"(, "mass": "80", "v_max": 2.5, )" + brakes + "}", "config_field_wrong_type"},
      {"{" + shape + R"(, "mass": 0, "v_max": 2.5, )" + brakes + "}", "vehicle_value_out_of_range"},
      {"{" + shape + R"(, "mass": 80, "v_max": 31, )" + brakes + "}", "vehicle_value_out_of_range"},
      {"{" + shape + R"(, "mass": 80, "v_max": 2.5, "brakes": []})", "vehicle_value_out_of_range"},
      {"{" + shape + R"(, "mass": 80, "v_max": 2.5, "brakes": [{"at": [0, 0], "kind": "disc", "c": 1}]})",
       "brake_kind_unknown"},
      {"{" + shape + R"(, "mass": 80, "v_max": 2.5, "brakes": [{"at": [0, 0], "kind": "power", "c": -1}]})",
       "vehicle_value_out_of_range"},
      {"{" + shape + R"(, "mass": 80, "v_max": 2.5, "brakes": [{"at": [0], "kind": "power", "c": 1}]})",
       "config_field_wrong_length"},
      {"{" + shape + R"(, "mass": 80, "v_max": 2.5, "brakes": [{"at": [0, 0], "kind": "power", "c": 1, "k": 2}]})",
       "config_field_unknown"},
      {R"({"shape": [[0, 0], [1, 1], [2, 2]], "mass": 80, "v_max": 2.5, )" + brakes + "}", "footprint_degenerate"},
      {R"({"shape": [[0, 0], [101, 1], [2, 3]], "mass": 80, "v_max": 2.5, )" + brakes + "}",
       "vehicle_value_out_of_range"},
      {"{" + shape + R"(, "mass": 1e400, "v_max": 2.5, )" + brakes + "}", "config_json_syntax"},
      {"{" + shape + R"(, "mass": NaN, "v_max": 2.5, )" + brakes + "}", "config_json_syntax"},
      {"[1, 2]", "config_field_wrong_type"},
      {"{" + shape, "config_json_syntax"},
  };
  for (const auto& [text, status] : cases) {
    SimVehicle v;
    const auto e = parse_vehicle_json(text, "case.json", &v);
    if (status.empty()) {
      EXPECT_FALSE(e) << e->message;
    } else {
      ASSERT_TRUE(e) << text;
      EXPECT_EQ(e->status, status) << e->message;
      EXPECT_EQ(e->message.find('\n'), std::string::npos);
      EXPECT_EQ(e->message.rfind(status + ": case.json: ", 0), 0u) << e->message;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// BM-3 on a (v, w) grid.

void expect_holds(const char* what, const SimVehicle& veh) {
  for (const int m : {1, 2, 9}) {
    const GridReport g = scan(veh, m);
    ASSERT_EQ(g.table_status, Status::safe) << what;
    EXPECT_GT(g.checked, 700) << what;
    EXPECT_EQ(g.violations, 0) << what << ", " << m << " measurements: " << describe(g);
    EXPECT_TRUE(g.signs_agree) << what;
    EXPECT_LE(g.worst, 1.0) << what;
    std::printf("BM-3 %s, %d measurement(s): %s\n", what, m, describe(g).c_str());
  }
}

/// A brake layout of bm3_grid.hpp under a name for the messages.
struct Layout {
  const char* what;
  const std::vector<BrakeSpec>& brakes;
};

/// expect_holds for each layout, its brakes all of `kind` and their constants summing to `total`.
void expect_holds_for(BrakeKind kind, double total, std::initializer_list<Layout> layouts) {
  for (const Layout& layout : layouts) expect_holds(layout.what, vehicle_with(kind, layout.brakes, total));
}

// REQ: BM-3
TEST(BM3, CoulombBrakesOnTheAxleNeverExceedTheModel) {
  expect_holds_for(BrakeKind::coulomb, 240,
                   {{"coulomb axle (0, +-0.25)", kAxle}, {"coulomb wide axle (0, +-0.3)", kWideAxle}});
}

// REQ: BM-3
TEST(BM3, CoulombFrontBackAndCornerBrakesNeverExceedTheModel) {
  expect_holds_for(BrakeKind::coulomb, 240,
                   {{"coulomb front/back (0.3, 0), (-0.2, 0)", kFrontBack},
                    {"coulomb four corners", kCorners},
                    {"coulomb front axle (0.35, +-0.25)", kFrontAxle}});
}

// REQ: BM-3
TEST(BM3, PowerBrakesNeverExceedTheModelWhenTheMassIsCentredOnTheXAxis) {
  expect_holds_for(BrakeKind::power, 600,
                   {{"power axle", kAxle}, {"power front/back", kFrontBack}, {"power four corners", kCorners}});
}

// REQ: BM-3
TEST(BM3, ProportionalBrakesOutsideTheRadiusOfGyrationNeverExceedTheModel) {
  // Holds when sum k_i |b_i|^2 / K >= mean |p|^2 (0.0808 m^2 here) and the brakes' k-weighted
  // centroid has the footprint centroid's y (see BM3Finding.A3a_ProportionalBrakes...).
  expect_holds_for(BrakeKind::proportional, 96,
                   {{"proportional wide axle (0, +-0.3)", kWideAxle},
                    {"proportional four corners", kCorners},
                    {"proportional front axle (0.35, +-0.25)", kFrontAxle}});
}

// ---------------------------------------------------------------------------------------------
// Findings: BM-3 violated. Each test pins the worst grid ratio (stop / BM) and its place.

void expect_violation(const char* what, const SimVehicle& veh, int m, double worst, float at_v, float at_w) {
  const GridReport g = scan(veh, m);
  ASSERT_EQ(g.table_status, Status::safe);
  std::printf("BM-3 FINDING %s, %d measurement(s): %s\n", what, m, describe(g).c_str());
  EXPECT_GT(g.violations, 0) << what;
  EXPECT_NEAR(g.worst, worst, 2e-5) << what << ": " << describe(g);
  EXPECT_EQ(g.worst_v, at_v) << what;
  EXPECT_EQ(g.worst_w, at_w) << what;
  EXPECT_TRUE(g.signs_agree) << what;
}

// REQ: BM-3
TEST(BM3Finding, A3a_ProportionalBrakesInsideTheRadiusOfGyrationSpinTooFar) {
  // Proportional braking has a constant characteristic time m / K: BM = (m / K) (v, w) for
  // u <= v_m, whatever u. The simulated spin turns by J_0 w / sum k_i |b_i|^2, i.e. by
  // (mean |p|^2) / (mean_k |b|^2) times BM: 0.080833 / 0.0625 = 1.29333 for brakes at (0, +-0.25)
  // on the demo footprint (radius of gyration 0.284 m > 0.25 m). A3a says dissipation is the same
  // for equal kinetic energy; here the spin dissipates 0.0625 / 0.0808 = 77 % of the straight rate.
  const SimVehicle veh = vehicle_with(BrakeKind::proportional, kAxle, 96);
  const Footprint fp = footprint_of(veh.shape);
  const double closed_form = (fp.mean_xx + fp.mean_yy) / 0.0625;
  EXPECT_NEAR(closed_form, 1.293333, 1e-6);
  const MeasuredTable t = measure_table(veh, default_table_speeds(veh));
  for (const float w : {0.5f, -2.0f, 4.0f}) {
    const Bm3Check c = check_bm3(veh, t.core, 0.0f, w);
    EXPECT_FALSE(c.holds);
    EXPECT_NEAR(c.alpha_ratio, closed_form, 2e-6) << w;  // the enclosure is a few ulps above BM
  }
  expect_violation("proportional axle (0, +-0.25)", veh, 2, 1.293333, 0.0f, -3.375f);
  // Front/back brakes (0.3, 0), (-0.2, 0): mean |b|^2 = 0.065, ratio 1.24359.
  expect_violation("proportional front/back", vehicle_with(BrakeKind::proportional, kFrontBack, 96), 2, 1.243590,
                   0.0f, -3.375f);
}

// REQ: BM-3
TEST(BM3Finding, A3a_PivotingAboutTheStrongerBrakeOfAnAsymmetricLayout) {
  // Coulomb 3:1 on the axle: turning about the strong brake (v / w = 0.25) leaves only the weak
  // brake with a lever; the stop is 1.85 BM on the grid (1.92 at a table speed). 60/40: 1.16 BM.
  // Power brakes lose their torque there too (below the creep speed a power brake is
  // force-limited, and its lever is ~0).
  expect_violation("coulomb axle 3:1", vehicle_with(BrakeKind::coulomb, kAxle3to1, 240), 2, 1.845741, 1.09375f,
                   4.375f);
  expect_violation("coulomb axle 60/40", vehicle_with(BrakeKind::coulomb, kAxle60to40, 240), 2, 1.162997, 1.09375f,
                   4.25f);
  expect_violation("power axle 3:1", vehicle_with(BrakeKind::power, kAxle3to1, 600), 2, 1.615019, 1.09375f, 4.375f);
  expect_violation("proportional axle 3:1", vehicle_with(BrakeKind::proportional, kAxle3to1, 96), 2, 2.311868,
                   -0.46875f, -2.125f);
}

// REQ: BM-3
TEST(BM3Finding, A3a_AsymmetricBrakesAlsoFailFarFromThePivot) {
  // Away from the pivot an asymmetric layout still brakes less in turns towards its strong side.
  // At a table speed (one measurement, u = v_max) the Coulomb stop is, in closed form,
  //   stop / BM = mean|p - c|^2 / (sqrt(R^2 + D^2) * sum_i c_i |b_i - c| / C),
  // about 1 + b_y / R for large R, b_y = 0.25 (c1 - c2) / C = 0.125 for 3:1. The simulation must
  // reproduce the closed form, and it exceeds 1 at every radius below.
  const SimVehicle veh = vehicle_with(BrakeKind::coulomb, kAxle3to1, 240);
  const Footprint fp = footprint_of(veh.shape);
  const MeasuredTable t = measure_table(veh, equally_spaced_speeds(veh, 1));
  for (const double r : {0.5, 1.0, 2.0, 5.0, 10.0, 30.0}) {
    const double w = 2.5 / std::sqrt(r * r + fp.max_radius * fp.max_radius);
    const Bm3Check c = check_bm3(veh, t.core, static_cast<float>(r * w), static_cast<float>(w));
    double lever = 0;
    for (const Brake& b : veh.brakes) lever += b.c * std::hypot(b.x, b.y - r) / 240;
    const double closed_form =
        fp.inertia_about(1, 0, r) / (std::sqrt(r * r + fp.max_radius * fp.max_radius) * lever);
    std::printf("BM-3 FINDING coulomb axle 3:1, u = v_max, R = %4.1f m: stop / BM = %.6f (closed form %.6f)\n", r,
                c.worst_ratio(), closed_form);
    EXPECT_FALSE(c.holds) << r;
    EXPECT_NEAR(c.worst_ratio(), closed_form, 1e-5) << r;
  }
}

// REQ: BM-3
TEST(BM3Finding, A3a_BrakesInsideARoundRobot) {
  // A disc of radius 0.3 m (D^2 = 2 mean |p|^2: eq. (10) has the least slack) with brakes at
  // (0, +-0.2): turning about a brake. Coulomb, and power (its pivot brake is force-limited).
  expect_violation("coulomb round robot, brakes (0, +-0.2)",
                   vehicle_with(BrakeKind::coulomb, {{0, 0.2, 1}, {0, -0.2, 1}}, 240, round_shape()), 9, 1.159160,
                   -0.625f, -3.125f);
  expect_violation("power round robot, brakes (0, +-0.2)",
                   vehicle_with(BrakeKind::power, {{0, 0.2, 1}, {0, -0.2, 1}}, 600, round_shape()), 9, 1.276870,
                   -0.625f, -3.125f);
}

// REQ: BM-3
TEST(BM3Finding, A3a_CoulombPivotTurnsOfALongVehicle) {
  // The paper-like vehicle (reference/data/paper_like_vehicle.json: 1.4 x 0.8 m, reference point
  // 0.35 m from the back, D = 1.12 m, 200 kg, 2 x 101.5 N at (0, +-0.3)): pivot turns about a wheel.
  SimVehicle veh;
  ASSERT_FALSE(load_vehicle_file(std::string(SAMS_REPO_ROOT_DIR) + "/reference/data/paper_like_vehicle.json", &veh));
  expect_violation("paper-like vehicle, coulomb axle (0, +-0.3)", veh, 2, 1.213910, -0.625f, -2.125f);
}

// REQ: BM-3
TEST(BM3Finding, A3a_TheZoneOfAPivotTurnIsSmallerThanTheSimulatedSweep) {
  // The consequence end to end: for the paper-like vehicle with 9 measurements, braking from
  // (0.4, 1.4) (v / w = 0.286 m, next to the wheel at 0.3 m) the float32 zone A(W; q) of the point
  // box has less area than a guaranteed subset of the simulated sweep (union of poses), so it
  // cannot contain it: 0.64 % short (sams_availability: factor 0.99358).
  SimVehicle veh;
  ASSERT_FALSE(load_vehicle_file(std::string(SAMS_REPO_ROOT_DIR) + "/reference/data/paper_like_vehicle.json", &veh));
  const MeasuredTable t = measure_table(veh, equally_spaced_speeds(veh, 9));
  const StopResult r = simulate_stop(veh, 0.4f, 1.4f);
  const SweptArea sweep = swept_area(veh.shape, r.s, r.alpha);
  const ZoneArea zone = zone_area(veh.shape, t.core, sams::VelocityBox{0.4f, 0.4f, 1.4f, 1.4f});
  ASSERT_EQ(zone.status, Status::safe);
  std::printf("BM-3 FINDING paper-like vehicle from (0.4, 1.4): zone area %.6f m^2 < swept area >= %.6f m^2 "
              "(stop / BM = %.4f)\n",
              zone.area, sweep.lower, check_bm3(veh, t.core, 0.4f, 1.4f).worst_ratio());
  EXPECT_LT(zone.area, sweep.lower);
  EXPECT_NEAR(zone.area / sweep.estimate, 0.99358, 1e-4);
}

// REQ: BM-3
TEST(BM3Finding, Eq12_AMassCentroidOffTheXAxisBreaksTheEnergyBound) {
  // Power brakes dissipate sum P whatever the motion (A3a holds exactly above the creep speed), so
  // this isolates eq. (12)-(13): E = m/2 (v^2 - 2 v w y_g + w^2 mean |p|^2) has a cross term when the
  // centroid y_g != 0, and E > m/2 (v^2 + D^2 w^2) for v w y_g < 0 and large v / w. Footprint shifted
  // to y in [-0.4, 0.2] (y_g = -0.1): at a table speed the stop is J_c / (m (R^2 + D^2)) BM, largest
  // at R = 2.84 m: 1.03516.
  const std::vector<Vec2> offset = {{0.45f, 0.2f}, {-0.25f, 0.2f}, {-0.25f, -0.4f}, {0.45f, -0.4f}};
  const SimVehicle veh = vehicle_with(BrakeKind::power, kAxle, 600, offset);
  const Footprint fp = footprint_of(offset);
  double closed_form = 0;
  for (double r = 0.5; r < 10; r += 1e-4) {
    closed_form = std::max(closed_form, fp.inertia_about(1, 0, r) / (r * r + fp.max_radius * fp.max_radius));
  }
  EXPECT_NEAR(closed_form, 1.035160, 1e-5);
  // One measurement at v_max; (v, w) on R = 2.845 m with u = v_max.
  const MeasuredTable t = measure_table(veh, equally_spaced_speeds(veh, 1));
  const double r = 2.8445, w = 2.5 / std::sqrt(r * r + fp.max_radius * fp.max_radius);
  const Bm3Check c = check_bm3(veh, t.core, static_cast<float>(r * w), static_cast<float>(w));
  EXPECT_FALSE(c.holds);
  EXPECT_NEAR(c.worst_ratio(), closed_form, 1e-5);
  std::printf("BM-3 FINDING power brakes, centroid at y = -0.1: stop / BM = %.6f (closed form %.6f)\n",
              c.worst_ratio(), closed_form);
}

// ---------------------------------------------------------------------------------------------
// Negative control: viscous braking violates BM.

// REQ: BM-3
TEST(BM3Viscous, ViscousBrakingViolatesTheModel) {
  // Viscous brakes (0, +-0.25), 38.4 N s^2/m^2 in all (3 m/s^2 at v_max), plus 2 x 2 N of Coulomb
  // friction so that the vehicle stops at all (viscous alone: never_stops). s(v) is concave above
  // sqrt(4 / 38.4) = 0.32 m/s, so a one-measurement table at v_max underestimates every slower stop.
  SimVehicle veh = vehicle_with(BrakeKind::viscous, kAxle, 38.4);
  veh.brakes.push_back({0, 0.25, BrakeKind::coulomb, 2});
  veh.brakes.push_back({0, -0.25, BrakeKind::coulomb, 2});
  // The default two-measurement table is not convex: the core refuses it (A3b detected).
  const MeasuredTable two = measure_table(veh, default_table_speeds(veh));
  EXPECT_EQ(core_braking_model(veh, two.core, 1.0f, 0.0f).status, Status::braking_table_not_convex);
  // With one measurement the core accepts the table, and BM is exceeded on the straight line.
  const MeasuredTable one = measure_table(veh, equally_spaced_speeds(veh, 1));
  int violations = 0;
  double worst = 0;
  float worst_v = 0;
  for (int k = 1; k < 64; ++k) {
    const float v = static_cast<float>(2.5 * k / 64);
    const Bm3Check c = check_bm3(veh, one.core, v, 0.0f);
    ASSERT_EQ(c.core_status, Status::safe);
    violations += c.holds ? 0 : 1;
    if (c.s_ratio > worst) {
      worst = c.s_ratio;
      worst_v = v;
    }
  }
  std::printf("BM-3 negative control: viscous braking exceeds BM at %d of 63 straight speeds, worst %.4f at "
              "v = %g m/s\n",
              violations, worst, worst_v);
  EXPECT_GT(violations, 0);  // must find a violation
  EXPECT_NEAR(worst, 1.5161, 1e-4);
  EXPECT_EQ(worst_v, 0.625f);
  const GridReport g = scan(veh, 1);
  EXPECT_GT(g.violations, g.checked / 2);
}

// ---------------------------------------------------------------------------------------------
// True braking area and AV-1.

// REQ: AV-1
TEST(SweptArea, ATranslationSweepsTheHullOfStartAndEnd) {
  const SweptArea a = swept_area(demo_shape(), 1.3, 0.0);
  EXPECT_NEAR(a.lower, 0.6 * (0.7 + 1.3), 1e-7);
  EXPECT_EQ(a.lower, a.upper);
  const SweptArea back = swept_area(demo_shape(), -0.4, 0.0);
  EXPECT_NEAR(back.estimate, 0.6 * (0.7 + 0.4), 1e-7);
}

// REQ: AV-1
TEST(SweptArea, ASquareTurnedAQuarterAboutItsCentreSweepsItsCircumcircle) {
  const std::vector<Vec2> square = {{0.3f, 0.3f}, {-0.3f, 0.3f}, {-0.3f, -0.3f}, {0.3f, -0.3f}};
  const SweptArea a = swept_area(square, 0.0, kPi / 2);
  const double disc = kPi * 0.18;
  EXPECT_LE(a.lower, disc * (1 + 1e-7));
  EXPECT_GE(a.upper, disc * (1 - 1e-7));
  EXPECT_NEAR(a.estimate, disc, 1e-5 * disc);
  EXPECT_LT(a.relative_bracket(), 3e-3);
}

// REQ: AV-1
TEST(SweptArea, TheBracketContainsAPointMembershipCount) {
  // The demo AGV braking from (2.5, 1.5): the exact membership test on a 1000 x 1000 grid of cells
  // (centre samples) against the Boost.Geometry bracket and the Richardson estimate.
  const SimVehicle veh = vehicle_with(BrakeKind::coulomb, kAxle, 240);
  const StopResult r = simulate_stop(veh, 2.5, 1.5);
  const SweptArea a = swept_area(veh.shape, r.s, r.alpha);
  EXPECT_LE(a.lower, a.estimate);
  EXPECT_LE(a.estimate, a.upper);
  EXPECT_LT(a.spread, 1e-5 * a.estimate);
  const double x0 = -0.5, x1 = 1.6, y0 = -0.5, y1 = 1.6;
  const int n = 1000;
  const double hx = (x1 - x0) / n, hy = (y1 - y0) / n;
  int inside = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      inside += in_swept_set(veh.shape, r.s, r.alpha, x0 + (i + 0.5) * hx, y0 + (j + 0.5) * hy) ? 1 : 0;
    }
  }
  const double counted = inside * hx * hy;
  std::printf("swept area from (2.5, 1.5): lower %.7f, estimate %.7f, upper %.7f, cell count %.5f (%d poses)\n",
              a.lower, a.estimate, a.upper, counted, a.poses);
  // Centre sampling of 2 mm cells: measured 0.02 % off; 0.1 % allowed.
  EXPECT_NEAR(counted, a.estimate, 1e-3 * a.estimate);
  // Every pose is inside the set, and points clearly outside are not.
  for (const double lambda : {0.0, 0.3, 1.0}) {
    const double th = lambda * r.alpha, cy = r.s / r.alpha;
    for (const Vec2& p : veh.shape) {
      const double px = 0.999 * p.x + 0.001 * 0.1, py = 0.999 * p.y;  // just inside the footprint
      const double qx = std::cos(th) * px - std::sin(th) * (py - cy), qy = std::sin(th) * px + std::cos(th) * (py - cy) + cy;
      EXPECT_TRUE(in_swept_set(veh.shape, r.s, r.alpha, qx, qy));
    }
  }
  EXPECT_FALSE(in_swept_set(veh.shape, r.s, r.alpha, -0.3, 0.0));
  EXPECT_FALSE(in_swept_set(veh.shape, r.s, r.alpha, 1.5, -0.5));
}

// REQ: AV-1
TEST(SweptArea, ZoneAreaIsTheBufferedHull) {
  const SimVehicle veh = vehicle_with(BrakeKind::coulomb, kAxle, 240);
  const MeasuredTable t = measure_table(veh, default_table_speeds(veh));
  const ZoneArea z = zone_area(veh.shape, t.core, sams::VelocityBox{0, 0, 0, 0});
  ASSERT_EQ(z.status, Status::safe);
  const double q = z.radius.q;
  EXPECT_NEAR(q, 0.001 * 0.45, 1e-6);  // q_num = 0.1 % of the largest coordinate
  EXPECT_NEAR(z.area, 0.42 + 2.6 * q + kPi * q * q, 1e-7);
  const ZoneArea moving = zone_area(veh.shape, t.core, sams::VelocityBox{2, 2, 0.5, 0.5});
  ASSERT_EQ(moving.status, Status::safe);
  const StopResult r = simulate_stop(veh, 2, 0.5);
  EXPECT_GT(moving.area, swept_area(veh.shape, r.s, r.alpha).upper);  // the zone covers the sweep (BM-3 holds here)
}

// REQ: AV-1
TEST(SweptArea, TheEncoderBoxContainsTheWheelErrors) {
  const sams::VelocityBox b = encoder_box(2.0, 0.0, 0.02, 0.5);
  EXPECT_LE(b.v_min, 1.96f);
  EXPECT_GE(b.v_max, 2.04f);
  EXPECT_LE(b.w_min, -0.16f);
  EXPECT_GE(b.w_max, 0.16f);
  const sams::VelocityBox c = encoder_box(1.0, 2.0, 0.02, 0.5);  // v_l = 0.5, v_r = 1.5
  EXPECT_NEAR(c.v_min, (0.5 * 1.02 + 1.5 * 0.98) / 2 - 0.02, 1e-6 + 0.02);
  EXPECT_LE(c.w_min, (1.5 * 0.98 - 0.5 * 1.02) / 0.5);
  EXPECT_GE(c.w_max, (1.5 * 1.02 - 0.5 * 0.98) / 0.5);
}

// REQ: AV-1
TEST(AV1, TheDemoAgvStaysWithinThePaperFigures) {
  // The demo AGV (scenes/sim_demo.json) on a 11 x 7 grid (v 0..2.5 step 0.25, w 0..1.5 step 0.25);
  // sams_availability computes the full 26 x 16 grid. Every factor is >= 1 (the zone covers the
  // simulated sweep), and none grows past the paper: straight 39 / 12 / 1 %, worst 62 / 34 / 27 %,
  // buffer radius <= 16 mm at +-2 % encoder error.
  SimVehicle veh;
  ASSERT_FALSE(load_vehicle_file(std::string(SAMS_REPO_ROOT_DIR) + "/scenes/sim_demo.json", &veh));
  AvailabilitySetup setup;
  for (int i = 0; i <= 10; ++i) setup.v_grid.push_back(0.25 * i);
  for (int j = 0; j <= 6; ++j) setup.w_grid.push_back(0.25 * j);
  const nlohmann::json doc = nlohmann::json::parse(availability_json(veh, setup));
  const double straight_paper[3] = {1.39, 1.12, 1.01}, worst_paper[3] = {1.62, 1.34, 1.27};
  int k = 0;
  for (const char* m : {"1", "2", "9"}) {
    for (const auto& row : doc["factor"][m]) {
      for (const auto& f : row) EXPECT_GE(f.get<double>(), 1.0) << m;
    }
    const double straight = doc["straight"][m]["max"]["factor"], worst = doc["worst"][m]["factor"];
    std::printf("AV-1 demo AGV, %s measurement(s): straight %.1f %% (paper %.0f %%), worst %.1f %% (paper %.0f %%)\n",
                m, 100 * (straight - 1), 100 * (straight_paper[k] - 1), 100 * (worst - 1), 100 * (worst_paper[k] - 1));
    EXPECT_LE(straight, straight_paper[k]) << m;
    EXPECT_LE(worst, worst_paper[k]) << m;
    ++k;
  }
  const double q = doc["encoder"]["max_q"]["q"];
  std::printf("AV-1 demo AGV: buffer radius <= %.2f mm at +-2 %% encoder error (paper <= 16 mm)\n", 1000 * q);
  EXPECT_LE(q, 0.016);
  EXPECT_LT(doc["true_area_accuracy"]["richardson_relative_spread_max"].get<double>(), 1e-4);
}

}  // namespace
