// SPDX-License-Identifier: MIT
#include "reference/oracle_swept.hpp"

#include <algorithm>
#include <limits>
#include <random>
#include <utility>

#include "reference/oracle_braking.hpp"

namespace sams::oracle {

std::vector<P2> footprint_samples(std::span<const Vec2> shape, int per_edge) {
  std::vector<P2> points;
  points.reserve(shape.size());
  for (const Vec2& p : shape) {
    points.push_back({p.x, p.y});
  }
  const std::vector<P2> hull = exact_hull(points);
  std::vector<P2> out = hull;
  if (hull.size() >= 2) {
    for (std::size_t i = 0; i < hull.size(); ++i) {
      const P2 a = hull[i];
      const P2 e = hull[(i + 1) % hull.size()] - a;
      for (int k = 1; k <= per_edge; ++k) {
        out.push_back(a + (Real(k) / (per_edge + 1)) * e);
      }
    }
  }
  return out;
}

namespace {

/// Folds one configuration's sweep into `report`.
void sweep(std::span<const P2> footprint, Real s, Real alpha, const ConvexZone& zone,
           const SweepOptions& options, std::mt19937_64& rng, SweepReport* report) {
  std::vector<Real> lambdas;
  const int n = std::max(options.lambdas, 2);
  for (int k = 0; k < n; ++k) {
    lambdas.push_back(Real(k) / (n - 1));
  }
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < options.random_lambdas; ++k) {
    lambdas.push_back(unit(rng));
  }
  for (const Real lambda : lambdas) {
    for (const P2& p : footprint) {
      const P2 image = motion(lambda * s, lambda * alpha, p);
      const Real e = zone.excess(image) - zone.tolerance(image);
      if (report->checked == 0 || e > report->worst_excess) {
        report->worst_excess = e;
        report->s = s;
        report->alpha = alpha;
        report->lambda = lambda;
        report->footprint_point = p;
        report->image = image;
      }
      ++report->checked;
    }
  }
  report->holds = !(report->worst_excess > 0);
}

Real lerp(Real lo, Real hi, int i, int n) { return i == n - 1 ? hi : lo + (hi - lo) * i / (n - 1); }

}  // namespace

SweepReport check_motion(std::span<const P2> footprint, Real s, Real alpha, const ConvexZone& zone,
                         const SweepOptions& options) {
  SweepReport report;
  std::mt19937_64 rng(options.seed);
  sweep(footprint, s, alpha, zone, options, rng, &report);
  return report;
}

SweepReport check_braking_box_sweep(std::span<const P2> footprint, const BrakingBoxT<Real>& box,
                                    const ConvexZone& zone, const SweepOptions& options) {
  SweepReport report;
  std::mt19937_64 rng(options.seed);
  const int g = std::max(options.grid, 2);
  for (int i = 0; i < g; ++i) {
    for (int j = 0; j < g; ++j) {
      sweep(footprint, lerp(box.s_min, box.s_max, i, g), lerp(box.alpha_min, box.alpha_max, j, g), zone,
            options, rng, &report);
    }
  }
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < options.random_configs; ++k) {
    const Real s = box.s_min + (box.s_max - box.s_min) * unit(rng);
    const Real alpha = box.alpha_min + (box.alpha_max - box.alpha_min) * unit(rng);
    sweep(footprint, s, alpha, zone, options, rng, &report);
  }
  return report;
}

SweepReport check_velocity_sweep(const VehicleConfig& config, const VelocityBox& velocity,
                                 const ConvexZone& zone, const SweepOptions& options) {
  const BrakingOracle bm(config);
  const std::vector<P2> footprint = footprint_samples(config.shape, options.per_edge);
  std::vector<std::pair<Real, Real>> vw;
  const auto nearest_zero = [](Real lo, Real hi) { return lo > 0 ? lo : (hi < 0 ? hi : Real(0)); };
  const Real v0 = velocity.v_min;
  const Real v1 = velocity.v_max;
  const Real w0 = velocity.w_min;
  const Real w1 = velocity.w_max;
  for (const Real v : {v0, v1, nearest_zero(v0, v1)}) {
    for (const Real w : {w0, w1, nearest_zero(w0, w1)}) {
      vw.emplace_back(v, w);
    }
  }
  const int g = std::max(options.grid, 2);
  for (int i = 0; i < g; ++i) {
    for (int j = 0; j < g; ++j) {
      vw.emplace_back(lerp(v0, v1, i, g), lerp(w0, w1, j, g));
    }
  }
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < options.random_configs; ++k) {
    vw.emplace_back(v0 + (v1 - v0) * unit(rng), w0 + (w1 - w0) * unit(rng));
  }
  SweepReport report;
  for (const auto& [v, w] : vw) {
    // (v, w) are long double grid values; BM takes them exactly into MPFR.
    const BrakingConfigT<Mp> c = bm.bm(Mp(v), Mp(w));
    sweep(footprint, static_cast<Real>(c.s), static_cast<Real>(c.alpha), zone, options, rng, &report);
  }
  return report;
}

}  // namespace sams::oracle
