// SPDX-License-Identifier: MIT
// The configuration's rules of the domain (docs/requirements.md §3): footprint, braking table,
// timing, scanner, physics. Each rule is judged on its own, so a log gets every rule an input
// breaks; the verdict is the combination (judge/domain.hpp).
#include <algorithm>
#include <cstdio>
#include <limits>

#include "judge/bm.hpp"
#include "judge/domain.hpp"
#include "reference/oracle_braking.hpp"

namespace sams::judge {

std::vector<Status> DomainLog::statuses() const {
  std::vector<Status> out;
  for (const DomainFinding& f : findings) out.insert(out.end(), f.statuses.begin(), f.statuses.end());
  return out;
}

std::vector<std::string> DomainLog::rules(Domain outcome) const {
  std::vector<std::string> out;
  for (const DomainFinding& f : findings) {
    if (f.outcome == outcome) out.push_back(f.rule);
  }
  return out;
}

DomainText::DomainText(long double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.9Lg", v);
  assign(text);
}

namespace {

using LD = long double;
using S = Status;
using num = DomainText;

std::string at(const char* field, std::size_t i) { return std::string(field) + "[" + std::to_string(i) + "]"; }

/// Distance from p to the segment [a, b] in long double.
LD segment_distance_ld(const Vec2& a, const Vec2& b, const Vec2& p) {
  const LD ex = static_cast<LD>(b.x) - a.x, ey = static_cast<LD>(b.y) - a.y;
  const LD px = static_cast<LD>(p.x) - a.x, py = static_cast<LD>(p.y) - a.y;
  const LD len2 = ex * ex + ey * ey;
  const LD t = len2 > 0 ? std::clamp((px * ex + py * ey) / len2, 0.0L, 1.0L) : 0.0L;
  return std::hypot(px - t * ex, py - t * ey);
}

/// Whether an orientation of (a, b, p) is decided exactly by the core as well: both its products
/// are zero when a factor is (a point on an axis-parallel edge through it).
bool orientation_terms_zero(const Vec2& a, const Vec2& b, const Vec2& p) {
  const LD t1 = (static_cast<LD>(b.x) - a.x) * (static_cast<LD>(p.y) - a.y);
  const LD t2 = (static_cast<LD>(b.y) - a.y) * (static_cast<LD>(p.x) - a.x);
  return t1 == 0 && t2 == 0;
}

}  // namespace

Domain point_in_hull(std::vector<Vec2> pts, const Vec2& p) {
  const auto less = [](const Vec2& a, const Vec2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); };
  const auto same = [](const Vec2& a, const Vec2& b) { return a.x == b.x && a.y == b.y; };
  std::sort(pts.begin(), pts.end(), less);
  pts.erase(std::unique(pts.begin(), pts.end(), same), pts.end());
  for (const Vec2& q : pts) {
    if (same(q, p)) return Domain::inside;  // the scanner on a footprint point
  }
  LD scale = std::fmax(std::fabs(static_cast<LD>(p.x)), std::fabs(static_cast<LD>(p.y)));
  for (const Vec2& q : pts) scale = std::fmax(scale, std::fmax(std::fabs(static_cast<LD>(q.x)), std::fabs(static_cast<LD>(q.y))));
  const LD tol = scale * 0x1p-40L;
  if (pts.size() == 1) {
    return std::hypot(static_cast<LD>(p.x) - pts[0].x, static_cast<LD>(p.y) - pts[0].y) <= tol ? Domain::borderline
                                                                                                 : Domain::outside;
  }
  std::vector<Vec2> h = oracle::monotone_chain(pts, orientation_sign_exact);
  if (h.size() < 2) h = {pts.front(), pts.back()};
  LD nearest = std::numeric_limits<LD>::infinity();  // distance to the boundary
  bool outside = false, exactly_on_edge = false;
  const std::size_t edges = h.size() == 2 ? 1 : h.size();
  for (std::size_t i = 0; i < edges; ++i) {
    const Vec2& a = h[i];
    const Vec2& b = h[(i + 1) % h.size()];
    const int sign = orientation_sign_exact(a, b, p);
    if (h.size() == 2) {
      outside = sign != 0 || less(p, a) || less(b, p);
    } else if (sign < 0) {
      outside = true;
    }
    if (sign == 0 && orientation_terms_zero(a, b, p) && !less(p, std::min(a, b, less)) &&
        !less(std::max(a, b, less), p)) {
      exactly_on_edge = true;
    }
    nearest = std::fmin(nearest, segment_distance_ld(a, b, p));
  }
  if (exactly_on_edge && !outside) return Domain::inside;
  if (nearest <= tol) return Domain::borderline;
  return outside ? Domain::outside : Domain::inside;
}

Domain shape_in_domain(const VehicleConfig& c, DomainLog* log) {
  const std::size_t n = c.shape.size();
  Domain v = note(log, outside_if(n == 0), [] { return std::string("shape has no points (1 ... 64)"); }, {S::shape_empty});
  v = combine(v, note(log, outside_if(n > 64), [n] { return "shape has " + std::to_string(n) + " points (1 ... 64)"; },
                      {S::shape_too_large}));
  bool coordinates_ok = true;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& p = c.shape[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      v = note(log, Domain::outside, [i] { return at("shape", i) + " is not finite"; },
               {S::value_not_finite, S::shape_coordinate_out_of_range});
      coordinates_ok = false;
    } else if (std::fabs(p.x) > 100.0f || std::fabs(p.y) > 100.0f) {
      v = note(log, Domain::outside,
               [&] { return at("shape", i) + " = (" + num(p.x) + ", " + num(p.y) + ") is beyond 100 m"; },
               {S::shape_coordinate_out_of_range});
      coordinates_ok = false;
    }
  }
  if (n == 0 || !coordinates_ok) return v;
  const LD d2 = radius_squared(c);
  const LD limit2 = kMinRadiusL * kMinRadiusL;
  const Domain radius = d2 < limit2 * (1 - 0x1p-60L) ? Domain::outside
                        : d2 < limit2 * (1 + 0x1p-60L) ? Domain::borderline
                                                        : Domain::inside;
  return combine(v, note(log, radius, [d2] { return "D = " + num(std::sqrt(d2)) + " m is below 1 mm"; },
                         {S::shape_too_small}));
}

Domain table_in_domain(const VehicleConfig& c, DomainLog* log) {
  const std::size_t m = c.braking.size();
  Domain v = note(log, outside_if(m == 0), [] { return std::string("braking has no measurements (1 ... 16)"); },
                  {S::braking_table_empty});
  v = combine(v, note(log, outside_if(m > 16),
                      [m] { return "braking has " + std::to_string(m) + " measurements (1 ... 16)"; },
                      {S::braking_table_too_large}));
  bool entries_ok = true;
  const auto rule = [&](bool broken, auto text, std::initializer_list<Status> statuses) {
    v = combine(v, note(log, outside_if(broken), text, statuses));
    entries_ok = entries_ok && !broken;
  };
  for (std::size_t j = 0; j < m; ++j) {
    const BrakingMeasurement& bm = c.braking[j];
    if (!std::isfinite(bm.v) || !std::isfinite(bm.s)) {
      rule(true, [j] { return at("braking", j) + " is not finite"; },
           {S::value_not_finite, S::braking_speed_not_positive, S::braking_speeds_not_increasing, S::braking_speed_too_high,
            S::braking_distance_out_of_range, S::braking_time_too_long, S::braking_table_not_convex});
      continue;
    }
    const LD lv = bm.v, ls = bm.s;
    rule(j == 0 && !(bm.v > 0.0f), [&] { return at("braking", j) + ".v = " + num(lv) + " is not above 0"; },
         {S::braking_speed_not_positive});
    rule(j == 0 && bm.v > 0.0f && lv < kMinTableSpeedL,
         [&] { return at("braking", j) + ".v = " + num(lv) + " is below 1 mm/s"; }, {S::braking_speed_too_low});
    rule(j > 0 && std::isfinite(c.braking[j - 1].v) && !(bm.v > c.braking[j - 1].v),
         [&] { return at("braking", j) + ".v = " + num(lv) + " is not above the previous speed"; },
         {S::braking_speeds_not_increasing});
    rule(bm.v > 30.0f, [&] { return at("braking", j) + ".v = " + num(lv) + " is above 30 m/s"; },
         {S::braking_speed_too_high});
    const bool s_out = !(bm.s > 0.0f) || bm.s > 1000.0f;
    rule(s_out, [&] { return at("braking", j) + ".s = " + num(ls) + " is outside (0, 1000] m"; },
         {S::braking_distance_out_of_range});
    rule(!s_out && bm.v > 0.0f && ls > 1000.0L * lv,
         [&] { return at("braking", j) + ": s / v = " + num(ls / lv) + " s is above 1000 s"; },
         {S::braking_time_too_long});
  }
  if (m == 0 || m > 16 || !entries_ok) return v;
  // Convex: the slopes of the polyline through (0, 0) never decrease, (s - ps) / (v - pv) >= ds / dv
  // cross-multiplied (dv, v - pv > 0).
  LD pv = 0, ps = 0, dv = 0, ds = 0;
  for (std::size_t j = 0; j < m; ++j) {
    const LD lv = c.braking[j].v, ls = c.braking[j].s;
    if (j > 0) {
      const LD lhs = (ls - ps) * dv;
      const LD rhs = ds * (lv - pv);
      const Domain convex = !(lhs < rhs)                                                ? Domain::inside
                            : rhs - lhs > 1e-12L * (std::fabs(lhs) + std::fabs(rhs)) ? Domain::outside
                                                                                       : Domain::borderline;
      v = combine(v, note(log, convex,
                          [j] { return at("braking", j) + ": the slope decreases (the table is not convex)"; },
                          {S::braking_table_not_convex}));
    }
    dv = lv - pv;
    ds = ls - ps;
    pv = lv;
    ps = ls;
  }
  return v;
}

Domain timing_in_domain(const VehicleConfig& c, DomainLog* log) {
  const bool latency_finite = std::isfinite(c.latency);
  Domain v = note(log, outside_if(!latency_finite), [] { return std::string("latency is not finite"); },
                  {S::value_not_finite, S::latency_out_of_range});
  v = combine(v, note(log, outside_if(latency_finite && (c.latency < 0.0f || c.latency > 10.0f)),
                      [&] { return "latency = " + num(c.latency) + " is outside [0, 10] s"; }, {S::latency_out_of_range}));
  return combine(v, note(log, outside_if(c.arc_segments < 5 || c.arc_segments > 64),
                         [&] { return "arc_segments = " + std::to_string(c.arc_segments) + " is outside 5 ... 64"; },
                         {S::arc_segments_out_of_range}));
}

namespace {

/// scanner_in_domain with the shape's verdict given (the position rule needs a valid footprint).
Domain scanner_rules(const VehicleConfig& c, Domain shape, DomainLog* log) {
  if (!c.has_scanner) return Domain::inside;
  const ScannerConfig& s = c.scanner;
  const struct {
    const char* name;
    float value;
    Status status;
  } fields[] = {{"scanner.pose[0]", s.x, S::scanner_outside_shape},       {"scanner.pose[1]", s.y, S::scanner_outside_shape},
                {"scanner.pose[2]", s.theta, S::value_not_finite},        {"scanner.fov[0]", s.fov_min, S::scanner_fov_out_of_range},
                {"scanner.fov[1]", s.fov_max, S::scanner_fov_out_of_range}, {"scanner.unit", s.unit, S::scanner_unit_out_of_range}};
  Domain v = Domain::inside;
  for (const auto& f : fields) {
    v = combine(v, note(log, outside_if(!std::isfinite(f.value)), [&] { return std::string(f.name) + " is not finite"; },
                        {S::value_not_finite, f.status, S::scanner_fov_reversed}));
  }
  v = combine(v, note(log, outside_if(std::isfinite(s.unit) && (!(s.unit >= 1e-6f) || !(s.unit <= 1.0f))),
                      [&] { return "scanner.unit = " + num(s.unit) + " is outside [1e-6, 1] m"; },
                      {S::scanner_unit_out_of_range}));
  v = combine(v, note(log, outside_if(s.sectors < 1 || s.sectors > 4096),
                      [&] { return "scanner.sectors = " + std::to_string(s.sectors) + " is outside 1 ... 4096"; },
                      {S::scanner_sectors_out_of_range}));
  for (const float phi : {s.fov_min, s.fov_max}) {
    const LD a = std::fabs(static_cast<LD>(phi));
    const Domain end = !std::isfinite(phi) || a <= kPiL ? Domain::inside : a > kFloatPiL ? Domain::outside : Domain::borderline;
    v = combine(v, note(log, end, [&] { return "scanner.fov end " + num(phi) + " is outside [-pi, pi]"; },
                        {S::scanner_fov_out_of_range}));
  }
  const bool fov_finite = std::isfinite(s.fov_min) && std::isfinite(s.fov_max);
  v = combine(v, note(log, outside_if(fov_finite && !(s.fov_min < s.fov_max)),
                      [&] { return "scanner.fov = [" + num(s.fov_min) + ", " + num(s.fov_max) + "] is not increasing"; },
                      {S::scanner_fov_reversed}));
  if (!std::isfinite(s.x) || !std::isfinite(s.y) || shape == Domain::outside) {
    not_evaluated(log, "the scanner inside conv(shape) (needs a valid footprint and a finite pose)");
    return v;
  }
  const Domain inside = point_in_hull(std::vector<Vec2>(c.shape.begin(), c.shape.end()), Vec2{s.x, s.y});
  return combine(v, note(log, inside, [&] { return "the scanner (" + num(s.x) + ", " + num(s.y) + ") is outside conv(shape)"; },
                         {S::scanner_outside_shape}));
}

/// physics_in_domain with the shape's verdict given (rho's rule needs a valid footprint).
Domain physics_rules(const VehicleConfig& c, Domain shape, DomainLog* log) {
  if (!c.has_physics) return Domain::inside;
  const PhysicsConfig& p = c.physics;
  const auto finite_rule = [&](float value, const std::string& what) {
    return note(log, outside_if(!std::isfinite(value)), [&] { return what + " is not finite"; }, {S::value_not_finite});
  };
  const auto coordinate_rule = [&](float value, const std::string& what) {
    return combine(finite_rule(value, what),
                   note(log, outside_if(std::isfinite(value) && std::fabs(value) > 100),
                        [&] { return what + " = " + num(value) + " is beyond 100 m"; }, {S::physics_coordinate_out_of_range}));
  };
  Domain v = finite_rule(p.mass, "physics.mass");
  v = combine(v, note(log, outside_if(std::isfinite(p.mass) && (!(p.mass > 0) || p.mass > 1e6f)),
                      [&] { return "physics.mass = " + num(p.mass) + " kg is outside (0, 1e6]"; },
                      {S::physics_mass_out_of_range}));
  v = combine(v, note(log, outside_if(p.brakes.empty()), [] { return std::string("physics.brakes is empty"); },
                      {S::physics_brakes_empty}));
  v = combine(v, note(log, outside_if(p.brakes.size() > 16),
                      [&] { return "physics has " + std::to_string(p.brakes.size()) + " brakes (1 ... 16)"; },
                      {S::physics_brakes_too_many}));
  for (std::size_t i = 0; i < p.brakes.size(); ++i) {
    const Brake& b = p.brakes[i];
    const std::string name = at("physics.brakes", i);
    v = combine(v, coordinate_rule(b.at.x, name + ".at.x"));
    v = combine(v, coordinate_rule(b.at.y, name + ".at.y"));
    const int kind = static_cast<int>(b.kind);
    v = combine(v, note(log, outside_if(kind < 0 || kind > 3),
                        [&] { return name + ".kind = " + std::to_string(kind) + " is no brake kind"; },
                        {S::physics_brake_kind_invalid}));
    v = combine(v, note(log, outside_if(b.kind == BrakeKind::viscous),
                        [&] { return name + " is viscous (its stop never ends, A3b)"; }, {S::physics_brake_viscous}));
    v = combine(v, finite_rule(b.c, name + ".c"));
    v = combine(v, note(log, outside_if(std::isfinite(b.c) && (!(b.c > 0) || b.c > 1e7f)),
                        [&] { return name + ".c = " + num(b.c) + " is outside (0, 1e7]"; },
                        {S::physics_brake_coefficient_out_of_range}));
  }
  v = combine(v, coordinate_rule(p.centroid.x, "physics.centroid[0]"));
  v = combine(v, coordinate_rule(p.centroid.y, "physics.centroid[1]"));
  v = combine(v, finite_rule(p.inertia, "physics.inertia"));
  if (v == Domain::outside) {
    not_evaluated(log, "physics.inertia above m |centroid|^2 and rho <= 1000 (need every other physics rule)");
    return v;
  }
  const LD g2 = static_cast<LD>(p.centroid.x) * p.centroid.x + static_cast<LD>(p.centroid.y) * p.centroid.y;
  const LD about_centroid = p.mass * g2;
  const LD j_max = 1e6L * 2 * 100 * 100;  // kMaxMass 2 kMaxCoordinate^2: the core's upper bound on J
  const Domain inertia = p.inertia < about_centroid * (1 - 1e-12L) || p.inertia > j_max * (1 + 1e-12L) ? Domain::outside
                         : p.inertia <= about_centroid * (1 + 1e-12L) || p.inertia >= j_max * (1 - 1e-12L)
                             ? Domain::borderline
                             : Domain::inside;
  v = combine(v, note(log, inertia,
                      [&] { return "physics.inertia = " + num(p.inertia) + " is outside (m |centroid|^2, 2e10] = (" +
                                   num(about_centroid) + ", 2e10]"; },
                      {S::physics_inertia_out_of_range}));
  for (int kind = 0; kind < 3; ++kind) {
    int count = 0;
    bool one_point_on_axis = true;
    const Brake* first = nullptr;
    for (const Brake& b : p.brakes) {
      if (static_cast<int>(b.kind) != kind) continue;
      ++count;
      first = first != nullptr ? first : &b;
      one_point_on_axis = one_point_on_axis && b.at.x == 0 && b.at.x == first->at.x && b.at.y == first->at.y;
    }
    v = combine(v, note(log, outside_if(count > 0 && one_point_on_axis),
                        [&] { return "every brake of kind " + std::to_string(kind) +
                                     " stands at one point of the y axis (rho unbounded at the pivot)"; },
                        {S::physics_dissipation_ratio_too_large}));
  }
  if (v == Domain::outside || shape == Domain::outside) {
    not_evaluated(log, "rho <= 1000 (needs the other physics rules and a valid footprint)");
    return v;
  }
  const oracle::BrakingOracle star(c);
  LD sup = 0;
  const LD d = std::sqrt(radius_squared(c));
  for (int k = 0; k < 1440; ++k) {
    const double t = 2 * 3.14159265358979323846 * k / 1440;
    const reference::Mp vm(std::cos(t));
    const reference::Mp wm(std::sin(t) / static_cast<double>(d));
    sup = std::fmax(sup, static_cast<LD>(static_cast<double>(star.rho(vm, wm))));
  }
  const Domain rho = sup > 2000 ? Domain::outside : sup > 500 ? Domain::borderline : Domain::inside;
  return combine(v, note(log, rho, [sup] { return "rho reaches " + num(sup) + " (at most 1000)"; },
                         {S::physics_dissipation_ratio_too_large}));
}

}  // namespace

Domain scanner_in_domain(const VehicleConfig& c, DomainLog* log) {
  return scanner_rules(c, shape_in_domain(c), log);
}

Domain physics_in_domain(const VehicleConfig& c, DomainLog* log) {
  return physics_rules(c, shape_in_domain(c), log);
}

ConfigDomain config_domain(const VehicleConfig& c, DomainLog* log) {
  ConfigDomain d;
  d.shape = shape_in_domain(c, log);
  d.table = table_in_domain(c, log);
  const Domain v = combine(combine(d.shape, d.table), timing_in_domain(c, log));
  d.all = combine(v, combine(scanner_rules(c, d.shape, log), physics_rules(c, d.shape, log)));
  return d;
}

Domain config_in_domain(const VehicleConfig& c, DomainLog* log) { return config_domain(c, log).all; }

}  // namespace sams::judge
