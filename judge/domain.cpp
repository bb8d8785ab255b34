// SPDX-License-Identifier: MIT
#include "judge/domain.hpp"

#include <algorithm>
#include <cstdio>

#include "judge/bm.hpp"
#include "judge/core_run.hpp"
#include "judge/scan_extents.hpp"

namespace sams::judge {

namespace {

using LD = long double;
using S = Status;
using num = DomainText;

std::string interval(float lo, float hi) { return "[" + num(lo) + ", " + num(hi) + "]"; }

/// velocity_in_domain with the shape's and table's verdicts given (u <= 1.5 v_m needs both valid).
Domain velocity_rules(const VehicleConfig& c, const VelocityBox& b, Domain shape, Domain table, DomainLog* log) {
  if (note(log, outside_if(!finite_box(b)), [] { return std::string("the velocity box is not finite"); },
           {S::value_not_finite, S::speed_out_of_range, S::turn_rate_out_of_range, S::velocity_interval_reversed,
            S::speed_beyond_braking_table}) == Domain::outside) {
    return Domain::outside;
  }
  const auto box = [&] { return "the velocity box v " + interval(b.v_min, b.v_max) + ", w " + interval(b.w_min, b.w_max); };
  Domain v = note(log, outside_if(b.v_min > b.v_max || b.w_min > b.w_max), [&] { return box() + " is reversed"; },
                  {S::velocity_interval_reversed});
  v = combine(v, note(log, outside_if(std::fabs(b.v_min) > 30 || std::fabs(b.v_max) > 30),
                      [&] { return "v " + interval(b.v_min, b.v_max) + " is beyond 30 m/s"; }, {S::speed_out_of_range}));
  v = combine(v, note(log, outside_if(std::fabs(b.w_min) > 20 || std::fabs(b.w_max) > 20),
                      [&] { return "w " + interval(b.w_min, b.w_max) + " is beyond 20 rad/s"; }, {S::turn_rate_out_of_range}));
  if (v == Domain::outside || shape == Domain::outside || table == Domain::outside) {
    not_evaluated(log, "u <= 1.5 v_m (needs a valid footprint, table and box)");
    return v;
  }
  const LD d2 = radius_squared(c);
  const LD limit = 1.5L * c.braking.back().v;
  // BM*: the energy-equivalent speed u*^2 = v^2 - 2 y_g v w + (J / m) w^2.
  const bool star = c.has_physics && !c.paper_braking_model;
  const LD e_vw = star ? -static_cast<LD>(c.physics.centroid.y) : 0.0L;
  const LD e_ww = star ? static_cast<LD>(c.physics.inertia) / c.physics.mass : d2;
  LD worst = 0;
  for (const float vs : {b.v_min, b.v_max}) {
    for (const float ws : {b.w_min, b.w_max}) {
      const LD lv = vs, lw = ws;
      worst = std::fmax(worst, std::sqrt(lv * lv + 2 * e_vw * lv * lw + e_ww * lw * lw));
    }
  }
  return combine(v, note(log, at_most(worst, limit, 1e-5L),
                         [&] { return std::string(star ? "u*" : "u") + " = " + num(worst) +
                                      " m/s at a corner of the box is above 1.5 v_m = " + num(limit); },
                         {S::speed_beyond_braking_table}));
}

}  // namespace

Domain velocity_in_domain(const VehicleConfig& c, const VelocityBox& b, DomainLog* log) {
  return velocity_rules(c, b, shape_in_domain(c), table_in_domain(c), log);
}

Domain braking_box_in_domain(const VehicleConfig& c, const VelocityBox& b, DomainLog* log) {
  const bool star = c.has_physics && !c.paper_braking_model;
  // alpha's extremes: BM*'s from a 9 x 9 grid, BM's at the analytic candidates {lo, hi, 0 if inside}.
  std::vector<LD> vs, ws;
  const auto candidates = [star](LD lo, LD hi, std::vector<LD>* out) {
    if (star) {
      for (int i = 0; i <= 8; ++i) out->push_back(lo + (hi - lo) * i / 8);
      return;
    }
    *out = {lo, hi};
    if (lo < 0 && hi > 0) out->push_back(0);
  };
  candidates(b.v_min, b.v_max, &vs);
  candidates(b.w_min, b.w_max, &ws);
  LD a_lo = 0, a_hi = 0;
  bool first = true;
  for (const LD v : vs) {
    for (const LD w : ws) {
      LD s = 0, a = 0;
      bm_long_double(c, v, w, &s, &a);
      a_lo = first ? a : std::fmin(a_lo, a);
      a_hi = first ? a : std::fmax(a_hi, a);
      first = false;
    }
  }
  // The core compares |alpha| with L * float(pi/2) in float, itself within 1e-7 of L pi/2.
  const LD margin = star ? 0.05L : 1e-5L;
  const LD per_segment = std::fmax(std::fabs(a_lo), std::fabs(a_hi)) / c.arc_segments;
  const Domain v = note(log, at_most(per_segment, kPiL / 2, margin),
                        [&] { return "|alpha| / L = " + num(per_segment) + " rad is not below pi/2"; },
                        {S::arc_segments_too_few});
  return combine(v, note(log, at_most(a_hi - a_lo, 2 * kPiL, margin),
                         [&] { return "alpha_max - alpha_min = " + num(a_hi - a_lo) + " rad is above one turn"; },
                         {S::braking_angle_range_too_wide}));
}

Domain input_domain(const VehicleConfig& config, const VelocityBox& velocity, DomainLog* log) {
  const ConfigDomain d = config_domain(config, log);
  const Domain c = d.all;
  const Domain v = velocity_rules(config, velocity, d.shape, d.table, log);
  if (config.has_scanner) not_evaluated(log, "every d_j fits 2^20 units: needs the zone (SC-1 and NUM-1 judge the scan)");
  if (c == Domain::outside || v == Domain::outside) {
    not_evaluated(log, "|alpha| / L < pi/2 and alpha_max - alpha_min <= 2 pi (need every other rule)");
    return Domain::outside;
  }
  return combine(combine(c, v), braking_box_in_domain(config, velocity, log));
}

Domain scan_coordinate_rule(std::span<const Vec2> w, float unit) {
  long double largest = 0;
  for (const Vec2& p : w) largest = std::fmax(largest, std::fmax(std::fabs(p.x), std::fabs(p.y)));
  return scan_coordinates_in_domain(largest, unit);
}

namespace {

/// The scan rules on the float zone computed without the scanner: its coordinates, and the exact
/// extents of every sector.
bool scan_rule_of_plain_zone(const VehicleConfig& config, const VelocityBox& velocity, Domain* rule,
                             long double* largest) {
  VehicleConfig no_scan = config;
  no_scan.has_scanner = false;
  const CoreZone plain = run_core(no_scan, velocity);
  if (plain.status != Status::safe) return false;
  ScanGeometry g = scan_geometry(plain.zone.points, static_cast<Real>(plain.zone.radius.q), config.scanner);
  std::vector<long double> extents;
  extents.reserve(g.sectors());
  for (std::size_t j = 0; j + 1 < g.angles.size(); ++j) extents.push_back(sector_extent(g, j));
  *largest = extents.empty() ? 0 : *std::max_element(extents.begin(), extents.end());
  *rule = combine(scan_coordinate_rule(plain.zone.points, config.scanner.unit),
                  scan_in_domain(extents, config.scanner.unit));
  return true;
}

}  // namespace

bool scan_rule_borderline(const VehicleConfig& config, const VelocityBox& velocity) {
  Domain rule = Domain::inside;
  long double largest = 0;
  return scan_rule_of_plain_zone(config, velocity, &rule, &largest) && rule == Domain::borderline;
}

Verdict judge_in1(const VehicleConfig& config, const VelocityBox& velocity, const CoreZone& core, Domain domain) {
  Verdict v;
  v.id = "IN-1";
  v.cases = 1;
  v.outcome = Outcome::pass;
  const auto fail = [&v](std::string witness) {
    v.outcome = Outcome::fail;
    v.witness = std::move(witness);
    return v;
  };
  char text[320];
  const Domain config_verdict = config_in_domain(config);
  if (core.prepared != Status::safe) {
    if (config_verdict == Domain::inside) {
      std::snprintf(text, sizeof text, "prepare_vehicle: %s (field %s, index %d): a configuration inside the domain was rejected",
                    status_name(core.prepared), core.diagnostic.field ? core.diagnostic.field : "-", core.diagnostic.index);
      return fail(text);
    }
    v.witness = std::string("configuration refused with ") + status_name(core.prepared);
    return v;
  }
  if (config_verdict == Domain::outside) return fail("a configuration outside the domain was accepted");
  if (core.status == Status::safe) {
    if (domain == Domain::outside) return fail("an input outside the domain answered safe");
    v.witness = std::string("inside the domain (") + domain_name(domain) + "), answered safe";
    return v;
  }
  if (domain != Domain::inside) {
    v.witness = std::string("refused with ") + status_name(core.status) + ", domain " + domain_name(domain);
    return v;
  }
  std::string scan_note;
  if (core.status == Status::scan_overflow && config.has_scanner) {
    Domain rule = Domain::inside;
    long double largest = 0;
    if (!scan_rule_of_plain_zone(config, velocity, &rule, &largest)) {
      return fail("scan_overflow, but the zone without the scanner is refused");
    }
    if (rule != Domain::inside) {
      v.witness = std::string("scan_overflow, scan rule ") + domain_name(rule);
      return v;
    }
    std::snprintf(text, sizeof text, "largest exact extent %.9Lg m = %.9Lg units; ", largest,
                  largest / static_cast<long double>(config.scanner.unit));
    scan_note = text;
  }
  std::snprintf(text, sizeof text, "compute_zone: %s (field %s, index %d, value %.9g, limit %.9g): an input inside the domain was rejected",
                status_name(core.status), core.diagnostic.field ? core.diagnostic.field : "-", core.diagnostic.index,
                core.diagnostic.value, core.diagnostic.limit);
  return fail(scan_note + text);
}

}  // namespace sams::judge
