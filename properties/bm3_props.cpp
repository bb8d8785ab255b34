// SPDX-License-Identifier: MIT
// BM-3: physics. Random vehicles of the kinds BM* admits (Coulomb, proportional, power brakes, in
// random layouts, alone and mixed, with the mass centre off the x axis and extra inertia) braked in
// the paper's §6.2 simulator (reference/simulator.hpp); their straight braking table is measured
// in the same simulator, and the bound is the float32 core's enclosure on the point box (what the
// zone is built from).
//
//  - BM3_simulatedStopNeverExceedsBmStar: the requirement (docs/requirements.md §4 BM-3): BM*
//    (docs/braking-model.md) bounds every stop. The paper's BM does not (A3a; see
//    judge/bm3_survey.hpp for the side-by-side survey and BM3Finding.* for the pinned cases).
//  - BM3_stopWithinTheModelWhenCurvedBrakingIsNoSlowerThanStraightBrakingFromU: the part of the
//    paper's BM that is a theorem. Whenever the simulated characteristic time of the motion, alpha / w (s / v
//    when straight), is at most that of straight braking from u = sqrt(v^2 + D^2 w^2) in the same
//    simulator (A3a and eq. (12) in the form BM uses them), BM must cover the stop: what remains
//    are A3b/A3c (convex interpolation, cubic extrapolation) and the core's arithmetic.
//  - BM3_viscousBrakingViolatesTheModel: the negative control. Every viscous-dominated vehicle
//    (viscous brakes plus a Coulomb floor of at most 20 % at v_max, so that it stops at all)
//    exceeds BM from a one-measurement table somewhere on the straight line below v_max, and BM*
//    refuses it (physics_brake_viscous).
//
// A failing case is written as a simulator case (vehicle file + table speeds + (v, w)) to
// corpus/regressions/properties/simulator/NAME.json (a subfolder: `sams replay` reads the
// zone-case JSON files of the folder itself, not these).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include "properties/support.hpp"
#include "reference/simulator.hpp"

namespace sams::sim {
inline void showValue(const SimVehicle& v, std::ostream& os) { os << vehicle_json(v); }
}  // namespace sams::sim

namespace {

using sams::Status;
using sams::Vec2;
using namespace sams::sim;

struct SimCase {
  SimVehicle vehicle;
  std::vector<double> speeds;  ///< table speeds (float values)
  float v = 0;
  float w = 0;
};

std::string number(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

std::string case_json(const SimCase& c, const std::string& property, const Bm3Check& r) {
  std::string out = "{\"property\": \"" + property + "\", \"vehicle\": " + vehicle_json(c.vehicle) + ", \"table_speeds\": [";
  for (std::size_t j = 0; j < c.speeds.size(); ++j) out += (j ? ", " : "") + number(c.speeds[j]);
  out += "], \"v\": " + number(c.v) + ", \"w\": " + number(c.w);
  out += ", \"stop\": [" + number(r.stop.s) + ", " + number(r.stop.alpha) + "]";
  out += ", \"bm_box\": {\"s\": [" + number(r.bm.box.s_min) + ", " + number(r.bm.box.s_max) + "], \"alpha\": [" +
         number(r.bm.box.alpha_min) + ", " + number(r.bm.box.alpha_max) + "]}";
  out += ", \"s_ratio\": " + number(r.s_ratio) + ", \"alpha_ratio\": " + number(r.alpha_ratio);
  out += ", \"replay\": \"sams simulate --vehicle FILE(vehicle) --v V --w W --table SPEEDS\"}";
  return out;
}

void keep_if_failing(bool ok, const SimCase& c, const std::string& property, const Bm3Check& r,
                     const std::string& what) {
  if (ok) return;
  const std::filesystem::path dir = sams::props::regression_folder() / "simulator";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / (property + ".json")) << case_json(c, property, r) << "\n";
  RC_FAIL(property + ": " + what + "; case kept in " + (dir / (property + ".json")).string());
}

std::string describe(const SimCase& c, const Bm3Check& r) {
  char b[320];
  std::snprintf(b, sizeof b, "(v, w) = (%.9g, %.9g): stop (%.9g, %.9g), BM up to (%.9g, %.9g): stop/BM = %.6f",
                c.v, c.w, r.stop.s, r.stop.alpha, c.v < 0 ? r.bm.box.s_min : r.bm.box.s_max,
                c.w < 0 ? r.bm.box.alpha_min : r.bm.box.alpha_max, r.worst_ratio());
  return std::string(b) + " with " + vehicle_json(c.vehicle);
}

/// A footprint with positive area: a convex polygon or an offset rectangle (reference point near
/// an edge or outside), 5 cm to 50 m.
rc::Gen<std::vector<Vec2>> footprint() {
  return rc::gen::suchThat(
      rc::gen::weightedOneOf<std::vector<Vec2>>({{3, sams::gen::convex_polygon()}, {2, sams::gen::offset_rectangle()}}),
      [](const std::vector<Vec2>& s) {
        const Footprint fp = footprint_of(s);
        return fp.area > 1e-6 * fp.max_radius * fp.max_radius;
      });
}

/// Brakes of the allowed kinds anywhere in the footprint's bounding box, sharing a deceleration of
/// 0.5 - 10 m/s^2 at v_max (each kind's c set for its share at v_max).
rc::Gen<SimVehicle> allowed_vehicle() {
  return rc::gen::exec([] {
    SimVehicle v;
    v.shape = *footprint();
    v.mass = *sams::gen::log_uniform(1.0f, 10000.0f);
    v.v_max = static_cast<float>(*sams::gen::log_uniform(0.2f, 15.0f));
    const Footprint fp = footprint_of(v.shape);
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const auto& p : fp.hull) {
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    }
    const double a = *sams::gen::log_uniform(0.5f, 10.0f);
    const int n = *sams::gen::in_range(1, 5);
    const bool one_kind = *rc::gen::arbitrary<bool>();
    const int kind0 = *sams::gen::in_range(0, 3);
    std::vector<double> share;
    for (int i = 0; i < n; ++i) share.push_back(*sams::gen::uniform(0.05f, 1.0f));
    double total = 0;
    for (const double s : share) total += s;
    for (int i = 0; i < n; ++i) {
      Brake b;
      b.x = x0 + (x1 - x0) * *sams::gen::uniform(0.0f, 1.0f);
      b.y = y0 + (y1 - y0) * *sams::gen::uniform(0.0f, 1.0f);
      b.kind = static_cast<BrakeKind>(one_kind ? kind0 : *sams::gen::in_range(0, 3));
      const double force = v.mass * a * share[static_cast<std::size_t>(i)] / total;  // at v_max
      b.c = b.kind == BrakeKind::coulomb ? force : b.kind == BrakeKind::proportional ? force / v.v_max : force * v.v_max;
      v.brakes.push_back(b);
    }
    if (*sams::gen::in_range(0, 3) == 0) {
      // The mass centre off the x axis (a payload), and up to 50 % more inertia about it.
      v.explicit_moments = true;
      v.cx = fp.cx + (x1 - x0) * *sams::gen::uniform(-0.2f, 0.2f);
      v.cy = fp.cy + (y1 - y0) * *sams::gen::uniform(-0.2f, 0.2f);
      const double about_centre = fp.inertia_about(v.mass, fp.cx, fp.cy) * *sams::gen::uniform(0.8f, 1.5f);
      v.inertia = about_centre + v.mass * (v.cx * v.cx + v.cy * v.cy);
    }
    return v;
  });
}

/// Table speeds: j v_max / m for m in {1, 2, 3, 9}, or 2 - 6 random speeds ending at v_max.
rc::Gen<std::vector<double>> table_speeds(const SimVehicle& v) {
  return rc::gen::exec([v] {
    if (*sams::gen::in_range(0, 4) > 0) {
      const int m = *rc::gen::elementOf(std::vector<int>{1, 2, 3, 9});
      return equally_spaced_speeds(v, m);
    }
    std::vector<double> s;
    const int m = *sams::gen::in_range(2, 7);
    for (int j = 0; j < m - 1; ++j) s.push_back(static_cast<float>(v.v_max * *sams::gen::uniform(0.05f, 0.95f)));
    s.push_back(static_cast<float>(v.v_max));
    std::sort(s.begin(), s.end());
    s.erase(std::unique(s.begin(), s.end()), s.end());
    return s;
  });
}

/// (v, w) with u = sqrt(v^2 + D^2 w^2) <= 1.5 v_max: straight, spin, general (any direction,
/// reverse included), often at a table speed (where BM has no interpolation slack) and sometimes
/// turning about a brake (v / w = b_y).
rc::Gen<std::pair<float, float>> motion(const SimVehicle& veh, const std::vector<double>& speeds) {
  return rc::gen::exec([veh, speeds] {
    const double d = footprint_of(veh.shape).max_radius;
    const double u = *sams::gen::in_range(0, 3) == 0
                         ? *rc::gen::elementOf(speeds)
                         : 1.5 * veh.v_max * (1 - 1e-5) * *sams::gen::uniform(0.0f, 1.0f);
    const int kind = *sams::gen::in_range(0, 8);
    if (kind == 0) return std::pair<float, float>{static_cast<float>(*rc::gen::elementOf(std::vector<double>{1, -1}) * u), 0.0f};
    if (kind == 1) return std::pair<float, float>{0.0f, static_cast<float>(*rc::gen::elementOf(std::vector<double>{1, -1}) * u / d)};
    if (kind == 2) {
      // Pivot about a brake: v / w = b_y, u = |w| sqrt(b_y^2 + D^2).
      const Brake& b = *rc::gen::elementOf(veh.brakes);
      const double w = u / std::sqrt(b.y * b.y + d * d) * *rc::gen::elementOf(std::vector<double>{1, -1});
      return std::pair<float, float>{static_cast<float>(b.y * w), static_cast<float>(w)};
    }
    const double theta = *sams::gen::uniform(0.0f, 6.2831853f);
    return std::pair<float, float>{static_cast<float>(u * std::cos(theta)), static_cast<float>(u * std::sin(theta) / d)};
  });
}

struct Drawn {
  SimCase c;
  MeasuredTable table;
};

Drawn draw_allowed() {
  Drawn d;
  d.c.vehicle = *allowed_vehicle();
  d.c.speeds = *table_speeds(d.c.vehicle);
  const auto [v, w] = *motion(d.c.vehicle, d.c.speeds);
  d.c.v = v;
  d.c.w = w;
  d.table = measure_table(d.c.vehicle, d.c.speeds);
  return d;
}

void classify(const Drawn& d) {
  bool kinds[3] = {false, false, false};
  for (const Brake& b : d.c.vehicle.brakes) kinds[static_cast<int>(b.kind)] = true;
  RC_CLASSIFY(kinds[0], "coulomb");
  RC_CLASSIFY(kinds[1], "proportional");
  RC_CLASSIFY(kinds[2], "power");
  RC_CLASSIFY(d.c.w == 0, "straight");
  RC_CLASSIFY(d.c.v == 0, "spin");
  RC_CLASSIFY(d.c.v < 0, "reverse");
}

}  // namespace

// REQ: BM-3
RC_GTEST_PROP(BM3, simulatedStopNeverExceedsBmStar, ()) {
  Drawn d = draw_allowed();
  d.c.vehicle = float_vehicle(d.c.vehicle);  // the numbers the core's physics holds
  d.table = measure_table(d.c.vehicle, d.c.speeds);
  classify(d);
  RC_CLASSIFY(d.c.vehicle.cy != 0, "mass centre off the x axis");
  RC_ASSERT(d.table.status == SimStatus::ok);  // allowed kinds always stop
  const Bm3Check r = check_bm3(d.c.vehicle, d.table.core, d.c.v, d.c.w, {}, Model::star);
  // u* beyond 1.5 v_m after float rounding, or a layout BM* refuses (rho above 1000: brakes of a
  // kind next to one point of the y axis): outside the domain.
  RC_CLASSIFY(r.core_status == Status::physics_dissipation_ratio_too_large, "refused: rho above 1000");
  RC_PRE(r.core_status == Status::safe);
  RC_ASSERT(r.sim_status == SimStatus::ok);
  keep_if_failing(r.holds, d.c, "BM3_simulatedStopNeverExceedsBmStar", r,
                  "the simulated stop exceeds BM*: " + describe(d.c, r));
}

// REQ: BM-3
RC_GTEST_PROP(BM3, stopWithinTheModelWhenCurvedBrakingIsNoSlowerThanStraightBrakingFromU, ()) {
  const Drawn d = draw_allowed();
  classify(d);
  RC_ASSERT(d.table.status == SimStatus::ok);
  const Bm3Check r = check_bm3(d.c.vehicle, d.table.core, d.c.v, d.c.w);
  RC_PRE(r.core_status == Status::safe);
  RC_ASSERT(r.sim_status == SimStatus::ok);
  const double dmax = footprint_of(d.c.vehicle.shape).max_radius;
  const double u = std::hypot(double{d.c.v}, dmax * double{d.c.w});
  RC_PRE(u > 0);
  const double tau = d.c.w != 0 ? r.stop.alpha / d.c.w : r.stop.s / d.c.v;
  const StopResult straight = simulate_stop(d.c.vehicle, u, 0);
  RC_ASSERT(straight.status == SimStatus::ok);
  const bool a3a_as_bm_needs = tau <= straight.s / u;
  RC_CLASSIFY(a3a_as_bm_needs, "curved braking no slower than straight from u (checked)");
  RC_CLASSIFY(!a3a_as_bm_needs, "A3a fails for this motion (BM3_simulatedStopNever... territory)");
  RC_CLASSIFY(!r.holds, "BM exceeded");
  if (a3a_as_bm_needs) {
    keep_if_failing(r.holds, d.c, "BM3_stopWithinTheModelWhenCurvedBrakingIsNoSlowerThanStraightBrakingFromU", r,
                    "BM misses a stop that A3a does not excuse (tau " + std::to_string(tau) + " <= " +
                        std::to_string(straight.s / u) + "): " + describe(d.c, r));
  }
}

// REQ: BM-3
RC_GTEST_PROP(BM3, viscousBrakingViolatesTheModel, ()) {
  SimCase c;
  c.vehicle = *allowed_vehicle();
  c.vehicle.v_max = std::min(c.vehicle.v_max, 10.0);
  // Replace the brakes by viscous ones with the same positions and deceleration at v_max, plus a
  // Coulomb floor of 0.5 - 20 % at v_max (so that the vehicle stops: viscous alone never does).
  const double floor = *sams::gen::log_uniform(0.005f, 0.2f);
  std::vector<Brake> brakes;
  for (const Brake& b : c.vehicle.brakes) {
    const double force = brake_force(b, c.vehicle.v_max);
    brakes.push_back({b.x, b.y, BrakeKind::viscous, force / (c.vehicle.v_max * c.vehicle.v_max)});
    brakes.push_back({b.x, b.y, BrakeKind::coulomb, floor * force});
  }
  c.vehicle.brakes = brakes;
  c.speeds = equally_spaced_speeds(c.vehicle, 1);
  const MeasuredTable one = measure_table(c.vehicle, c.speeds);
  RC_ASSERT(one.status == SimStatus::ok);
  const MeasuredTable two = measure_table(c.vehicle, default_table_speeds(c.vehicle));
  RC_CLASSIFY(core_braking_model(c.vehicle, two.core, 0.0f, 0.0f).status == Status::braking_table_not_convex,
              "two-measurement table rejected as not convex");
  bool found = false;
  Bm3Check last;
  for (int k = 1; k < 64 && !found; ++k) {
    c.v = static_cast<float>(c.vehicle.v_max * k / 64);
    c.w = 0;
    last = check_bm3(c.vehicle, one.core, c.v, c.w);
    RC_ASSERT(last.core_status == Status::safe);
    found = !last.holds;
  }
  keep_if_failing(found, c, "BM3_viscousBrakingViolatesTheModel", last,
                  "no violation found for a viscous-dominated vehicle on 63 straight speeds");
  const Bm3Check star = check_bm3(c.vehicle, one.core, c.v, c.w, {}, Model::star);
  RC_ASSERT(star.core_status == Status::physics_brake_viscous);  // BM* refuses what A3b excludes
}
