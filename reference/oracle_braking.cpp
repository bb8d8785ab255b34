// SPDX-License-Identifier: MIT
#include "reference/oracle_braking.hpp"

#include <algorithm>
#include <random>
#include <vector>

namespace sams::oracle {

BrakingOracle::BrakingOracle(const VehicleConfig& config) : latency_(config.latency), d_(0) {
  for (const BrakingMeasurement& m : config.braking) {
    v_.emplace_back(m.v);
    s_.emplace_back(m.s);
  }
  Mp largest(0);
  for (const Vec2& p : config.shape) {
    const Mp x(p.x);
    const Mp y(p.y);
    largest = std::max(largest, Mp(x * x + y * y));
  }
  d_ = sqrt(largest);
  star_ = config.has_physics && !config.paper_braking_model;
  if (star_) {
    e_vw_ = -Mp(config.physics.centroid.y);
    e_ww_ = Mp(config.physics.inertia) / Mp(config.physics.mass);
    for (const Brake& b : config.physics.brakes) {
      brakes_.push_back({Mp(b.at.x), Mp(b.at.y), Mp(b.c), static_cast<int>(b.kind)});
    }
  }
}

Mp BrakingOracle::rho(const Mp& v, const Mp& w) const {
  // docs/braking-model.md (4.2), from its formulas: per kind present, straight dissipation at
  // the same energy over curved dissipation; the largest. A power brake that stands still (at
  // the centre of rotation) does no work.
  if (v == 0 && w == 0) {
    return Mp(1);
  }
  const Mp u2 = v * v + 2 * e_vw_ * v * w + e_ww_ * w * w;
  Mp total[3] = {Mp(0), Mp(0), Mp(0)};
  Mp curved[3] = {Mp(0), Mp(0), Mp(0)};
  for (const OracleBrake& b : brakes_) {
    const Mp zx = v - b.y * w;
    const Mp zy = b.x * w;
    const Mp speed2 = zx * zx + zy * zy;
    total[b.kind] += b.c;
    if (b.kind == 0) curved[0] += b.c * sqrt(speed2);
    if (b.kind == 1) curved[1] += b.c * speed2;
    if (b.kind == 2 && speed2 > 0) curved[2] += b.c;
  }
  const Mp straight[3] = {total[0] * sqrt(u2), total[1] * u2, total[2]};
  Mp r(0);
  for (int e = 0; e < 3; ++e) {
    if (total[e] > 0) {
      r = std::max(r, Mp(straight[e] / curved[e]));
    }
  }
  return r;
}

Mp BrakingOracle::tau(const Mp& u) const {
  const std::size_t m = v_.size();
  if (u <= v_[0]) {
    return s_[0] / v_[0];
  }
  for (std::size_t j = 1; j < m; ++j) {
    if (v_[j - 1] < u && u <= v_[j]) {
      const Mp slope = (s_[j] - s_[j - 1]) / (v_[j] - v_[j - 1]);
      return (s_[j - 1] + slope * (u - v_[j - 1])) / u;
    }
  }
  const Mp& vm = v_[m - 1];
  return s_[m - 1] * u * u / (vm * vm * vm);
}

BrakingConfigT<Mp> BrakingOracle::bm(const Mp& v, const Mp& w) const {
  if (star_) {
    const Mp u = sqrt(v * v + 2 * e_vw_ * v * w + e_ww_ * w * w);
    const Mp time = rho(v, w) * tau(u) + latency_;
    return {time * v, time * w};
  }
  const Mp u = sqrt(v * v + d_ * d_ * w * w);
  const Mp time = tau(u) + latency_;
  return {time * v, time * w};
}

namespace {

Mp nearest_zero(const Mp& lo, const Mp& hi) {
  if (lo > 0) {
    return lo;
  }
  if (hi < 0) {
    return hi;
  }
  return Mp(0);
}

}  // namespace

BrakingCoverageReport check_braking_box(const VehicleConfig& config, const VelocityBox& velocity,
                                        const BrakingBox& reported, int grid, int random,
                                        std::uint64_t seed) {
  const BrakingOracle oracle(config);
  const Mp v0(velocity.v_min);
  const Mp v1(velocity.v_max);
  const Mp w0(velocity.w_min);
  const Mp w1(velocity.w_max);
  std::vector<std::pair<Mp, Mp>> samples;
  const Mp vs[3] = {v0, v1, nearest_zero(v0, v1)};
  const Mp ws[3] = {w0, w1, nearest_zero(w0, w1)};
  for (const Mp& v : vs) {
    for (const Mp& w : ws) {
      samples.emplace_back(v, w);
    }
  }
  const int g = std::max(grid, 2);
  // The last grid point is the upper end itself, not a rounded lo + (hi - lo).
  const auto lerp = [g](const Mp& lo, const Mp& hi, int i) {
    return i == g - 1 ? hi : Mp(lo + (hi - lo) * i / (g - 1));
  };
  for (int i = 0; i < g; ++i) {
    for (int j = 0; j < g; ++j) {
      samples.emplace_back(lerp(v0, v1, i), lerp(w0, w1, j));
    }
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < random; ++i) {
    samples.emplace_back(v0 + (v1 - v0) * Mp(unit(rng)), w0 + (w1 - w0) * Mp(unit(rng)));
  }
  const Mp s_min(reported.s_min);
  const Mp s_max(reported.s_max);
  const Mp a_min(reported.alpha_min);
  const Mp a_max(reported.alpha_max);
  BrakingCoverageReport report;
  Mp worst;
  bool first = true;
  for (const auto& [v, w] : samples) {
    const BrakingConfigT<Mp> c = oracle.bm(v, w);
    const std::pair<Mp, const char*> outside[4] = {
        {s_min - c.s, "s_min"}, {c.s - s_max, "s_max"}, {a_min - c.alpha, "alpha_min"},
        {c.alpha - a_max, "alpha_max"}};
    for (const auto& [e, name] : outside) {
      if (first || e > worst) {
        first = false;
        worst = e;
        report.worst_v = static_cast<double>(v);
        report.worst_w = static_cast<double>(w);
        report.worst_bound = name;
      }
    }
    ++report.checked;
  }
  report.worst_excess = static_cast<double>(worst);
  report.holds = !(worst > 0);
  return report;
}

}  // namespace sams::oracle
