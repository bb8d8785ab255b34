// SPDX-License-Identifier: MIT
// BM* (docs/braking-model.md): its closed forms, its sector bounds, its step 1* enclosure, what it
// costs where the paper was right, and BM-3 under BM* for every layout the simulator's tests
// know, the paper model's counterexamples included.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reference/simulator.hpp"
#include "reference/tests/bm3_grid.hpp"
#include "sams/braking_model.hpp"
#include "sams/vehicle.hpp"
#include "scenes/demo_vehicle.hpp"

namespace {

using namespace sams;
using namespace sams::sim;
using namespace sams::sim::testing;

/// A prepared core vehicle for `veh` (its float_vehicle) with its measured table.
struct Prepared {
  SimVehicle veh;
  MeasuredTable table;
  CorePhysics physics;
  std::unique_ptr<Vehicle> star = std::make_unique<Vehicle>();
  std::unique_ptr<Vehicle> paper = std::make_unique<Vehicle>();
  Status status = Status::safe;
};

Prepared prepare(const SimVehicle& given, int measurements = 2, float latency = 0.0f) {
  Prepared p;
  p.veh = float_vehicle(given);
  p.table = measure_table(p.veh, equally_spaced_speeds(p.veh, measurements));
  p.physics = core_physics(p.veh);
  VehicleConfig c;
  c.shape = p.veh.shape;
  c.braking = p.table.core;
  c.latency = latency;
  if ((p.status = prepare_vehicle(c, p.paper.get())) != Status::safe) return p;
  c.has_physics = true;
  c.physics = p.physics.config();
  p.status = prepare_vehicle(c, p.star.get());
  return p;
}

double rho_at(const Vehicle& v, double vv, double w) { return detail::dissipation_ratio(v.physics, vv, w); }

// REQ: BM-3
TEST(BmStar, StraightMotionIsThePapersModel) {
  for (const BrakeKind k : {BrakeKind::coulomb, BrakeKind::proportional, BrakeKind::power}) {
    const Prepared p = prepare(vehicle_with(k, kAxle3to1, total_for(k)));
    ASSERT_EQ(p.status, Status::safe);
    for (const float v : {-0.3f, 0.5f, 1.25f, 2.5f, 3.7f}) {
      BrakingConfig a;
      BrakingConfig b;
      ASSERT_EQ(braking_model(*p.star, v, 0.0f, &a), Status::safe);
      ASSERT_EQ(braking_model(*p.paper, v, 0.0f, &b), Status::safe);
      EXPECT_NEAR(a.s, b.s, 2e-7 * std::fabs(b.s)) << v;
      EXPECT_EQ(a.alpha, 0.0f);
      EXPECT_NEAR(rho_at(*p.star, v, 0.0), 1.0, 1e-15);
    }
  }
}

// REQ: BM-3
TEST(BmStar, SpinRatiosAreTheClosedForms) {
  // A spin with brakes at (0, +-b): Coulomb rho = sqrt(J/m) / b, proportional (J/m) / b^2 (the
  // 1.29333 of BM3Finding.A3a_ProportionalBrakesInsideTheRadiusOfGyrationSpinTooFar), power 1.
  const Footprint fp = footprint_of(demo_shape());
  const double j_per_m = fp.mean_xx + fp.mean_yy;
  const Prepared c = prepare(vehicle_with(BrakeKind::coulomb, kAxle, 240));
  const Prepared q = prepare(vehicle_with(BrakeKind::proportional, kAxle, 96));
  const Prepared w = prepare(vehicle_with(BrakeKind::power, kAxle, 600));
  EXPECT_NEAR(rho_at(*c.star, 0, 1.5), std::sqrt(j_per_m) / 0.25, 1e-6);
  EXPECT_NEAR(rho_at(*q.star, 0, -2.0), j_per_m / 0.0625, 1e-6);
  EXPECT_NEAR(rho_at(*w.star, 0, 3.0), 1.0, 1e-12);
  // A pivot about one of two equal power brakes: the other one brakes alone.
  EXPECT_NEAR(rho_at(*w.star, 0.25 * 2.0, 2.0), 2.0, 1e-12);
  EXPECT_NEAR(rho_at(*w.star, 0.25 * 2.0 * (1 + 1e-6), 2.0), 1.0, 1e-12);
}

// REQ: BM-3
TEST(BmStar, SectorBoundsEncloseTheRatioAndAreTightNearStraightMotion) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-kTestPi, kTestPi);
  const std::vector<SimVehicle> layouts = {
      vehicle_with(BrakeKind::coulomb, kAxle, 240), vehicle_with(BrakeKind::coulomb, kAxle3to1, 240),
      vehicle_with(BrakeKind::proportional, kAxle, 96), vehicle_with(BrakeKind::power, kAxle3to1, 600),
      vehicle_with(BrakeKind::coulomb, kCorners, 240, round_shape())};
  for (std::size_t l = 0; l < layouts.size(); ++l) {
    const Prepared p = prepare(layouts[l]);
    ASSERT_EQ(p.status, Status::safe) << l;
    const PreparedPhysics& ph = p.star->physics;
    std::vector<double> sup(kBmStarSectors, 0.0);
    for (int n = 0; n < 20000; ++n) {
      const double t = angle(rng);
      const double a = std::cos(t);
      const double b = std::sin(t);
      const double v = a;
      const double w = b / ph.scale;
      // The diamond angle's sector, as braking_star_impl.hpp assigns it.
      const int q = b >= 0 ? (a > 0 ? 0 : 1) : (a < 0 ? 2 : 3);
      const double tt = (q % 2 == 0 ? std::fabs(b) : std::fabs(a)) / (std::fabs(a) + std::fabs(b));
      const int k = q * (kBmStarSectors / 4) + std::min(kBmStarSectors / 4 - 1, static_cast<int>(tt * (kBmStarSectors / 4)));
      const double rho = rho_at(*p.star, v, w);
      EXPECT_LE(rho, ph.rho_hi[static_cast<std::size_t>(k)]) << l << " sector " << k;
      EXPECT_GE(rho, ph.rho_lo[static_cast<std::size_t>(k)]) << l << " sector " << k;
      sup[static_cast<std::size_t>(k)] = std::max(sup[static_cast<std::size_t>(k)], rho);
    }
    if (l == 0) {
      // Coulomb on the symmetric axle: the sectors next to straight motion overestimate rho by
      // less than 1e-3 (the tangent bound is second order in the sector's width).
      for (const int k : {0, kBmStarSectors - 1, kBmStarSectors / 2 - 1, kBmStarSectors / 2}) {
        const double excess = ph.rho_hi[static_cast<std::size_t>(k)] / sup[static_cast<std::size_t>(k)] - 1;
        std::printf("BM* sector %d: rho_hi %.7f, sampled sup %.7f (excess %.2e)\n", k,
                    double{ph.rho_hi[static_cast<std::size_t>(k)]}, sup[static_cast<std::size_t>(k)], excess);
        EXPECT_LT(excess, 1e-3) << k;
      }
    }
  }
}

// REQ: BM-2
TEST(BmStar, StepOneStarEnclosesBmStarOverTheVelocityBox) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  SimVehicle off = vehicle_with(BrakeKind::coulomb, kAxle3to1, 240,
                                {{0.45f, 0.2f}, {-0.25f, 0.2f}, {-0.25f, -0.4f}, {0.45f, -0.4f}});
  off.brakes.push_back({0.3, 0.1, BrakeKind::power, 300});
  off.brakes.push_back({-0.2, -0.2, BrakeKind::proportional, 40});
  off.brakes.push_back({-0.2, 0.2, BrakeKind::proportional, 20});
  const Prepared p = prepare(off, 3, 0.1f);
  ASSERT_EQ(p.status, Status::safe);
  int boxes = 0;
  for (int n = 0; n < 400; ++n) {
    const float v0 = static_cast<float>(-1.0 + 4.0 * unit(rng));
    const float v1 = static_cast<float>(v0 + (n % 2 ? 0.2 : 2.0) * unit(rng));
    const float w0 = static_cast<float>(-3.0 + 6.0 * unit(rng));
    const float w1 = static_cast<float>(w0 + (n % 3 ? 0.3 : 3.0) * unit(rng));
    BrakingBox box;
    if (braking_model_interval(*p.star, VelocityBox{v0, v1, w0, w1}, &box) != Status::safe) continue;
    ++boxes;
    for (int k = 0; k < 60; ++k) {
      const double v = v0 + (double{v1} - v0) * (k < 4 ? k % 2 : unit(rng));
      const double w = w0 + (double{w1} - w0) * (k < 4 ? k / 2 : unit(rng));
      double u = 0;
      const double time = detail::star_time(*p.star, v, w, &u) + 0.1f;
      EXPECT_LE(box.s_min, time * v) << v << " " << w;
      EXPECT_GE(box.s_max, time * v) << v << " " << w;
      EXPECT_LE(box.alpha_min, time * w) << v << " " << w;
      EXPECT_GE(box.alpha_max, time * w) << v << " " << w;
    }
  }
  EXPECT_GT(boxes, 200);
}

// REQ: BM-3
TEST(BmStar, WhereA3aHoldsItsBoxLiesInsideThePapersBox) {
  // Power brakes dissipate sum c whatever the motion, and with no brake on the y axis none can
  // stand still: A3a holds exactly. The default mass centre (0.1, 0) lies on the x axis and
  // J <= m D^2. So BM* <= BM for every box.
  const Prepared p = prepare(vehicle_with(BrakeKind::power, kCorners, 600), 2, 0.1f);
  ASSERT_EQ(p.status, Status::safe);
  int compared = 0;
  double worst = 0;
  double worst_ulps = -1e30;
  for (float v0 = -1.0f; v0 <= 2.5f; v0 += 0.25f) {
    for (float w0 = -3.0f; w0 <= 3.0f; w0 += 0.375f) {
      for (const float dv : {0.0f, 0.1f, 1.0f}) {
        for (const float dw : {0.0f, 0.2f, 1.5f}) {
          BrakingBox a;
          BrakingBox b;
          const VelocityBox box{v0, v0 + dv, w0, w0 + dw};
          if (braking_model_interval(*p.paper, box, &b) != Status::safe) continue;
          ASSERT_EQ(braking_model_interval(*p.star, box, &a), Status::safe);
          ++compared;
          // Inside together with standstill (the zone sweeps every arc from it): each side's
          // reach from 0 is at most BM's, up to the two enclosures' outward rounding (counted
          // in float ulps: on straight motion BM* and BM are the same number, rounded twice).
          const auto ulps = [](float star, float paper) -> double {
            return (std::fabs(star) - std::fabs(paper)) / std::fabs(std::nextafter(paper, 2 * paper) - paper);
          };
          worst_ulps = std::max({worst_ulps, ulps(std::min(a.s_min, 0.0f), std::min(b.s_min, 0.0f)),
                                 ulps(std::max(a.s_max, 0.0f), std::max(b.s_max, 0.0f)),
                                 ulps(std::min(a.alpha_min, 0.0f), std::min(b.alpha_min, 0.0f)),
                                 ulps(std::max(a.alpha_max, 0.0f), std::max(b.alpha_max, 0.0f))});
          worst = std::max({worst, double{a.s_max} / std::max(1e-9, double{b.s_max}), double{a.alpha_max} / std::max(1e-9, double{b.alpha_max})});
        }
      }
    }
  }
  std::printf("BM* inside BM (power, four corners): %d boxes, largest reach of BM* beyond BM %.3g float ulps, "
              "largest ratio %.6f\n", compared, worst_ulps, worst);
  EXPECT_LE(worst_ulps, 2.0);
  EXPECT_GT(compared, 1000);
}

// REQ: BM-3
TEST(BmStar, ViscousBrakesAndStandStillLayoutsAreRefused) {
  Prepared p = prepare(vehicle_with(BrakeKind::viscous, kAxle, 38.4));
  // The table of viscous braking alone cannot be measured (never stops); build the config by hand.
  const std::vector<BrakingMeasurement> table = {{1.25f, 0.3f}, {2.5f, 1.05f}};
  VehicleConfig c;
  const std::vector<Vec2> shape = demo_shape();
  c.shape = shape;
  c.braking = table;
  c.has_physics = true;
  std::vector<sams::Brake> brakes = {{{0, 0.25f}, BrakeKind::viscous, 10}, {{0, -0.25f}, BrakeKind::coulomb, 10}};
  c.physics.mass = 80;
  c.physics.brakes = brakes;
  c.physics.inertia = 7;
  c.physics.centroid = {0.1f, 0};
  Diagnostic d;
  // The span must follow the vector, which reallocates as the cases change it.
  const auto check = [&] {
    c.physics.brakes = brakes;
    return validate_vehicle(c, &d);
  };
  EXPECT_EQ(check(), Status::physics_brake_viscous);
  EXPECT_EQ(d.index, 0);
  // One Coulomb brake on the y axis: a pivot about it dissipates nothing.
  brakes = {{{0, 0.25f}, BrakeKind::coulomb, 10}};
  EXPECT_EQ(check(), Status::physics_dissipation_ratio_too_large);
  // Off the y axis it can never be the centre of rotation: accepted.
  brakes = {{{0.1f, 0.25f}, BrakeKind::coulomb, 10}};
  EXPECT_EQ(check(), Status::safe);
  // Two power brakes at one point of the y axis: a pivot about it; one elsewhere saves it.
  brakes = {{{0, 0.2f}, BrakeKind::power, 10}, {{0, 0.2f}, BrakeKind::power, 10}};
  EXPECT_EQ(check(), Status::physics_dissipation_ratio_too_large);
  brakes.push_back({{0, -0.2f}, BrakeKind::power, 10});
  EXPECT_EQ(check(), Status::safe);
  c.physics.inertia = 80 * 0.01f;  // = m |g|^2: no inertia about the mass centre
  EXPECT_EQ(check(), Status::physics_inertia_out_of_range);
  c.physics.inertia = 7;
  c.physics.mass = 0;
  EXPECT_EQ(check(), Status::physics_mass_out_of_range);
  c.physics.mass = 80;
  brakes[1].c = 0;
  EXPECT_EQ(check(), Status::physics_brake_coefficient_out_of_range);
  brakes[1].c = 10;
  brakes[2].at.x = 101;
  EXPECT_EQ(check(), Status::physics_coordinate_out_of_range);
  brakes[2].at.x = 0;
  brakes[2].kind = static_cast<BrakeKind>(7);
  EXPECT_EQ(check(), Status::physics_brake_kind_invalid);
  brakes.assign(17, {{0.1f, 0.1f}, BrakeKind::coulomb, 1});
  EXPECT_EQ(check(), Status::physics_brakes_too_many);
  brakes.clear();
  EXPECT_EQ(check(), Status::physics_brakes_empty);
  (void)p;
}

// REQ: BM-3
TEST(BmStar, TheDemoVehiclesMomentsAreItsFootprints) {
  // scenes/demo.json gives inertia and centroid explicitly (its generator cannot integrate the
  // footprint); they must be the uniform-density moments the file reader would default to: the
  // centroid to float, the inertia rounded up to float.
  const sams::scenes::DemoVehicle demo;
  ASSERT_TRUE(demo.has_physics);
  const Footprint fp = footprint_of(demo.shape);
  // The file writes the nominal decimals (0.1, 6.4666667); the float footprint's own moments
  // differ from them by the rounding of its coordinates (0.45 is 0.449999988f).
  EXPECT_NEAR(demo.centroid.x, fp.cx, 2e-8);
  EXPECT_NEAR(demo.centroid.y, fp.cy, 2e-8);
  const double j = fp.inertia_about(demo.mass, 0, 0);
  EXPECT_NEAR(double{demo.inertia}, j, 2e-7 * j);
  Vehicle v;
  EXPECT_EQ(prepare_vehicle(demo.config(), &v), Status::safe);
  EXPECT_TRUE(v.uses_physics);
}

// ---------------------------------------------------------------------------------------------
// BM-3 under BM*: every layout of the simulator's tests, the paper model's counterexamples too.

struct Layout {
  const char* name;
  SimVehicle veh;
  double paper_worst;  ///< the paper model's worst grid ratio (> 1: a BM3Finding)
};

std::vector<Layout> layouts() {
  std::vector<Layout> l;
  l.push_back({"coulomb axle", vehicle_with(BrakeKind::coulomb, kAxle, 240), 0});
  l.push_back({"coulomb corners", vehicle_with(BrakeKind::coulomb, kCorners, 240), 0});
  l.push_back({"power axle", vehicle_with(BrakeKind::power, kAxle, 600), 0});
  l.push_back({"proportional wide axle", vehicle_with(BrakeKind::proportional, kWideAxle, 96), 0});
  l.push_back({"FINDING proportional axle", vehicle_with(BrakeKind::proportional, kAxle, 96), 1.29});
  l.push_back({"FINDING proportional front/back", vehicle_with(BrakeKind::proportional, kFrontBack, 96), 1.24});
  l.push_back({"FINDING coulomb axle 3:1", vehicle_with(BrakeKind::coulomb, kAxle3to1, 240), 1.84});
  l.push_back({"FINDING coulomb axle 60/40", vehicle_with(BrakeKind::coulomb, kAxle60to40, 240), 1.16});
  l.push_back({"FINDING power axle 3:1", vehicle_with(BrakeKind::power, kAxle3to1, 600), 1.6});
  l.push_back({"FINDING proportional axle 3:1", vehicle_with(BrakeKind::proportional, kAxle3to1, 96), 2.3});
  l.push_back({"FINDING coulomb round robot", vehicle_with(BrakeKind::coulomb, {{0, 0.2, 1}, {0, -0.2, 1}}, 240, round_shape()), 1.15});
  l.push_back({"FINDING power centroid y = -0.1",
               vehicle_with(BrakeKind::power, kAxle, 600, {{0.45f, 0.2f}, {-0.25f, 0.2f}, {-0.25f, -0.4f}, {0.45f, -0.4f}}), 1.0});
  SimVehicle mix = vehicle_with(BrakeKind::coulomb, kAxle3to1, 160);
  mix.brakes.push_back({0.35, 0.2, BrakeKind::proportional, 30});
  mix.brakes.push_back({-0.2, -0.25, BrakeKind::power, 200});
  l.push_back({"mix coulomb 3:1 + proportional + power", mix, 0});
  return l;
}

// REQ: BM-3
TEST(BM3Star, EveryLayoutIsBoundedByBmStarOnTheGrid) {
  for (const Layout& l : layouts()) {
    for (const int m : {1, 2, 9}) {
      const GridReport star = scan(l.veh, m, Model::star);
      ASSERT_EQ(star.table_status, Status::safe) << l.name;
      EXPECT_GT(star.checked, 600) << l.name;
      EXPECT_EQ(star.violations, 0) << l.name << ", " << m << " measurements: " << describe(star);
      EXPECT_TRUE(star.signs_agree) << l.name;
      std::printf("BM-3 under BM* %s, %d measurement(s): %s\n", l.name, m, describe(star).c_str());
      if (m == 2 && l.paper_worst > 1) {
        const GridReport paper = scan(l.veh, m, Model::paper);
        std::printf("        under the paper's BM: %s\n", describe(paper).c_str());
        EXPECT_GT(paper.violations, 0) << l.name;  // the counterexample still is one for BM
      }
    }
  }
}

// REQ: BM-3
TEST(BM3Star, ThePapersPropertyCounterexampleIsBounded) {
  // corpus/regressions/properties/simulator/BM3_paper_model_counterexample.json: the shrunk case
  // of the random-layout property under the paper's BM (two Coulomb brakes at one point near the
  // origin, a spin). Under BM* its stop is bounded; under BM it still is not.
  std::ifstream in(std::string(SAMS_REPO_ROOT_DIR) +
                   "/corpus/regressions/properties/simulator/BM3_paper_model_counterexample.json");
  ASSERT_TRUE(in.good());
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json j = nlohmann::json::parse(text.str());
  SimVehicle veh;
  ASSERT_FALSE(parse_vehicle_json(j["vehicle"].dump(), "counterexample", &veh));
  const std::vector<double> speeds = j["table_speeds"].get<std::vector<double>>();
  const float v = j["v"].get<float>();
  const float w = j["w"].get<float>();
  const MeasuredTable paper_table = measure_table(veh, speeds);
  const Bm3Check paper = check_bm3(veh, paper_table.core, v, w);
  EXPECT_FALSE(paper.holds);
  const SimVehicle f = float_vehicle(veh);
  const MeasuredTable table = measure_table(f, speeds);
  const Bm3Check star = check_bm3(f, table.core, v, w, {}, Model::star);
  ASSERT_EQ(star.core_status, Status::safe);
  EXPECT_TRUE(star.holds) << star.worst_ratio();
  std::printf("BM-3 property counterexample: stop / BM = %.6f, stop / BM* = %.6f\n", paper.worst_ratio(),
              star.worst_ratio());
}

}  // namespace
