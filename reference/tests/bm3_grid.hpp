// SPDX-License-Identifier: MIT
// BM-3 on a (v, w) grid: the simulated stop of a vehicle against the core's enclosure of BM or BM*,
// for the simulator's tests and BM*'s (one grid, so both models are judged on the same motions).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "reference/simulator.hpp"

namespace sams::sim::testing {

inline constexpr double kTestPi = 3.14159265358979323846;

inline std::vector<Vec2> demo_shape() { return {{0.45f, 0.3f}, {-0.25f, 0.3f}, {-0.25f, -0.3f}, {0.45f, -0.3f}}; }

struct BrakeSpec {
  double x, y, weight;
};

/// The SPEC §5 demo footprint (0.7 x 0.6 m, reference point 0.25 m from the back), 80 kg,
/// v_max 2.5, brakes of one kind sharing `total` by weight.
inline SimVehicle vehicle_with(BrakeKind kind, const std::vector<BrakeSpec>& layout, double total,
                        std::vector<Vec2> shape = demo_shape(), double mass = 80.0) {
  SimVehicle v;
  v.shape = std::move(shape);
  v.mass = mass;
  v.v_max = 2.5;
  double sum = 0;
  for (const auto& b : layout) sum += b.weight;
  for (const auto& b : layout) v.brakes.push_back({b.x, b.y, kind, total * b.weight / sum});
  return v;
}

inline const std::vector<BrakeSpec> kAxle = {{0, 0.25, 1}, {0, -0.25, 1}};
inline const std::vector<BrakeSpec> kAxle3to1 = {{0, 0.25, 3}, {0, -0.25, 1}};
inline const std::vector<BrakeSpec> kAxle60to40 = {{0, 0.25, 0.6}, {0, -0.25, 0.4}};
inline const std::vector<BrakeSpec> kFrontBack = {{0.3, 0, 1}, {-0.2, 0, 1}};
inline const std::vector<BrakeSpec> kCorners = {{0.4, 0.25, 1}, {0.4, -0.25, 1}, {-0.2, 0.25, 1}, {-0.2, -0.25, 1}};
inline const std::vector<BrakeSpec> kWideAxle = {{0, 0.3, 1}, {0, -0.3, 1}};
inline const std::vector<BrakeSpec> kFrontAxle = {{0.35, 0.25, 1}, {0.35, -0.25, 1}};

inline double total_for(BrakeKind k) {
  // About 3 m/s^2 at v_max for 80 kg: 240 N, 96 N s/m (proportional), 600 W (power).
  switch (k) {
    case BrakeKind::coulomb: return 240;
    case BrakeKind::proportional: return 96;
    case BrakeKind::power: return 600;
    case BrakeKind::viscous: return 38.4;
  }
  return 0;
}

inline std::vector<Vec2> round_shape() {
  std::vector<Vec2> s;
  for (int k = 0; k < 16; ++k) {
    s.push_back({static_cast<float>(0.3 * std::cos(k * kTestPi / 8)), static_cast<float>(0.3 * std::sin(k * kTestPi / 8))});
  }
  return s;
}


struct GridReport {
  int checked = 0;
  int violations = 0;
  int rejected = 0;  ///< by the core (u beyond 1.5 v_m after rounding): skipped
  double worst = 0;  ///< max of s_sim / s_BM and alpha_sim / alpha_BM
  float worst_v = 0, worst_w = 0;
  bool signs_agree = true;
  Status table_status = Status::safe;
};

/// v = 1.5 v_max i / 24 (i = -4 .. 24: reverse, standstill, spin, up to 1.5 v_max) and
/// w = 0.125 j (j = -36 .. 36), u = sqrt(v^2 + D^2 w^2) <= 1.5 v_max. The steps put exact pivots on
/// brakes at |y| = 0.25 (v / w = 0.3125 / 1.25) and 0.2, 0.3 on the grid. With Model::star the
/// table is measured on float_vehicle(veh), the vehicle the core's physics describes.
inline GridReport scan(const SimVehicle& given, int measurements, Model model = Model::paper) {
  GridReport g;
  const SimVehicle veh = model == Model::star ? float_vehicle(given) : given;
  const MeasuredTable t = measure_table(veh, equally_spaced_speeds(veh, measurements));
  EXPECT_EQ(t.status, SimStatus::ok);
  const double d = footprint_of(veh.shape).max_radius;
  g.table_status = core_braking_model(veh, t.core, 0.0f, 0.0f, model).status;
  if (g.table_status != Status::safe) return g;
  for (int i = -4; i <= 24; ++i) {
    for (int j = -36; j <= 36; ++j) {
      const float v = static_cast<float>(1.5 * veh.v_max * i / 24), w = static_cast<float>(0.125 * j);
      if (std::hypot(double{v}, d * w) > 1.5 * veh.v_max * (1 - 1e-6)) continue;
      const Bm3Check c = check_bm3(veh, t.core, v, w, {}, model);
      if (c.core_status != Status::safe) {
        ++g.rejected;
        continue;
      }
      EXPECT_EQ(c.sim_status, SimStatus::ok);
      ++g.checked;
      g.signs_agree = g.signs_agree && c.signs_agree;
      if (!c.holds) ++g.violations;
      if (c.worst_ratio() > g.worst) {
        g.worst = c.worst_ratio();
        g.worst_v = v;
        g.worst_w = w;
      }
    }
  }
  return g;
}

inline std::string describe(const GridReport& g) {
  char b[200];
  std::snprintf(b, sizeof b, "%d points, %d violations, worst stop/BM %.6f at (v, w) = (%g, %g)%s", g.checked,
                g.violations, g.worst, g.worst_v, g.worst_w, g.rejected ? " (some rejected by the core)" : "");
  return b;
}

}  // namespace sams::sim::testing
