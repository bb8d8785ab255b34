// SPDX-License-Identifier: MIT
#include "judge/bm3_survey.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "reference/simulator.hpp"
#include "sams/types.hpp"

namespace sams::judge {
namespace {

using sim::BrakeKind;

struct Rng {
  std::mt19937_64 engine;
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(engine); }
  double log_uniform(double a, double b) { return std::exp(uniform(std::log(a), std::log(b))); }
  int in_range(int a, int b) { return std::uniform_int_distribution<int>(a, b - 1)(engine); }
};

/// A rectangle length x width with the reference point at fraction `back` of the length from its
/// rear and `side` of the width from its right.
std::vector<Vec2> rectangle(double length, double width, double back, double side) {
  const auto f = [](double x) { return static_cast<float>(x); };
  const double x0 = -back * length, x1 = (1 - back) * length, y0 = -side * width, y1 = (1 - side) * width;
  return {{f(x1), f(y1)}, {f(x0), f(y1)}, {f(x0), f(y0)}, {f(x1), f(y0)}};
}

BrakeKind kind_of(const std::string& kind, Rng& rng) {
  if (kind == "coulomb") return BrakeKind::coulomb;
  if (kind == "proportional") return BrakeKind::proportional;
  if (kind == "power") return BrakeKind::power;
  if (kind == "viscous (control)") return BrakeKind::viscous;
  return static_cast<BrakeKind>(rng.in_range(0, 3));
}

/// c of a brake that gives `force` N at speed v_max.
double coefficient(BrakeKind k, double force, double v_max) {
  switch (k) {
    case BrakeKind::coulomb: return force;
    case BrakeKind::proportional: return force / v_max;
    case BrakeKind::power: return force * v_max;
    case BrakeKind::viscous: return force / (v_max * v_max);
  }
  return force;
}

sim::SimVehicle draw(const std::string& kind, const std::string& layout, Rng& rng) {
  sim::SimVehicle v;
  const double length = rng.log_uniform(0.3, 3.0);
  const double width = length * rng.uniform(0.4, 1.0);
  const bool off = layout == "off-centre mass";
  v.shape = rectangle(length, width, rng.uniform(0.1, 0.6), off ? rng.uniform(0.15, 0.85) : 0.5);
  v.mass = rng.log_uniform(10, 5000);
  v.v_max = rng.log_uniform(0.5, 8.0);
  const double decel = rng.log_uniform(0.5, 8.0);
  const double track = width * rng.uniform(0.2, 0.5);
  std::vector<std::pair<double, double>> at;
  std::vector<double> share;
  if (layout == "symmetric axle") {
    const double x = length * rng.uniform(-0.2, 0.3);
    at = {{x, track}, {x, -track}};
    share = {1, 1};
  } else if (layout == "asymmetric axle") {
    at = {{0, track}, {0, -track}};
    share = {1, rng.uniform(0.1, 1.0)};
  } else {
    const int n = rng.in_range(2, 7);
    for (int i = 0; i < n; ++i) {
      at.push_back({length * rng.uniform(-0.4, 0.6), width * rng.uniform(-0.5, 0.5)});
      share.push_back(rng.uniform(0.05, 1.0));
    }
  }
  double total = 0;
  for (const double s : share) total += s;
  for (std::size_t i = 0; i < at.size(); ++i) {
    const BrakeKind k = kind_of(kind, rng);
    v.brakes.push_back({at[i].first, at[i].second, k, coefficient(k, v.mass * decel * share[i] / total, v.v_max)});
  }
  if (kind == "viscous (control)") {
    for (std::size_t i = 0; i < at.size(); ++i) {  // a Coulomb floor so that it stops at all
      v.brakes.push_back({at[i].first, at[i].second, BrakeKind::coulomb, 0.05 * v.mass * decel * share[i] / total});
    }
  }
  if (off) {  // a mass centre off the x axis, with a payload's extra inertia
    const sim::Footprint fp = sim::footprint_of(v.shape);
    v.explicit_moments = true;
    v.cx = fp.cx;
    v.cy = fp.cy + width * rng.uniform(-0.15, 0.15);
    v.inertia = fp.inertia_about(v.mass, 0, 0) * rng.uniform(0.9, 1.4) + v.mass * (v.cy * v.cy - fp.cy * fp.cy);
  }
  return v;
}

/// Motions of the domain of `veh`: general directions, straight, spins, pivots about a brake.
std::pair<float, float> motion(const sim::SimVehicle& veh, Rng& rng) {
  const double d = sim::footprint_of(veh.shape).max_radius;
  const double u = 1.2 * veh.v_max * rng.uniform(0.02, 1.0);  // below 1.5 v_max also for u* >= u
  const int k = rng.in_range(0, 6);
  if (k == 0) return {static_cast<float>(u * (rng.in_range(0, 2) ? 1 : -1)), 0.0f};
  if (k == 1) return {0.0f, static_cast<float>(u / d * (rng.in_range(0, 2) ? 1 : -1))};
  if (k == 2) {
    const sim::Brake& b = veh.brakes[static_cast<std::size_t>(rng.in_range(0, static_cast<int>(veh.brakes.size())))];
    const double w = u / std::sqrt(b.y * b.y + d * d) * (rng.in_range(0, 2) ? 1 : -1);
    return {static_cast<float>(b.y * w), static_cast<float>(w)};
  }
  const double t = rng.uniform(0, 6.283185307179586);
  return {static_cast<float>(u * std::cos(t)), static_cast<float>(u * std::sin(t) / d)};
}

}  // namespace

Bm3Survey run_bm3_survey(std::uint64_t seed, int vehicles, int motions) {
  Bm3Survey survey;
  survey.seed = seed;
  Rng rng{std::mt19937_64(seed)};
  const std::vector<std::string> kinds = {"coulomb", "proportional", "power", "mix"};
  const std::vector<std::string> layouts = {"symmetric axle", "asymmetric axle", "anywhere", "off-centre mass"};
  std::vector<std::pair<std::string, std::string>> classes;
  for (const auto& k : kinds) {
    for (const auto& l : layouts) classes.push_back({k, l});
  }
  classes.push_back({"viscous (control)", "anywhere"});
  for (const auto& [kind, layout] : classes) {
    Bm3SurveyRow row;
    row.kind = kind;
    row.layout = layout;
    const bool control = kind == "viscous (control)";
    for (int n = 0; n < vehicles; ++n) {
      const sim::SimVehicle veh = draw(kind, layout, rng);
      const sim::SimVehicle fveh = sim::float_vehicle(veh);
      // One measurement at v_max for the control (a convex table), else v_max / 2 and v_max.
      const std::vector<double> speeds =
          control ? sim::equally_spaced_speeds(fveh, 1) : sim::default_table_speeds(fveh);
      const sim::MeasuredTable table = sim::measure_table(fveh, speeds);
      if (table.status != sim::SimStatus::ok) continue;
      ++row.vehicles;
      bool refused = false;
      for (int k = 0; k < motions; ++k) {
        const auto [v, w] = motion(fveh, rng);
        const sim::Bm3Check paper = sim::check_bm3(fveh, table.core, v, w, {}, sim::Model::paper);
        const sim::Bm3Check star = sim::check_bm3(fveh, table.core, v, w, {}, sim::Model::star);
        if (paper.core_status == Status::safe && paper.sim_status == sim::SimStatus::ok) {
          row.worst_bm = std::max(row.worst_bm, paper.worst_ratio());
          row.bm_violations += paper.holds ? 0 : 1;
        }
        // Refused by BM*'s own rules (viscous, a layout that can turn without braking); other
        // statuses are the domain's (a spin too fast for L, u* beyond the table): not a case.
        const auto code = static_cast<int>(star.core_status);
        if (code >= static_cast<int>(Status::physics_mass_out_of_range) &&
            code <= static_cast<int>(Status::physics_dissipation_ratio_too_large)) {
          refused = true;
          continue;
        }
        if (star.core_status == Status::safe && star.sim_status == sim::SimStatus::ok) {
          ++row.motions;
          row.worst_star = std::max(row.worst_star, star.worst_ratio());
          if (!star.holds) {
            ++row.star_violations;
            if (!control && star.worst_ratio() > survey.worst_star) {
              survey.worst_star_vehicle = sim::vehicle_json(fveh);
            }
          }
          if (!control && star.worst_ratio() > survey.worst_star) survey.worst_star = star.worst_ratio();
        }
      }
      row.star_refused += refused ? 1 : 0;
    }
    survey.motions += row.motions;
    if (!control) survey.star_violations += row.star_violations;
    survey.rows.push_back(row);
  }
  return survey;
}

}  // namespace sams::judge
