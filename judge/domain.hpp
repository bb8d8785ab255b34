// SPDX-License-Identifier: MIT
// The input domain of docs/requirements.md §3, restated independently of core/ (long double, its
// own loops and hull), so that a domain check dropped or weakened in core/ shows up as "out of
// domain, answered safe" (IN-1). The one definition of the domain outside core/: the fuzz targets,
// `sams replay` and the evidence ask it.
//
// Rules on computed quantities (u <= 1.5 v_m, |alpha| / L < pi/2, alpha_max - alpha_min <= 2 pi,
// d_j <= 2^20 units) and rules decided by float arithmetic in core/ (the scanner on the boundary
// of conv(R), fov = +-pi written as the float nearest pi) are "borderline" within a relative
// margin of their limit: there the float core may go either way, and the targets judge nothing.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "reference/oracle_geometry.hpp"
#include "judge/bm.hpp"
#include "judge/verdict.hpp"
#include "sams/types.hpp"

namespace sams::judge {

enum class Domain { inside, outside, borderline };

/// The verdict of two rules together: outside beats borderline beats inside.
inline Domain combine(Domain a, Domain b) {
  if (a == Domain::outside || b == Domain::outside) return Domain::outside;
  if (a == Domain::borderline || b == Domain::borderline) return Domain::borderline;
  return Domain::inside;
}

inline const char* domain_name(Domain d) {
  return d == Domain::inside ? "inside" : (d == Domain::outside ? "outside" : "borderline");
}

/// x against a limit x <= limit (or x < limit: the same with a relative margin): inside below
/// limit (1 - margin), outside above limit (1 + margin), borderline between.
inline Domain at_most(long double x, long double limit, long double margin) {
  if (x > limit * (1 + margin)) return Domain::outside;
  if (x >= limit * (1 - margin)) return Domain::borderline;
  return Domain::inside;
}

inline constexpr long double kPiL = 3.141592653589793238462643383279502884L;
/// The float nearest pi (above pi): the core and the reference accept fov = +-3.14159274f.
inline constexpr long double kFloatPiL = static_cast<long double>(3.14159265358979323846f);

inline bool finite_box(const VelocityBox& b) {
  return std::isfinite(b.v_min) && std::isfinite(b.v_max) && std::isfinite(b.w_min) && std::isfinite(b.w_max);
}

inline bool finite_config(const VehicleConfig& c) {
  for (const Vec2& p : c.shape) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
  }
  for (const BrakingMeasurement& m : c.braking) {
    if (!std::isfinite(m.v) || !std::isfinite(m.s)) return false;
  }
  if (!std::isfinite(c.latency)) return false;
  if (c.has_scanner) {
    const ScannerConfig& s = c.scanner;
    if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.theta) || !std::isfinite(s.fov_min) ||
        !std::isfinite(s.fov_max) || !std::isfinite(s.unit)) {
      return false;
    }
  }
  return true;
}

/// D >= 1 mm and v_1 >= 1 mm/s (second revision): below a millimetre float32's absolute rounding
/// exceeds the 0.1 % margin; below 1 mm/s a table says nothing a vehicle could use. Compared exactly
/// (long double) with the decimal limits rounded to float, as the core's constants are.
inline constexpr long double kMinRadiusL = static_cast<long double>(0.001f);
inline constexpr long double kMinTableSpeedL = static_cast<long double>(0.001f);

/// The configuration rules that need no geometry: shape size and coordinates, the table
/// (increasing, limits, convex, s/v), latency, L.
inline bool table_and_shape_in_domain(const VehicleConfig& c) {
  using LD = long double;
  if (c.shape.empty() || c.shape.size() > 64) return false;
  for (const Vec2& p : c.shape) {
    if (std::fabs(p.x) > 100.0f || std::fabs(p.y) > 100.0f) return false;
  }
  if (c.braking.empty() || c.braking.size() > 16) return false;
  LD pv = 0, ps = 0, dv = 0, ds = 0;  // previous point and previous segment
  for (std::size_t j = 0; j < c.braking.size(); ++j) {
    const LD v = c.braking[j].v;
    const LD s = c.braking[j].s;
    if (!(v > pv) || v > 30 || !(s > 0) || s > 1000 || s > 1000 * v) return false;
    if (j == 0 && v < kMinTableSpeedL) return false;  // v_1 >= 1 mm/s
    // slopes never decrease: (s - ps) / (v - pv) >= ds / dv, cross-multiplied (dv, v - pv > 0)
    if (j > 0 && (s - ps) * dv < ds * (v - pv)) return false;
    dv = v - pv;
    ds = s - ps;
    pv = v;
    ps = s;
  }
  if (!(c.latency >= 0.0f) || c.latency > 10.0f) return false;
  return c.arc_segments >= 5 && c.arc_segments <= 64;
}

/// D >= 1 mm, decided on D^2 against the float limit squared (exact in long double). The core
/// decides it exactly too; radius_squared's sum rounds by 2^-64 relative, so only a D^2 within
/// 2^-60 relative of the limit is borderline.
inline Domain radius_in_domain(const VehicleConfig& c) {
  const long double d2 = radius_squared(c);
  const long double limit2 = kMinRadiusL * kMinRadiusL;
  if (d2 < limit2 * (1 - 0x1p-60L)) return Domain::outside;
  if (d2 < limit2 * (1 + 0x1p-60L)) return Domain::borderline;
  return Domain::inside;
}

/// The velocity box rules, including u <= 1.5 v_m at every candidate; a u within 1e-5 relative
/// of the limit is borderline (the float check may go either way).
inline Domain velocity_in_domain(const VehicleConfig& c, const VelocityBox& b) {
  if (std::fabs(b.v_min) > 30 || std::fabs(b.v_max) > 30 || std::fabs(b.w_min) > 20 || std::fabs(b.w_max) > 20) {
    return Domain::outside;
  }
  if (b.v_min > b.v_max || b.w_min > b.w_max) return Domain::outside;
  const long double d2 = radius_squared(c);
  const long double limit = 1.5L * c.braking.back().v;
  // BM*: the energy-equivalent speed u*^2 = v^2 - 2 y_g v w + (J / m) w^2 (docs/braking-model.md (3.1)).
  const bool star = c.has_physics && !c.paper_braking_model;
  const long double e_vw = star ? -static_cast<long double>(c.physics.centroid.y) : 0.0L;
  const long double e_ww = star ? static_cast<long double>(c.physics.inertia) / c.physics.mass : d2;
  Domain verdict = Domain::inside;
  const float vs[2] = {b.v_min, b.v_max};
  const float ws[2] = {b.w_min, b.w_max};
  for (const float v : vs) {
    for (const float w : ws) {
      const long double lv = v;
      const long double lw = w;
      const long double u = std::sqrt(lv * lv + 2 * e_vw * lv * lw + e_ww * lw * lw);
      if (u > limit * (1 + 1e-5L)) return Domain::outside;
      if (u > limit * (1 - 1e-5L)) verdict = Domain::borderline;
    }
  }
  return verdict;
}


/// Orientation of (a, b, p) in long double, with a band |o| <= *band outside which its sign is
/// certain for the core as well: the core decides in double (error ~2^-52 (|t1| + |t2|)), so the
/// band is 2^-40 (|t1| + |t2|), wide enough for both and zero when a factor is exactly zero (a
/// scanner on a vertex, or on an axis-parallel edge, is decided exactly).
inline long double orientation_ld(const Vec2& a, const Vec2& b, const Vec2& p, long double* band) {
  using LD = long double;
  const LD t1 = (static_cast<LD>(b.x) - a.x) * (static_cast<LD>(p.y) - a.y);
  const LD t2 = (static_cast<LD>(b.y) - a.y) * (static_cast<LD>(p.x) - a.x);
  *band = (std::fabs(t1) + std::fabs(t2)) * 0x1p-40L;
  return t1 - t2;
}

/// The exact orientation sign of three float points (oracle::orientation_sign: every float is a
/// long double, and that predicate is exact for any long double input).
inline int orientation_sign_exact(const Vec2& a, const Vec2& b, const Vec2& c) {
  return oracle::orientation_sign({a.x, a.y}, {b.x, b.y}, {c.x, c.y});
}

/// Distance from p to the segment [a, b] in long double.
inline long double segment_distance_ld(const Vec2& a, const Vec2& b, const Vec2& p) {
  using LD = long double;
  const LD ex = static_cast<LD>(b.x) - a.x, ey = static_cast<LD>(b.y) - a.y;
  const LD px = static_cast<LD>(p.x) - a.x, py = static_cast<LD>(p.y) - a.y;
  const LD len2 = ex * ex + ey * ey;
  const LD t = len2 > 0 ? std::clamp((px * ex + py * ey) / len2, 0.0L, 1.0L) : 0.0L;
  return std::hypot(px - t * ex, py - t * ey);
}

/// Whether p lies in conv(pts) or on its boundary. The truth comes from an own monotone chain
/// with the exact orientation (a long double chain once dropped a true vertex, (0, 0) next to
/// (2^-119, 2^-126): a harness finding) and exact edge tests. The core decides with double
/// orientations, which err for points within ~2^-50 M of the boundary (M the largest coordinate)
/// and, at mixed magnitudes, build a hull that differs from the true one by that much; so a
/// position within 2^-40 M of the boundary is borderline, inside or outside, unless it is decided
/// exactly: a footprint point is inside, and so is a point on an edge whose orientation terms are
/// exactly zero (an axis-parallel edge through it).
inline Domain point_in_hull(std::vector<Vec2> pts, const Vec2& p) {
  using LD = long double;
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
  LD band = 0;  // set on every path below
  LD nearest = std::numeric_limits<LD>::infinity();  // distance to the boundary
  bool outside = false, exactly_on_edge = false;
  const std::size_t edges = h.size() == 2 ? 1 : h.size();
  for (std::size_t i = 0; i < edges; ++i) {
    const Vec2& a = h[i];
    const Vec2& b = h[(i + 1) % h.size()];
    (void)orientation_ld(a, b, p, &band);
    const int sign = orientation_sign_exact(a, b, p);
    if (h.size() == 2) {
      outside = sign != 0 || less(p, a) || less(b, p);
    } else if (sign < 0) {
      outside = true;
    }
    if (sign == 0 && band == 0 && !less(p, std::min(a, b, less)) && !less(std::max(a, b, less), p)) exactly_on_edge = true;
    nearest = std::fmin(nearest, segment_distance_ld(a, b, p));
  }
  if (exactly_on_edge && !outside) return Domain::inside;
  if (nearest <= tol) return Domain::borderline;
  return outside ? Domain::outside : Domain::inside;
}

/// The scanner rules of SPEC §3 (config finite and its shape in the domain): unit in [1e-6, 1],
/// 1 <= N <= 4096, -pi <= phi_0 < phi_1 <= pi (|phi| up to the float nearest pi is borderline),
/// the position in conv(R) or on its boundary.
inline Domain scanner_in_domain(const VehicleConfig& c) {
  if (!c.has_scanner) return Domain::inside;
  const ScannerConfig& s = c.scanner;
  if (!(s.unit >= 1e-6f) || !(s.unit <= 1.0f)) return Domain::outside;
  if (s.sectors < 1 || s.sectors > 4096) return Domain::outside;
  Domain verdict = Domain::inside;
  for (const float phi : {s.fov_min, s.fov_max}) {
    const long double a = std::fabs(static_cast<long double>(phi));
    if (a > kFloatPiL) return Domain::outside;
    if (a > kPiL) verdict = Domain::borderline;
  }
  if (!(s.fov_min < s.fov_max)) return Domain::outside;
  return combine(verdict, point_in_hull(std::vector<Vec2>(c.shape.begin(), c.shape.end()), Vec2{s.x, s.y}));
}

/// The physics rules (docs/requirements.md §5 `physics`): mass, brakes, coordinates, inertia, and
/// the largest dissipation ratio rho <= 1000. rho's supremum is sampled over 1440 directions by the
/// MPFR oracle; the core bounds it per sector (docs/braking-model.md §5), so within a factor 2 of
/// the limit the rule is borderline, and a kind whose brakes all share one point of the y axis
/// (rho unbounded at the pivot) is outside.
inline Domain physics_in_domain(const VehicleConfig& c) {
  if (!c.has_physics) return Domain::inside;
  const PhysicsConfig& p = c.physics;
  if (!std::isfinite(p.mass) || !std::isfinite(p.inertia) || !std::isfinite(p.centroid.x) ||
      !std::isfinite(p.centroid.y)) {
    return Domain::outside;
  }
  if (!(p.mass > 0) || p.mass > 1e6f) return Domain::outside;
  if (p.brakes.empty() || p.brakes.size() > 16) return Domain::outside;
  for (const Brake& b : p.brakes) {
    if (!std::isfinite(b.at.x) || !std::isfinite(b.at.y) || !std::isfinite(b.c)) return Domain::outside;
    if (std::fabs(b.at.x) > 100 || std::fabs(b.at.y) > 100) return Domain::outside;
    if (static_cast<int>(b.kind) > 2) return Domain::outside;  // viscous (A3b) or not a kind
    if (!(b.c > 0) || b.c > 1e7f) return Domain::outside;
  }
  if (std::fabs(p.centroid.x) > 100 || std::fabs(p.centroid.y) > 100) return Domain::outside;
  const long double g2 = static_cast<long double>(p.centroid.x) * p.centroid.x +
                         static_cast<long double>(p.centroid.y) * p.centroid.y;
  const long double about_centroid = p.mass * g2;
  if (p.inertia < about_centroid * (1 - 1e-12L)) return Domain::outside;
  const Domain verdict = p.inertia <= about_centroid * (1 + 1e-12L) ? Domain::borderline : Domain::inside;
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
    if (count > 0 && one_point_on_axis) return Domain::outside;
  }
  const oracle::BrakingOracle star(c);
  long double sup = 0;
  const long double d = std::sqrt(radius_squared(c));
  for (int k = 0; k < 1440; ++k) {
    const double t = 2 * 3.14159265358979323846 * k / 1440;
    const reference::Mp v(std::cos(t));
    const reference::Mp w(std::sin(t) / static_cast<double>(d));
    sup = std::fmax(sup, static_cast<long double>(static_cast<double>(star.rho(v, w))));
  }
  return combine(verdict, sup > 2000 ? Domain::outside : sup > 500 ? Domain::borderline : Domain::inside);
}

/// The configuration as a whole: finite, shape, table, latency, L, scanner, physics.
inline Domain config_in_domain(const VehicleConfig& c) {
  if (!finite_config(c) || !table_and_shape_in_domain(c)) return Domain::outside;
  return combine(combine(radius_in_domain(c), scanner_in_domain(c)), physics_in_domain(c));
}

/// The rules on the braking box (SPEC §3 and the core's extension, both on alpha): |alpha| / L <
/// pi/2 at alpha_min and alpha_max, and alpha_max - alpha_min <= 2 pi (braking_angle_range_too_wide).
/// alpha is taken from BM in long double at the candidates, where its extremes are (tau is
/// non-decreasing in u for a convex table, oracle_braking.hpp); the core's float box is an outward
/// rounding of the same values, so both rules are borderline within 1e-5 relative. Call with a
/// velocity box that is not outside.
inline Domain braking_box_in_domain(const VehicleConfig& c, const VelocityBox& b) {
  using LD = long double;
  if (c.has_physics && !c.paper_braking_model) {
    // BM*'s box is an enclosure over sub-boxes (docs/braking-model.md §6), up to a few per cent
    // above BM*'s supremum: judged from a grid of BM*, borderline within 5 %.
    LD a_lo = 0, a_hi = 0;
    for (int i = 0; i <= 8; ++i) {
      for (int j = 0; j <= 8; ++j) {
        LD s = 0;
        LD a = 0;
        bm_long_double(c, b.v_min + (LD{b.v_max} - b.v_min) * i / 8, b.w_min + (LD{b.w_max} - b.w_min) * j / 8, &s, &a);
        a_lo = i + j == 0 ? a : std::fmin(a_lo, a);
        a_hi = i + j == 0 ? a : std::fmax(a_hi, a);
      }
    }
    const LD limit = static_cast<LD>(c.arc_segments) * (kPiL / 2);
    return combine(at_most(std::fmax(std::fabs(a_lo), std::fabs(a_hi)), limit, 0.05L), at_most(a_hi - a_lo, 2 * kPiL, 0.05L));
  }
  const auto candidates = [](LD lo, LD hi) {
    std::vector<LD> out{lo, hi};
    if (lo < 0 && hi > 0) out.push_back(0);
    return out;
  };
  LD a_lo = 0, a_hi = 0;
  bool first = true;
  for (const LD v : candidates(b.v_min, b.v_max)) {
    for (const LD w : candidates(b.w_min, b.w_max)) {
      LD s = 0, a = 0;
      bm_long_double(c, v, w, &s, &a);
      a_lo = first ? a : std::fmin(a_lo, a);
      a_hi = first ? a : std::fmax(a_hi, a);
      first = false;
    }
  }
  const LD limit = static_cast<LD>(c.arc_segments) * (kPiL / 2);
  const Domain verdict = at_most(std::fmax(std::fabs(a_lo), std::fabs(a_hi)), limit, 1e-5L);
  // The core compares |alpha| with L * float(pi/2) in float, itself within 1e-7 of L pi/2.
  return combine(verdict, at_most(a_hi - a_lo, 2 * kPiL, 1e-5L));
}

/// The zone's coordinates fit 2^20 units (scan_overflow, field scan.coordinates, a core rule
/// since c15529b): max |W_k.x|, |W_k.y| (C0) / unit <= 2^20; W is computed, so the rule is
/// borderline within 1e-6 relative of its limit.
inline Domain scan_coordinates_in_domain(long double largest_coordinate, float unit) {
  return at_most(largest_coordinate / static_cast<long double>(unit), 1048576.0L, 1e-6L);
}

/// Every d_j fits 2^20 units (scan_overflow): from the exact sector extents (m) of the zone. The
/// core's d_j may exceed the exact extent by 0.2 % + 1 unit (SC-1), so the rule is borderline
/// between 2^20 / 1.003 - 2 units and 2^20 (1 + 1e-6) units.
inline Domain scan_in_domain(const std::vector<long double>& extents, float unit) {
  long double largest = 0;
  for (const long double e : extents) largest = std::fmax(largest, e);
  const long double units = largest / static_cast<long double>(unit);
  constexpr long double kLimit = 1048576.0L;
  if (units > kLimit * (1 + 1e-6L)) return Domain::outside;
  if (units > kLimit / 1.003L - 2) return Domain::borderline;
  return Domain::inside;
}

struct CoreZone;

/// The rules of the domain that can be decided before the zone exists: configuration, velocity box
/// (u <= 1.5 v_m) and braking box (|alpha| / L, angle range).
Domain input_domain(const VehicleConfig& config, const VelocityBox& velocity);

/// The coordinate rule of the scan on a computed zone: max |W_k.x|, |W_k.y| against 2^20 units.
Domain scan_coordinate_rule(std::span<const Vec2> w, float unit);

/// Whether the scan rules (max |W| <= 2^20 units, d_j <= 2^20 units) are borderline for this
/// input: from the float zone computed without the scanner and its exact extents.
bool scan_rule_borderline(const VehicleConfig& config, const VelocityBox& velocity);

/// IN-1 of one run: a configuration or input inside the domain refused, or one outside answered
/// safe. For scan_overflow the scan rule is judged from the exact extents of the zone computed
/// without the scanner (same W and q); for a safe zone the scan rule is SC-1's business. A
/// borderline input passes whatever the core answers (the float core may go either way there).
Verdict judge_in1(const VehicleConfig& config, const VelocityBox& velocity, const CoreZone& core, Domain domain);

}  // namespace sams::judge
