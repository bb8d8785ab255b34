// SPDX-License-Identifier: MIT
#include "judge/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "judge/bm.hpp"
#include "reference/oracle_points.hpp"
#include "reference/oracle_swept.hpp"

namespace sams::judge {

using oracle::RigidMotion;
using oracle::rigid_motion;

std::string cross_check_motion(std::span<const P2> footprint, Real s, Real alpha) {
  const RigidMotion m = rigid_motion(s, alpha);
  for (const P2& p : footprint) {
    const P2 a = m.apply(p);
    const P2 b = oracle::motion_about_centre(s, alpha, p);
    const Real scale = std::max({Real(1), std::fabs(s), std::fabs(p.x), std::fabs(p.y)});
    // The centre form rounds at the scale of its centre (0, s/alpha), far out for a small alpha.
    const Real centre = alpha != 0 ? std::fabs(s / alpha) : 0;
    if (oracle::norm(a - b) > 1e-15L * std::max(scale, centre) * std::max(Real(1), std::fabs(alpha))) {
      char text[240];
      std::snprintf(text, sizeof text, "T(%.15Lg, %.15Lg) (%.9Lg, %.9Lg): rigid_motion (%.18Lg, %.18Lg), about the centre (%.18Lg, %.18Lg)",
                    s, alpha, p.x, p.y, a.x, a.y, b.x, b.y);
      return text;
    }
  }
  return {};
}

SweepPlan SweepPlan::fast() {
  SweepPlan p;
  p.lambdas = 5;
  p.random_lambdas = 1;
  p.per_edge = 1;
  p.grid = 3;
  p.random_configs = 2;
  p.velocity_grid = 2;
  p.random_velocities = 0;
  return p;
}

namespace {

using Rng = std::mt19937_64;

/// Folds the images of one configuration (s, alpha) at every lambda into `r`.
void sweep(std::span<const P2> footprint, Real s, Real alpha, const FastZone& zone, std::span<const Real> lambdas,
           SweepReport* r) {
  for (const Real lambda : lambdas) {
    const RigidMotion m = rigid_motion(lambda * s, lambda * alpha);
    for (const P2& p : footprint) {
      const P2 image = m.apply(p);
      const Real e = zone.excess(image);
      if (r->checked == 0 || !(e <= r->worst_excess)) {
        r->worst_excess = e;
        r->s = s;
        r->alpha = alpha;
        r->lambda = lambda;
        r->footprint_point = p;
        r->image = image;
      }
      ++r->checked;
    }
  }
  r->holds = r->worst_excess <= 0;
}

std::vector<Real> lambda_grid(const SweepPlan& plan, Rng& rng) {
  std::vector<Real> lambdas;
  const int nl = std::max(plan.lambdas, 2);
  lambdas.reserve(static_cast<std::size_t>(nl) + static_cast<std::size_t>(std::max(plan.random_lambdas, 0)));
  for (int k = 0; k < nl; ++k) lambdas.push_back(Real(k) / (nl - 1));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < plan.random_lambdas; ++k) lambdas.push_back(unit(rng));
  return lambdas;
}

Real grid_point(Real lo, Real hi, int k, int n) { return k == n - 1 ? hi : lo * (n - 1 - k) / (n - 1) + hi * k / (n - 1); }

Real random_in(Real lo, Real hi, Rng& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  return std::clamp(lo + (hi - lo) * Real(unit(rng)), lo, hi);
}

SweepReport sweep_box(std::span<const P2> footprint, const BrakingBoxT<Real>& b, const FastZone& a, const SweepPlan& plan,
                      Rng& rng, std::span<const Real> lambdas) {
  const int g = std::max(plan.grid, 2);
  SweepReport r;
  for (int i = 0; i < g; ++i) {
    for (int j = 0; j < g; ++j) {
      sweep(footprint, grid_point(b.s_min, b.s_max, i, g), grid_point(b.alpha_min, b.alpha_max, j, g), a, lambdas, &r);
    }
  }
  for (int k = 0; k < plan.random_configs; ++k) {
    const Real s = random_in(b.s_min, b.s_max, rng);
    sweep(footprint, s, random_in(b.alpha_min, b.alpha_max, rng), a, lambdas, &r);
  }
  return r;
}


}  // namespace

void keep_worse(SweepReport* into, const SweepReport& r) {
  const std::size_t checked = into->checked + r.checked;
  if (into->checked == 0 || !(r.worst_excess <= into->worst_excess)) *into = r;
  into->checked = checked;
  into->holds = into->worst_excess <= 0;
}

SweepReport sweep_motion(std::span<const P2> footprint, Real s, Real alpha, const FastZone& zone, const SweepPlan& plan) {
  Rng rng(plan.seed);
  const std::vector<Real> lambdas = lambda_grid(plan, rng);
  SweepReport r;
  sweep(footprint, s, alpha, zone, lambdas, &r);
  return r;
}

SweepReport sweep_braking_box(std::span<const P2> footprint, const BrakingBoxT<Real>& box, const FastZone& zone,
                              const SweepPlan& plan) {
  Rng rng(plan.seed);
  const std::vector<Real> lambdas = lambda_grid(plan, rng);
  return sweep_box(footprint, box, zone, plan, rng, lambdas);
}

SweepReport sweep_velocity_box(const VehicleConfig& config, const VelocityBox& velocity, std::span<const P2> footprint,
                               const FastZone& zone, const SweepPlan& plan) {
  Rng rng(plan.seed);
  const std::vector<Real> lambdas = lambda_grid(plan, rng);
  const Real v0 = velocity.v_min, v1 = velocity.v_max, w0 = velocity.w_min, w1 = velocity.w_max;
  std::vector<std::pair<Real, Real>> vw;
  const auto nearest_zero = [](Real lo, Real hi) { return lo > 0 ? lo : (hi < 0 ? hi : Real(0)); };
  for (const Real v : {v0, v1, nearest_zero(v0, v1)}) {
    for (const Real w : {w0, w1, nearest_zero(w0, w1)}) vw.emplace_back(v, w);
  }
  const int g = std::max(plan.velocity_grid, 2);
  for (int i = 0; i < g; ++i) {
    for (int j = 0; j < g; ++j) vw.emplace_back(grid_point(v0, v1, i, g), grid_point(w0, w1, j, g));
  }
  for (int k = 0; k < plan.random_velocities; ++k) {
    const Real v = random_in(v0, v1, rng);
    vw.emplace_back(v, random_in(w0, w1, rng));
  }
  SweepReport r;
  for (const auto& [v, w] : vw) {
    Real s = 0, alpha = 0;
    bm_long_double(config, v, w, &s, &alpha);  // latency included: the vehicle drives dt, then brakes on the same arc
    SweepReport one;
    sweep(footprint, s, alpha, zone, lambdas, &one);
    keep_worse(&r, one);
  }
  return r;
}

Verdict sweep_verdict(const char* requirement, const SweepReport& r, const char* what) {
  char text[300];
  std::snprintf(text, sizeof text, "%s: worst at s=%.12Lg alpha=%.12Lg lambda=%.6Lg, footprint (%.9Lg, %.9Lg) -> (%.12Lg, %.12Lg), excess %.6Lg m",
                what, r.s, r.alpha, r.lambda, r.footprint_point.x, r.footprint_point.y, r.image.x, r.image.y, r.worst_excess);
  return judged(requirement, r.holds, r.checked, static_cast<double>(r.worst_excess), 0, "m", text);
}

std::vector<Verdict> judge_sweeps(const VehicleConfig& config, const VelocityBox& velocity,
                                  const reference::ReferenceZone<float>& zone, const FastZone& a, const SweepPlan& plan) {
  std::vector<P2> footprint = oracle::footprint_samples(config.shape, plan.per_edge);
  // Within the budget: every footprint sample, else the vertices of conv(R) (they sweep farthest)
  // and every stride-th edge point from an input-dependent offset, else a stride over vertices.
  const auto squared = [](int g) { return static_cast<std::size_t>(std::max(g, 2) * std::max(g, 2)); };
  const std::size_t configs = (squared(plan.grid) + static_cast<std::size_t>(plan.random_configs) + 9 +
                               squared(plan.velocity_grid) + static_cast<std::size_t>(plan.random_velocities)) *
                              static_cast<std::size_t>(std::max(plan.lambdas, 2) + plan.random_lambdas);
  const std::size_t per_point = configs * std::max<std::size_t>(a.hull().size(), 1);
  if (footprint.size() * per_point > plan.budget) {
    const std::vector<P2> vertices = oracle::exact_hull(oracle::to_oracle_points(config.shape));
    const std::size_t keep = std::max<std::size_t>(plan.budget / per_point, 1);
    std::vector<P2> chosen;
    const std::size_t stride = vertices.size() <= keep ? 1 : (vertices.size() + keep - 1) / keep;
    for (std::size_t i = plan.offset % stride; i < vertices.size(); i += stride) chosen.push_back(vertices[i]);
    const std::size_t edge_points = footprint.size() - vertices.size();
    if (chosen.size() < keep && edge_points > 0) {
      const std::size_t room = keep - chosen.size();
      const std::size_t es = edge_points <= room ? 1 : (edge_points + room - 1) / room;
      for (std::size_t i = vertices.size() + plan.offset % es; i < footprint.size(); i += es) chosen.push_back(footprint[i]);
    }
    footprint = std::move(chosen);
  }
  const BrakingBoxT<Real> box{zone.box.s_min, zone.box.s_max, zone.box.alpha_min, zone.box.alpha_max};
  return {sweep_verdict("SZ-2", sweep_braking_box(footprint, box, a, plan), "A(W; q) over the braking box"),
          sweep_verdict("SZ-3", sweep_velocity_box(config, velocity, footprint, a, plan), "A(W; q) over the velocity box through BM")};
}

Verdict judge_box_sweep(const VehicleConfig& config, const FastZone& zone, const BrakingBoxT<Real>& box,
                        const SweepPlan& plan, const char* requirement) {
  const std::vector<P2> footprint = oracle::footprint_samples(config.shape, plan.per_edge);
  return sweep_verdict(requirement, sweep_braking_box(footprint, box, zone, plan), "a motion of the braking box leaves the zone");
}

Verdict judge_sz1_blocks(const VehicleConfig& config, std::span<const P2> w_ref, const BrakingBoxT<Real>& box,
                         const SweepPlan& plan) {
  const std::size_t n = config.shape.size();
  const std::size_t per_motion = n * static_cast<std::size_t>(config.arc_segments + 1);
  if (w_ref.size() != n + 4 * per_motion) {
    Verdict v;
    v.id = "SZ-1";
    v.outcome = Outcome::fail;
    v.witness = "the reference W has not n + 4 n (L + 1) points";
    return v;
  }
  SweepReport all;
  const std::vector<P2> footprint = oracle::footprint_samples(config.shape, plan.per_edge);
  const Real s_corner[2] = {box.s_min, box.s_max};
  const Real a_corner[2] = {box.alpha_min, box.alpha_max};
  std::size_t block = 0;
  for (const Real s : s_corner) {
    for (const Real al : a_corner) {
      std::vector<P2> points(w_ref.begin(), w_ref.begin() + static_cast<std::ptrdiff_t>(n));
      const auto begin = w_ref.begin() + static_cast<std::ptrdiff_t>(n + block * per_motion);
      points.insert(points.end(), begin, begin + static_cast<std::ptrdiff_t>(per_motion));
      keep_worse(&all, sweep_motion(footprint, s, al, FastZone(points, 0), plan));
      ++block;
    }
  }
  return sweep_verdict("SZ-1", all, "the reference's step-2 blocks, q = 0");
}

}  // namespace sams::judge
