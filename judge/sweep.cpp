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

namespace {

struct SweepWorst {
  Real excess = -std::numeric_limits<Real>::infinity();
  Real s = 0, alpha = 0, lambda = 0;
  P2 footprint{}, image{};
  std::size_t cases = 0;
};

void sweep(std::span<const P2> footprint, Real s, Real alpha, const FastZone& zone, std::span<const Real> lambdas,
           SweepWorst* worst) {
  for (const Real lambda : lambdas) {
    const RigidMotion m = rigid_motion(lambda * s, lambda * alpha);
    for (const P2& p : footprint) {
      const P2 image = m.apply(p);
      const Real e = zone.excess(image);
      ++worst->cases;
      if (!(e <= worst->excess)) *worst = {e, s, alpha, lambda, p, image, worst->cases};
    }
  }
}

Verdict sweep_verdict(const char* requirement, const char* what, const SweepWorst& w, std::size_t cases) {
  Verdict v;
  v.id = requirement;
  v.unit = "m";
  v.bound = 0;
  v.cases = cases;
  v.worst = static_cast<double>(w.excess);
  v.outcome = w.excess > 0 || std::isnan(w.excess) ? Outcome::fail : Outcome::pass;
  char text[300];
  std::snprintf(text, sizeof text, "s=%.12Lg alpha=%.12Lg lambda=%.6Lg footprint (%.9Lg, %.9Lg) -> (%.12Lg, %.12Lg) excess %.6Lg m",
                w.s, w.alpha, w.lambda, w.footprint.x, w.footprint.y, w.image.x, w.image.y, w.excess);
  v.witness = text;
  if (v.failed()) v.witness = std::string(what) + ": " + v.witness;
  return v;
}

}  // namespace

namespace {

std::vector<Real> lambda_grid(const SweepPlan& plan, std::mt19937_64& rng) {
  std::vector<Real> lambdas;
  const int nl = std::max(plan.lambdas, 2);
  lambdas.reserve(static_cast<std::size_t>(nl) + static_cast<std::size_t>(std::max(plan.random_lambdas, 0)));
  for (int k = 0; k < nl; ++k) lambdas.push_back(Real(k) / (nl - 1));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < plan.random_lambdas; ++k) lambdas.push_back(unit(rng));
  return lambdas;
}

Real grid_point(Real lo, Real hi, int k, int n) { return lo * (n - 1 - k) / (n - 1) + hi * k / (n - 1); }

/// (s, alpha) over a braking box: a grid with the corners plus random configurations.
SweepWorst sweep_box(std::span<const P2> footprint, const BrakingBoxT<Real>& b, const FastZone& a, const SweepPlan& plan,
                     std::mt19937_64& rng, std::span<const Real> lambdas) {
  const int g = std::max(plan.grid, 2);
  SweepWorst worst;
  for (int i = 0; i < g; ++i) {
    for (int j = 0; j < g; ++j) {
      sweep(footprint, grid_point(b.s_min, b.s_max, i, g), grid_point(b.alpha_min, b.alpha_max, j, g), a, lambdas, &worst);
    }
  }
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < plan.random_configs; ++k) {
    const Real s = std::clamp(b.s_min + (b.s_max - b.s_min) * Real(unit(rng)), b.s_min, b.s_max);
    const Real al = std::clamp(b.alpha_min + (b.alpha_max - b.alpha_min) * Real(unit(rng)), b.alpha_min, b.alpha_max);
    sweep(footprint, s, al, a, lambdas, &worst);
  }
  return worst;
}

}  // namespace

std::vector<Verdict> judge_sweeps(const VehicleConfig& config, const VelocityBox& velocity,
                                  const reference::ReferenceZone<float>& zone, const FastZone& a, const SweepPlan& plan) {
  using LD = long double;
  std::vector<P2> footprint = oracle::footprint_samples(config.shape, plan.per_edge);
  // Within the budget: every footprint sample, else the vertices of conv(R) (they sweep farthest)
  // and every stride-th edge point from an input-dependent offset, else a stride over vertices.
  const std::size_t configs = static_cast<std::size_t>(std::max(plan.grid, 2) * std::max(plan.grid, 2) + plan.random_configs) *
                                  static_cast<std::size_t>(std::max(plan.lambdas, 2) + plan.random_lambdas) +
                              static_cast<std::size_t>((plan.velocity_grid + 1) * (plan.velocity_grid + 1) * std::max(plan.lambdas, 2));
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
  // NOLINTNEXTLINE(cert-msc32-c,cert-msc51-cpp): a fixed seed, so that a verdict and its worst case reproduce
  std::mt19937_64 rng(1);
  const std::vector<Real> lambdas = lambda_grid(plan, rng);
  // SZ-2: (s, alpha) over the float braking box.
  const BrakingBoxT<Real> box{zone.box.s_min, zone.box.s_max, zone.box.alpha_min, zone.box.alpha_max};
  const SweepWorst sz2 = sweep_box(footprint, box, a, plan, rng, lambdas);
  std::vector<Verdict> out;
  out.push_back(sweep_verdict("SZ-2", "a motion of the braking box leaves A(W; q)", sz2, sz2.cases));
  // SZ-3: (v, w) over the velocity box through BM in long double (latency included).
  const int gv = std::max(plan.velocity_grid, 1) + 1;
  SweepWorst sz3;
  const std::span<const Real> grid_lambdas(lambdas.data(), static_cast<std::size_t>(std::max(plan.lambdas, 2)));
  for (int i = 0; i < gv; ++i) {
    for (int j = 0; j < gv; ++j) {
      LD s = 0, al = 0;
      bm_long_double(config, grid_point(velocity.v_min, velocity.v_max, i, gv), grid_point(velocity.w_min, velocity.w_max, j, gv),
                     &s, &al);
      sweep(footprint, s, al, a, grid_lambdas, &sz3);
    }
  }
  out.push_back(sweep_verdict("SZ-3", "the area swept while braking from the velocity box leaves A(W; q)", sz3, sz3.cases));
  return out;
}

Verdict judge_box_sweep(const VehicleConfig& config, const FastZone& zone, const BrakingBoxT<Real>& box,
                        const SweepPlan& plan, const char* requirement) {
  const std::vector<P2> footprint = oracle::footprint_samples(config.shape, plan.per_edge);
  // NOLINTNEXTLINE(cert-msc32-c,cert-msc51-cpp): a fixed seed, so that a verdict and its worst case reproduce
  std::mt19937_64 rng(1);
  const std::vector<Real> lambdas = lambda_grid(plan, rng);
  const SweepWorst w = sweep_box(footprint, box, zone, plan, rng, lambdas);
  return sweep_verdict(requirement, "a motion of the braking box leaves the zone", w, w.cases);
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
  SweepWorst all;
  const std::vector<P2> footprint = oracle::footprint_samples(config.shape, plan.per_edge);
  // NOLINTNEXTLINE(cert-msc32-c,cert-msc51-cpp): a fixed seed, so that a verdict and its worst case reproduce
  std::mt19937_64 rng(1);
  const std::vector<Real> lambdas = lambda_grid(plan, rng);
  const Real s_corner[2] = {box.s_min, box.s_max};
  const Real a_corner[2] = {box.alpha_min, box.alpha_max};
  std::size_t block = 0;
  for (const Real s : s_corner) {
    for (const Real al : a_corner) {
      std::vector<P2> points(w_ref.begin(), w_ref.begin() + static_cast<std::ptrdiff_t>(n));
      const auto begin = w_ref.begin() + static_cast<std::ptrdiff_t>(n + block * per_motion);
      points.insert(points.end(), begin, begin + static_cast<std::ptrdiff_t>(per_motion));
      const FastZone zone(points, 0);
      SweepWorst worst;
      sweep(footprint, s, al, zone, lambdas, &worst);
      const std::size_t cases = all.cases + worst.cases;
      if (!(worst.excess <= all.excess)) all = worst;
      all.cases = cases;
      ++block;
    }
  }
  return sweep_verdict("SZ-1", "a motion leaves conv(R u its step-2 points)", all, all.cases);
}

}  // namespace sams::judge
