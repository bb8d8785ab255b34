// SPDX-License-Identifier: MIT
#include "judge/suite.hpp"

#include <cstdio>

namespace sams::judge {

using namespace sams::oracle;

using reference::Mp;

namespace {

BrakingBoxT<Real> to_real(const BrakingBox& b) { return {b.s_min, b.s_max, b.alpha_min, b.alpha_max}; }

BrakingBoxT<Real> to_real(const BrakingBoxT<Mp>& b) {
  return {static_cast<Real>(b.s_min), static_cast<Real>(b.s_max), static_cast<Real>(b.alpha_min),
          static_cast<Real>(b.alpha_max)};
}

/// SZ-1 on the reference's step 2: W_ref holds R, then the four corner motions (s_min, a_min),
/// (s_min, a_max), (s_max, a_min), (s_max, a_max), n (L + 1) points each (safety_zone.hpp); the
/// box centre is computed by the reference's step 2 separately.
SweepReport check_step2(const VehicleConfig& config, std::span<const P2> footprint,
                        const reference::ReferenceZone<Mp>& ref, const SweepPlan& options) {
  SweepReport report;
  const std::size_t n = config.shape.size();
  const std::size_t per_motion = n * static_cast<std::size_t>(config.arc_segments + 1);
  const std::vector<P2> shape = to_oracle_points(config.shape);
  const auto check = [&](std::span<const P2> motion_points, const Mp& s, const Mp& alpha) {
    std::vector<P2> points = shape;
    points.insert(points.end(), motion_points.begin(), motion_points.end());
    keep_worse(&report, sweep_motion(footprint, static_cast<Real>(s), static_cast<Real>(alpha), FastZone(points, 0), options));
  };
  const std::vector<P2> w = to_oracle_points(ref.points);
  const Mp* s_corner[2] = {&ref.box.s_min, &ref.box.s_max};
  const Mp* a_corner[2] = {&ref.box.alpha_min, &ref.box.alpha_max};
  std::size_t block = 0;
  for (const Mp* s : s_corner) {
    for (const Mp* a : a_corner) {
      const std::size_t begin = n + block * per_motion;
      check(std::span<const P2>(w).subspan(begin, per_motion), *s, *a);
      ++block;
    }
  }
  const Mp s_mid = (ref.box.s_min + ref.box.s_max) / 2;
  const Mp a_mid = (ref.box.alpha_min + ref.box.alpha_max) / 2;
  VehicleConfig no_scanner = config;  // step 2 does not need the scanner's 4097 rays
  no_scanner.has_scanner = false;
  std::vector<Vec2T<Mp>> mid;
  if (reference::reference_motion_points_mpfr(no_scanner, s_mid, a_mid, &mid) == Status::safe) {
    check(to_oracle_points(mid), s_mid, a_mid);
  }
  return report;
}

void line(std::string* out, const char* id, bool holds, const char* what, double value) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "%-16s %s  %s %.3g\n", id, holds ? "holds " : "FAILS ", what, value);
  *out += buffer;
}

}  // namespace

bool SuiteReport::holds() const {
  return bm2.holds && sz1.holds && sz2.holds && sz2_margin_free.holds && sz3.holds && (!has_scan || !sc1.failed());
}

SuiteOptions SuiteOptions::sampled() {
  SuiteOptions o;
  o.bm_grid = 9;
  o.bm_random = 16;
  o.sweep.lambdas = 9;
  o.sweep.random_lambdas = 2;
  o.sweep.per_edge = 2;
  o.sweep.grid = 3;
  o.sweep.random_configs = 4;
  o.scan_sampling = 0;
  return o;
}

Verdict bm2_verdict(const BrakingCoverageReport& r) {
  Verdict b;
  b.id = "BM-2";
  b.unit = "m or rad";
  b.bound = 0;
  b.cases = r.checked;
  b.worst = r.worst_excess;
  b.outcome = r.holds ? Outcome::pass : Outcome::fail;
  char text[200];
  std::snprintf(text, sizeof text, "BM in MPFR at %zu (v, w) of the velocity box; worst at (%.9g, %.9g), %s by %.6g",
                r.checked, r.worst_v, r.worst_w, r.holds ? "inside" : r.worst_bound, r.worst_excess);
  b.witness = text;
  if (!r.holds) b.witness += ": BM(v, w) lies outside the braking box";
  return b;
}

std::vector<Verdict> SuiteReport::verdicts() const {
  std::vector<Verdict> out;
  out.push_back(bm2_verdict(bm2));
  out.push_back(sweep_verdict("SZ-1", sz1, "step 2 of the reference, q = 0"));
  out.push_back(sweep_verdict("SZ-2", sz2, "A(W; q) over the braking box"));
  out.push_back(sweep_verdict("SZ-2", sz2_margin_free, "the margin-free reference zone over its box"));
  out.push_back(sweep_verdict("SZ-3", sz3, "A(W; q) over the velocity box through BM"));
  out.push_back(has_scan ? sc1 : not_judged("SC-1", "no scanner"));
  return out;
}

std::string SuiteReport::summary() const {
  std::string s;
  line(&s, "BM-2", bm2.holds, "worst excess (m|rad)", bm2.worst_excess);
  line(&s, "SZ-1", sz1.holds, "worst excess (m)", static_cast<double>(sz1.worst_excess));
  line(&s, "SZ-2", sz2.holds, "worst excess (m)", static_cast<double>(sz2.worst_excess));
  line(&s, "SZ-2 (no q_num)", sz2_margin_free.holds, "worst excess (m)",
       static_cast<double>(sz2_margin_free.worst_excess));
  line(&s, "SZ-3", sz3.holds, "worst excess (m)", static_cast<double>(sz3.worst_excess));
  if (has_scan) {
    line(&s, "SC-1", !sc1.failed(), "worst violation (units)", sc1.worst);
  }
  return s;
}

SuiteReport check_zone(const VehicleConfig& config, const VelocityBox& velocity,
                       const reference::ReferenceZone<float>& zone, const reference::ReferenceZone<Mp>& ref,
                       const SuiteOptions& options) {
  SuiteReport r;
  r.bm2 = check_braking_box(config, velocity, zone.box, options.bm_grid, options.bm_random, options.sweep.seed);
  const std::vector<P2> footprint = footprint_samples(config.shape, options.sweep.per_edge);
  r.sz1 = check_step2(config, footprint, ref, options.sweep);
  const std::vector<P2> w = to_oracle_points(zone.points);
  const FastZone a(w, zone.radius.q);
  r.sz2 = sweep_braking_box(footprint, to_real(zone.box), a, options.sweep);
  const std::vector<P2> w_ref = to_oracle_points(ref.points);
  const FastZone a_ref(w_ref, static_cast<Real>(Mp(ref.radius.q_a + ref.radius.q_b)));
  r.sz2_margin_free = sweep_braking_box(footprint, to_real(ref.box), a_ref, options.sweep);
  r.sz3 = sweep_velocity_box(config, velocity, footprint, a, options.sweep);
  r.has_scan = config.has_scanner;
  if (r.has_scan) {
    Sc1Options o;
    o.depth = options.depth;
    o.sampling_per_sector = options.scan_sampling;
    r.sc1 = judge_sc1(std::span<const P2>(w), static_cast<Real>(zone.radius.q), config.scanner, zone.scan, o);
  }
  return r;
}

}  // namespace sams::judge
