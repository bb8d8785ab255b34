// SPDX-License-Identifier: MIT
#include "judge/bm3.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

#include "reference/sim_from_config.hpp"
#include "sams/braking_model.hpp"
#include "sams/vehicle.hpp"

namespace sams::judge {
namespace {

constexpr double kTwoPi = 6.283185307179586;

/// The motion of direction angle theta (in the (v, D w) plane) at energy level kappa of the
/// domain (u* = kappa 1.5 v_m), rounded to float.
struct Domain {
  const VehicleConfig* config = nullptr;
  double scale = 1;  ///< D
  double reach = 0;  ///< 1.5 v_m
  double e_vw = 0;   ///< u*^2 = v^2 + 2 e_vw v w + e_ww w^2
  double e_ww = 0;

  [[nodiscard]] Bm3Motion at(double theta, double kappa) const {
    const double a = std::cos(theta);
    const double b = std::sin(theta) / scale;
    const double u1 = std::sqrt(a * a + 2 * e_vw * a * b + e_ww * b * b);
    const double k = kappa * reach / u1;
    Bm3Motion m;
    m.v = static_cast<float>(std::clamp(k * a, -double{kMaxSpeed}, double{kMaxSpeed}));
    m.w = static_cast<float>(std::clamp(k * b, -double{kMaxTurnRate}, double{kMaxTurnRate}));
    return m;
  }
};

}  // namespace

Bm3VehicleReport judge_bm3_vehicle(const VehicleConfig& config, const Bm3Options& options) {
  Bm3VehicleReport report;
  report.verdict = not_judged("BM-3", "the configuration has no physics");
  if (!config.has_physics) {
    return report;
  }
  report.model = config.paper_braking_model ? "paper BM" : "BM*";
  const sim::Model model = config.paper_braking_model ? sim::Model::paper : sim::Model::star;
  const sim::SimVehicle veh = sim::sim_vehicle_of(config);
  for (const BrakingMeasurement& m : config.braking) {
    report.table_speeds.push_back(m.v);
    report.configured.push_back(m.s);
  }
  const sim::MeasuredTable table = sim::measure_table(veh, report.table_speeds);
  if (table.status != sim::SimStatus::ok) {
    report.verdict = not_judged("BM-3", std::string("the simulator cannot brake the vehicle: ") +
                                            sim::sim_status_name(table.status));
    return report;
  }
  report.measured = table.s;
  for (std::size_t j = 0; j < table.s.size(); ++j) {
    report.table_covers = report.table_covers && double{config.braking[j].s} >= table.s[j];
  }
  // The core's view of the vehicle: the prepared energy form gives the domain's shape.
  VehicleConfig measured = config;
  measured.braking = table.core;
  measured.latency = 0.0f;
  measured.has_scanner = false;
  const auto prepared = std::make_unique<Vehicle>();
  Diagnostic why;
  if (const Status st = prepare_vehicle(measured, prepared.get(), &why); st != Status::safe) {
    report.verdict = not_judged("BM-3", std::string("the core refuses the measured table: ") + status_name(st));
    return report;
  }
  Domain dom;
  dom.config = &measured;
  dom.scale = prepared->max_radius_wide;
  dom.reach = 1.5 * double{table.core.back().v} * (1 - 1e-6);
  if (prepared->uses_physics) {
    dom.e_vw = prepared->physics.energy_vw;
    dom.e_ww = prepared->physics.energy_ww;
  } else {
    dom.e_ww = dom.scale * dom.scale;  // the paper's u
  }
  Bm3Motion worst;
  std::size_t cases = 0;
  std::vector<std::pair<double, std::pair<double, double>>> ranked;  // ratio, (theta, kappa)
  bool failed = false;
  const auto judge_at = [&](double theta, double kappa) {
    const Bm3Motion m = dom.at(theta, kappa);
    const sim::Bm3Check c = sim::check_bm3(veh, table.core, m.v, m.w, {}, model);
    if (c.core_status != Status::safe || c.sim_status != sim::SimStatus::ok) {
      return -1.0;  // outside the domain after rounding: not a case
    }
    ++cases;
    const double r = c.worst_ratio();
    failed = failed || !c.holds;
    if (r > worst.ratio || cases == 1) {
      worst = m;
      worst.ratio = r;
    }
    return r;
  };
  const bool deep = options.depth == Depth::exhaustive;
  const int directions = deep ? options.directions : std::max(8, options.directions / 4);
  const int levels = deep ? options.levels : std::max(3, options.levels / 3);
  for (int i = 0; i < directions; ++i) {
    for (int k = 1; k <= levels; ++k) {
      const double theta = kTwoPi * i / directions;
      const double kappa = static_cast<double>(k) / levels;
      const double r = judge_at(theta, kappa);
      if (r >= 0) {
        ranked.push_back({r, {theta, kappa}});
        ++report.grid;
      }
    }
  }
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int random = deep ? options.random : options.random / 6;
  for (int n = 0; n < random; ++n) {
    const double theta = kTwoPi * unit(rng);
    const double kappa = std::sqrt(unit(rng));  // uniform over the ellipse's area
    const double r = judge_at(theta, kappa);
    if (r >= 0) {
      ranked.push_back({r, {theta, kappa}});
      ++report.random;
    }
  }
  // Directed search: pattern search on (theta, kappa) from the worst motions, steps halving.
  std::sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  const int starts = std::min<int>(deep ? options.starts : 2, static_cast<int>(ranked.size()));
  for (int s = 0; s < starts; ++s) {
    double best = ranked[static_cast<std::size_t>(s)].first;
    double theta = ranked[static_cast<std::size_t>(s)].second.first;
    double kappa = ranked[static_cast<std::size_t>(s)].second.second;
    double dt = kTwoPi / directions / 2;
    double dk = 0.5 / levels;
    for (int round = 0; round < (deep ? 12 : 4); ++round) {
      bool moved = false;
      const double cand[4][2] = {{theta + dt, kappa}, {theta - dt, kappa}, {theta, std::min(1.0, kappa + dk)},
                                 {theta, std::max(1e-3, kappa - dk)}};
      for (const auto& c : cand) {
        const double r = judge_at(c[0], c[1]);
        ++report.search;
        if (r > best) {
          best = r;
          theta = c[0];
          kappa = c[1];
          moved = true;
        }
      }
      if (!moved) {
        dt /= 2;
        dk /= 2;
      }
    }
  }
  report.worst = worst;
  Verdict& v = report.verdict;
  v.id = "BM-3";
  v.cases = cases;
  v.worst = worst.ratio;
  v.bound = 1.0;
  v.unit = "stop / " + report.model;
  v.outcome = cases == 0 ? Outcome::not_judged : failed ? Outcome::fail : Outcome::pass;
  char b[200];
  std::snprintf(b, sizeof b, "worst at (v, w) = (%.9g, %.9g): simulated stop / %s = %.6f", worst.v, worst.w,
                report.model.c_str(), worst.ratio);
  v.witness = b;
  return report;
}

}  // namespace sams::judge
