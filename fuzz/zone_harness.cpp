// SPDX-License-Identifier: MIT
#include "fuzz/zone_harness.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <limits>
#include <memory>
#include <random>
#include <string>

#include <mpfr.h>

#include "reference/oracle_scan.hpp"
#include "reference/oracle_suite.hpp"
#include "sams/vehicle.hpp"

namespace sams::fuzz {

namespace {

Vehicle& static_vehicle() {
  static const auto vehicle = std::make_unique<Vehicle>();
  return *vehicle;
}

ZoneStorage& static_storage() {
  static const auto storage = std::make_unique<ZoneStorage>();
  return *storage;
}

constexpr float kSentinel = -12345.678f;
constexpr std::int32_t kSentinelInt = -1234567;
constexpr Vec2 kSentinelPoint{kSentinel, kSentinel};

bool is_sentinel(const Vec2& p) { return p.x == kSentinel && p.y == kSentinel; }

[[noreturn]] void written_past(std::size_t i, const char* what) {
  std::fprintf(stderr, "buffer %s written at index %zu\n", what, i);
  report_finding("IN-1", "an output buffer was written past its capacity");
}

}  // namespace

CoreZone run_core(const VehicleConfig& config, const VelocityBox& velocity, BufferPlan plan) {
  CoreZone out;
  Vehicle& vehicle = static_vehicle();
  {
    FpTrap trap;
    out.prepared = prepare_vehicle(config, &vehicle, &out.diagnostic);
  }
  out.status = out.prepared;
  out.zone.status = out.prepared;
  if (out.prepared != Status::safe) return out;
  ZoneStorage& st = static_storage();
  const std::int32_t k = zone_point_count(vehicle.shape_count, vehicle.arc_segments);
  const std::int32_t sectors = vehicle.has_scanner ? vehicle.scanner.config.sectors : 0;
  std::size_t sizes[5] = {static_cast<std::size_t>(k), static_cast<std::size_t>(k),
                          static_cast<std::size_t>(hull_capacity(k)),
                          vehicle.has_scanner ? static_cast<std::size_t>(k) : 0u, static_cast<std::size_t>(sectors)};
  if (plan.short_one) {
    int which = plan.which % 5;
    if (sizes[which] == 0) which = 0;  // no scanner: shorten W instead
    --sizes[which];
    // Everything the core may write carries a sentinel: a refusal must leave it all untouched.
    std::fill_n(st.points.begin(), sizes[0] + 1, kSentinelPoint);
    std::fill_n(st.scratch.begin(), sizes[1] + 1, kSentinelPoint);
    std::fill_n(st.hull.begin(), sizes[2] + 1, kSentinelPoint);
    std::fill_n(st.scan.begin(), sizes[4] + 1, kSentinelInt);
  } else {  // the element after each buffer
    if (sizes[0] < st.points.size()) st.points[sizes[0]] = kSentinelPoint;
    if (sizes[1] < st.scratch.size()) st.scratch[sizes[1]] = kSentinelPoint;
    if (sizes[2] < st.hull.size()) st.hull[sizes[2]] = kSentinelPoint;
    if (sizes[4] < st.scan.size()) st.scan[sizes[4]] = kSentinelInt;
  }
  if (sizes[3] < st.sampling.size()) st.sampling[sizes[3]].x = kSentinel;
  const ZoneBuffers buffers{std::span<Vec2>(st.points.data(), sizes[0]), std::span<Vec2>(st.scratch.data(), sizes[1]),
                            std::span<Vec2>(st.hull.data(), sizes[2]),
                            std::span<SamplingVertexOf<float>>(st.sampling.data(), sizes[3]),
                            std::span<std::int32_t>(st.scan.data(), sizes[4])};
  Zone zone;
  {
    FpTrap trap;
    out.status = compute_zone(vehicle, velocity, buffers, &zone, &out.diagnostic);
  }
  out.zone.status = out.status;
  if (sizes[0] < st.points.size() && !is_sentinel(st.points[sizes[0]])) written_past(sizes[0], "points");
  if (sizes[1] < st.scratch.size() && !is_sentinel(st.scratch[sizes[1]])) written_past(sizes[1], "scratch");
  if (sizes[2] < st.hull.size() && !is_sentinel(st.hull[sizes[2]])) written_past(sizes[2], "hull");
  if (sizes[3] < st.sampling.size() && st.sampling[sizes[3]].x != kSentinel) written_past(sizes[3], "sampling");
  if (sizes[4] < st.scan.size() && st.scan[sizes[4]] != kSentinelInt) written_past(sizes[4], "scan");
  if (plan.short_one) {
    if (out.status != Status::capacity_exceeded) {
      std::fprintf(stderr, "status %s with a buffer one element short\n", status_name(out.status));
      report_finding("IN-1", "a too small buffer was not refused with capacity_exceeded");
    }
    for (std::size_t i = 0; i < sizes[0]; ++i) if (!is_sentinel(st.points[i])) written_past(i, "points (refused run)");
    for (std::size_t i = 0; i < sizes[1]; ++i) if (!is_sentinel(st.scratch[i])) written_past(i, "scratch (refused run)");
    for (std::size_t i = 0; i < sizes[2]; ++i) if (!is_sentinel(st.hull[i])) written_past(i, "hull (refused run)");
    for (std::size_t i = 0; i < sizes[4]; ++i) if (st.scan[i] != kSentinelInt) written_past(i, "scan (refused run)");
    return out;
  }
  if (out.status != Status::safe) return out;
  out.zone.box = zone.box;
  out.zone.radius = zone.radius;
  if (zone.point_count != k || zone.hull_count < 1 || zone.hull_count > k || zone.scan_count != sectors) {
    report_finding("IN-1", "the zone's counts disagree with the buffers (K, hull, N)");
  }
  out.zone.points.assign(st.points.begin(), st.points.begin() + zone.point_count);
  out.zone.hull.assign(st.hull.begin(), st.hull.begin() + zone.hull_count);
  out.zone.scan.assign(st.scan.begin(), st.scan.begin() + zone.scan_count);
  return out;
}

Domain input_domain(const VehicleConfig& config, const VelocityBox& velocity) {
  const Domain c = config_in_domain(config);
  if (c == Domain::outside) return c;
  if (!finite_box(velocity)) return Domain::outside;
  const Domain v = velocity_in_domain(config, velocity);
  if (v == Domain::outside) return v;
  return combine(combine(c, v), braking_box_in_domain(config, velocity));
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
                             Real* largest) {
  VehicleConfig no_scan = config;
  no_scan.has_scanner = false;
  const CoreZone plain = run_core(no_scan, velocity);
  if (plain.status != Status::safe) return false;
  ScanGeometry g = scan_geometry(plain.zone.points, plain.zone.radius.q, config.scanner);
  std::vector<long double> extents;
  for (std::size_t j = 0; j + 1 < g.angles.size(); ++j) extents.push_back(sector_extent(g, j));
  *largest = extents.empty() ? 0 : *std::max_element(extents.begin(), extents.end());
  *rule = combine(scan_coordinate_rule(plain.zone.points, config.scanner.unit),
                  scan_in_domain(extents, config.scanner.unit));
  return true;
}

}  // namespace

bool scan_rule_borderline(const VehicleConfig& config, const VelocityBox& velocity) {
  Domain rule = Domain::inside;
  Real largest = 0;
  return scan_rule_of_plain_zone(config, velocity, &rule, &largest) && rule == Domain::borderline;
}

void judge_domain(const VehicleConfig& config, const VelocityBox& velocity, const CoreZone& core, Domain domain) {
  const Domain config_domain = config_in_domain(config);
  if (core.prepared != Status::safe) {
    if (config_domain == Domain::inside) {
      std::fprintf(stderr, "prepare_vehicle: %s (field %s, index %d)\n", status_name(core.prepared),
                   core.diagnostic.field ? core.diagnostic.field : "-", core.diagnostic.index);
      report_finding("IN-1", "a configuration inside SPEC §3 was rejected");
    }
    return;
  }
  if (config_domain == Domain::outside) report_finding("IN-1", "a configuration outside SPEC §3 was accepted");
  if (core.status == Status::safe) {
    if (domain == Domain::outside) report_finding("IN-1", "an input outside SPEC §3 answered safe");
    return;
  }
  if (domain != Domain::inside) return;
  if (core.status == Status::scan_overflow && config.has_scanner) {
    Domain rule = Domain::inside;
    Real largest = 0;
    if (!scan_rule_of_plain_zone(config, velocity, &rule, &largest)) {
      report_finding("IN-1", "scan_overflow, but the zone without the scanner is refused");
    }
    if (rule != Domain::inside) return;
    std::fprintf(stderr, "largest exact extent %.9Lg m = %.9Lg units\n", largest,
                 largest / static_cast<Real>(config.scanner.unit));
  }
  std::fprintf(stderr, "compute_zone: %s (field %s, index %d, value %.9g, limit %.9g)\n", status_name(core.status),
               core.diagnostic.field ? core.diagnostic.field : "-", core.diagnostic.index, core.diagnostic.value,
               core.diagnostic.limit);
  report_finding("IN-1", "an input inside SPEC §3 was rejected");
}

// --- Hull ------------------------------------------------------------------------------------

// --- SC-1 ------------------------------------------------------------------------------------

namespace {

/// Whether the direction (an angle) lies in the closed sector [a0, a1], modulo 2 pi (as
/// oracle_scan.cpp decides it).
bool in_sector(Real direction, Real a0, Real a1) {
  const Real turn = 2 * oracle::kPi;
  const Real width = a1 - a0;
  Real offset = direction - a0;
  offset -= turn * std::floor(offset / turn);
  return offset <= width || width >= turn;
}

/// Far exit distance of A(hull; q) along the ray at angle phi: the largest intersection with a
/// vertex disk or an offset edge (oracle::ray_extent, with the offset edges precomputed).
Real ray_exit(const ScanGeometry& g, Real phi) {
  const P2 u{std::cos(phi), std::sin(phi)};
  Real best = -std::numeric_limits<Real>::infinity();
  const Real q2 = g.q * g.q;
  for (const P2& p : g.hull) {
    const Real across = oracle::cross(u, p);
    const Real disc = q2 - across * across;
    if (disc >= 0) best = std::max(best, oracle::dot(p, u) + std::sqrt(disc));
  }
  for (std::size_t i = 0; i < g.edges.size(); ++i) {
    const P2& e = g.edges[i];
    const Real den = oracle::cross(u, e);
    if (den == 0) continue;
    const Real t = oracle::cross(g.offsets[i], e) / den;
    const Real mu = oracle::cross(g.offsets[i], u) / den;
    if (mu >= 0 && mu <= 1 && t >= 0) best = std::max(best, t);
  }
  return best;
}

}  // namespace

ScanGeometry scan_geometry(std::span<const Vec2> w, float q, const ScannerConfig& scanner) {
  std::vector<P2> points;
  points.reserve(w.size());
  for (const Vec2& p : w) points.push_back({p.x, p.y});
  return scan_geometry_of_hull(exact_hull(points), q, scanner);
}

ScanGeometry scan_geometry_of_hull(std::span<const P2> hull_c0, Real q, const ScannerConfig& scanner) {
  ScanGeometry g;
  // The hull in the scanner frame is the rigid image of the hull in C0 (the rotation's rounding,
  // ~1e-19 of the coordinates, changes no extent beyond the oracle's tolerance); vertices that
  // the rounding makes equal are merged, so that no edge has length zero.
  for (const P2& p : oracle::to_scanner_frame(hull_c0, scanner)) {
    if (g.hull.empty() || p.x != g.hull.back().x || p.y != g.hull.back().y) g.hull.push_back(p);
  }
  while (g.hull.size() > 1 && g.hull.front().x == g.hull.back().x && g.hull.front().y == g.hull.back().y) g.hull.pop_back();
  g.q = q;
  const std::size_t h = g.hull.size();
  for (std::size_t i = 0; i < h; ++i) {
    const P2& p = g.hull[i];
    g.norms.push_back(oracle::norm(p));
    g.directions.push_back(std::atan2(p.y, p.x));
    g.farthest = std::max(g.farthest, g.norms.back() + g.q);
    if (h >= 2) {
      const P2 e = g.hull[(i + 1) % h] - p;
      g.edges.push_back(e);
      g.offsets.push_back(p + (g.q / oracle::norm(e)) * P2{e.y, -e.x});  // outward offset of a ccw edge
    }
  }
  g.angles = oracle::sector_angles(scanner);
  const std::size_t n = g.angles.size() - 1;
  g.rays.assign(n + 1, 0);
  g.ray_done.assign(n + 1, 0);
  // Vertex peaks: the sector index of each vertex direction from its angle, then the exact
  // closed-sector test on the neighbours (a direction on a boundary belongs to both sectors).
  g.peaks.assign(n, {});
  const Real phi0 = g.angles.front();
  const Real width = (g.angles.back() - phi0) / static_cast<Real>(n);
  const Real turn = 2 * oracle::kPi;
  for (std::size_t i = 0; i < h; ++i) {
    if (!(g.norms[i] > 0)) continue;  // a vertex at the scanner: its disk's q is met by every ray
    Real offset = g.directions[i] - phi0;
    offset -= turn * std::floor(offset / turn);
    const long guess = width > 0 ? static_cast<long>(std::floor(offset / width)) : 0;
    const auto test = [&](long j) {
      if (j < 0 || j >= static_cast<long>(n)) return;
      const std::size_t k = static_cast<std::size_t>(j);
      if (in_sector(g.directions[i], g.angles[k], g.angles[k + 1])) g.peaks[k].push_back(i);
    };
    if (n <= 8) {  // a few wide sectors: test every one
      for (long j = 0; j < static_cast<long>(n); ++j) test(j);
    } else {
      for (long j = guess - 2; j <= guess + 2; ++j) test(j);
      // A full circle's ends are the same direction: the first and last sectors by wrapping.
      for (long j : {0L, 1L, static_cast<long>(n) - 2, static_cast<long>(n) - 1}) {
        if (j < guess - 2 || j > guess + 2) test(j);
      }
    }
  }
  return g;
}

Real sector_extent(ScanGeometry& g, std::size_t j) {
  for (const std::size_t k : {j, j + 1}) {
    if (!g.ray_done[k]) {
      g.rays[k] = ray_exit(g, g.angles[k]);
      g.ray_done[k] = 1;
    }
  }
  Real best = std::max(g.rays[j], g.rays[j + 1]);
  for (const std::size_t i : g.peaks[j]) best = std::max(best, g.norms[i] + g.q);
  return best;
}

ScanCheck judge_scan(ScanGeometry& g, std::span<const std::int32_t> scan, const ScannerConfig& scanner,
                     std::size_t first, std::size_t stride) {
  ScanCheck r;
  r.worst_shortfall_units = -std::numeric_limits<Real>::infinity();
  r.worst_excess_units = -std::numeric_limits<Real>::infinity();
  const Real unit = scanner.unit;
  if (scan.size() + 1 != g.angles.size()) report_finding("SC-1", "the scan has not N sectors");
  for (std::size_t j = first; j < scan.size(); j += std::max<std::size_t>(stride, 1)) {
    const Real extent = sector_extent(g, j);
    r.largest_extent = std::max(r.largest_extent, extent);
    const Real given = static_cast<Real>(scan[j]) * unit;
    const Real tol = oracle::kRelativeTolerance * std::max(Real(1), extent);
    const Real shortfall = (extent - given - tol) / unit;
    if (shortfall > r.worst_shortfall_units) {
      r.worst_shortfall_units = shortfall;
      r.worst_short = static_cast<int>(j);
    }
    const Real excess = (given - (extent * Real(1.002L) + unit)) / unit;
    if (excess > r.worst_excess_units) {
      r.worst_excess_units = excess;
      r.worst_excess = static_cast<int>(j);
    }
    ++r.checked;
  }
  if (r.worst_shortfall_units > 0) {
    const std::size_t j = static_cast<std::size_t>(r.worst_short);
    std::fprintf(stderr, "sector %zu: d = %d units of %.9g m, exact extent %.12Lg m (short by %.3Lg units); hull %zu, q %.9Lg\n",
                 j, scan[j], static_cast<double>(scanner.unit), sector_extent(g, j), r.worst_shortfall_units,
                 g.hull.size(), g.q);
    report_finding("SC-1", "a sector distance does not cover A(W; q) in its sector");
  }
  if (r.worst_excess_units > 0) {
    const std::size_t j = static_cast<std::size_t>(r.worst_excess);
    std::fprintf(stderr, "sector %zu: d = %d units of %.9g m, exact extent %.12Lg m (%.3Lg units above 0.2 %% + 1)\n", j,
                 scan[j], static_cast<double>(scanner.unit), sector_extent(g, j), r.worst_excess_units);
    report_finding("SC-1", "a sector distance exceeds the exact extent by more than 0.2 % + 1 unit");
  }
  return r;
}

ScanNum1 judge_scan_num1(const reference::ReferenceZone<float>& f, std::span<const std::int32_t> ref_scan,
                         std::span<const P2> ref_points, Real ref_q, const ScannerConfig& scanner,
                         const char* reference) {
  static const bool strict = [] {
    const char* v = std::getenv("SAMS_FUZZ_STRICT_NUM1");
    return v != nullptr && v[0] == '1';
  }();
  ScanNum1 r;
  if (f.scan.size() != ref_scan.size()) report_finding("NUM-1", "the float32 and reference scans differ in N");
  ScanGeometry gf, gr;
  bool built = false;
  for (std::size_t j = 0; j < ref_scan.size(); ++j) {
    const Real diff = std::fabs(static_cast<Real>(f.scan[j]) - static_cast<Real>(ref_scan[j]));
    if (diff <= 1) continue;
    if (!built) {  // only on a breach: O((N + hull) hull) each
      gf = scan_geometry(f.points, f.radius.q, scanner);
      gr = scan_geometry_of_hull(exact_hull(ref_points), ref_q, scanner);
      built = true;
    }
    judge_scan(gf, f.scan, scanner, j, f.scan.size());
    const Real ef = sector_extent(gf, j) / scanner.unit;
    const Real er = sector_extent(gr, j) / scanner.unit;
    const Real given = static_cast<Real>(ref_scan[j]);
    if (given > er * 1.002L + 1 + 1e-6L * er || given < er * (1 - 1e-12L)) {
      std::fprintf(stderr, "sector %zu: %s d = %d units, exact extent of its zone %.9Lg units\n", j, reference,
                   ref_scan[j], er);
      static std::string what;
      what = std::string("d_j of the ") + reference + " instantiation " +
             (given < er ? "does not cover its zone (a reference fault)"
                         : "exceeds its zone's exact extent by more than 0.2 % + 1 unit");
      report_finding("SC-1", what.c_str());
    }
    // (1 + 2^-19): the sweep raises each extent by 2^-20 before its ceiling, on both sides.
    const Real bound = strict ? Real(1) : 1 + std::fabs(ef - er) * (1 + Real(1.9073486328125e-06L));
    if (diff <= bound) {
      ++r.widened;
      continue;
    }
    if (r.worst < 0 || diff - bound > r.excess) {
      r.worst = static_cast<long>(j);
      r.excess = diff - bound;
      r.float_extent = ef;
      r.ref_extent = er;
    }
  }
  return r;
}

void cross_check_extents(ScanGeometry& g, const ScannerConfig& scanner) {
  // oracle::sector_extents costs O(N x hull) trig and hypot calls: a self-check on small scans.
  if ((g.angles.size()) * std::max<std::size_t>(g.hull.size(), 1) > 100000) return;
  const std::vector<Real> exact = oracle::sector_extents(g.hull, g.q, scanner);
  for (std::size_t j = 0; j < exact.size(); ++j) {
    const Real mine = sector_extent(g, j);
    if (std::fabs(mine - exact[j]) > 1e-12L * std::max<Real>(1, exact[j])) {
      std::fprintf(stderr, "sector %zu: harness %.15Lg, oracle::sector_extents %.15Lg\n", j, mine, exact[j]);
      report_finding("harness", "the harness's sector extent disagrees with oracle::sector_extents");
    }
  }
}

std::size_t scan_stride(std::size_t sectors, std::size_t hull, std::size_t budget) {
  const std::size_t work = (sectors + 1) * std::max<std::size_t>(hull, 1);
  return work <= budget ? 1 : (work + budget - 1) / budget;
}

std::uint32_t input_hash(const std::uint8_t* data, std::size_t size) {
  std::uint32_t h = 2166136261u;
  for (std::size_t i = 0; i < size; ++i) h = (h ^ data[i]) * 16777619u;
  return h;
}

// --- Containment -------------------------------------------------------------------------------

FastZone::FastZone(std::span<const P2> points, Real q) : hull_(exact_hull(points)), q_(q) {
  scale_ = std::max(Real(1), std::fabs(q));  // as oracle::ConvexZone
  for (const P2& p : points) scale_ = std::max({scale_, std::fabs(p.x), std::fabs(p.y)});
  margin_ = 1e-9 * static_cast<double>(scale_);
  const std::size_t h = hull_.size();
  if (h >= 3) {
    normals_.reserve(h);
    for (std::size_t i = 0; i < h; ++i) {
      const P2 e = hull_[(i + 1) % h] - hull_[i];
      const Real len = oracle::norm(e);
      normals_.push_back({e.y / len, -e.x / len});
      hx_.push_back(static_cast<double>(hull_[i].x));
      hy_.push_back(static_cast<double>(hull_[i].y));
      nx_.push_back(static_cast<double>(normals_.back().x));
      ny_.push_back(static_cast<double>(normals_.back().y));
    }
  }
}

namespace {

/// Distance from x to the segment [a, b] (oracle::segment_distance's formula, with a square root
/// of the sum of squares instead of hypot: no overflow below 1e2000, and 10 times faster).
template <class T, class Pt>
T segment_distance_fast(Pt x, Pt a, Pt b) {
  const T ex = b.x - a.x, ey = b.y - a.y, px = x.x - a.x, py = x.y - a.y;
  const T len2 = ex * ex + ey * ey;
  const T t = len2 > 0 ? std::clamp((px * ex + py * ey) / len2, T(0), T(1)) : T(0);
  const T dx = px - t * ex, dy = py - t * ey;
  return std::sqrt(dx * dx + dy * dy);
}

struct D2 {
  double x, y;
};

}  // namespace

Real FastZone::distance(P2 x) const {
  const std::size_t h = hull_.size();
  if (h < 3) return oracle::hull_distance(hull_, x);
  // oracle::hull_distance's decision (inside iff every cross >= 0) and distance (the minimum
  // over edges of the segment distance), over the edges that can matter: those whose line the
  // point is near or beyond by the double pass (an edge the point is far inside has a positive
  // cross, and the nearest boundary point of a point outside lies on an edge whose line the
  // point is not inside of).
  const double xd = static_cast<double>(x.x), yd = static_cast<double>(x.y);
  bool inside = true;
  Real best = std::numeric_limits<Real>::infinity();
  for (std::size_t i = 0; i < h; ++i) {
    if (nx_[i] * (xd - hx_[i]) + ny_[i] * (yd - hy_[i]) < -margin_) continue;
    const P2& a = hull_[i];
    const P2& b = hull_[(i + 1) % h];
    if (!(oracle::cross(b - a, x - a) >= 0)) inside = false;
    best = std::min(best, segment_distance_fast<Real>(x, a, b));
  }
  return inside ? 0 : best;
}

Real FastZone::excess(P2 x) const {
  const Real tolerance = oracle::kRelativeTolerance * std::max({scale_, std::fabs(x.x), std::fabs(x.y)});
  const std::size_t h = hull_.size();
  if (h >= 3) {
    // A first pass in double sorts out the points whose verdict is plain: far inside every edge
    // line (distance 0), or within q of the hull by far more than double's rounding. Their value
    // is double's (the sign is certain); everything within 1e-9 of the scale of the zone's
    // boundary is decided in long double.
    const double xd = static_cast<double>(x.x), yd = static_cast<double>(x.y);
    double worst = -INFINITY;
    for (std::size_t i = 0; i < h; ++i) worst = std::max(worst, nx_[i] * (xd - hx_[i]) + ny_[i] * (yd - hy_[i]));
    if (worst < -margin_) return -q_ - tolerance;      // inside conv(W)
    if (worst <= margin_) return distance(x) - q_ - tolerance;  // on its boundary
    double near = INFINITY;  // outside conv(W): the distance from the edges the point is beyond
    for (std::size_t i = 0; i < h; ++i) {
      if (nx_[i] * (xd - hx_[i]) + ny_[i] * (yd - hy_[i]) < -margin_) continue;
      const std::size_t j = (i + 1) % h;
      near = std::min(near, segment_distance_fast<double>(D2{xd, yd}, D2{hx_[i], hy_[i]}, D2{hx_[j], hy_[j]}));
    }
    const double qd = static_cast<double>(q_);
    if (near - qd < -margin_ || near - qd > margin_) return static_cast<Real>(near) - q_ - tolerance;
  }
  return distance(x) - q_ - tolerance;
}

FastZone float_zone(const reference::ReferenceZone<float>& zone) {
  std::vector<P2> w;
  w.reserve(zone.points.size());
  for (const Vec2& p : zone.points) w.push_back({p.x, p.y});
  return FastZone(w, zone.radius.q);
}

void cross_check_zone(const FastZone& fast, std::span<const P2> w, Real q, std::span<const P2> queries) {
  // oracle::hull_distance on FastZone's own hull (not an oracle::ConvexZone built from it: when it
  // re-hulled with the old gift wrapping it decided a needle's points differently, a harness
  // finding), with ConvexZone's tolerance.
  Real scale = std::max(Real(1), std::fabs(q));
  for (const P2& p : w) scale = std::max({scale, std::fabs(p.x), std::fabs(p.y)});
  // At most ~256 queries (oracle::hull_distance costs a hypot per edge): a self-check.
  const std::size_t stride = std::max<std::size_t>(queries.size() / 256, 1);
  for (std::size_t i = 0; i < queries.size(); i += stride) {
    const P2& x = queries[i];
    const Real tolerance = oracle::kRelativeTolerance * std::max({scale, std::fabs(x.x), std::fabs(x.y)});
    const Real e = oracle::hull_distance(fast.hull(), x) - q - tolerance;
    const Real f = fast.excess(x);
    // Both sides of zero alike, and the same value wherever the fast form is exact (<= q).
    if ((e > 0) != (f > 0) || (f <= 0 && std::fabs(e - f) > 1e-12L * std::max<Real>(1, std::fabs(e)))) {
      std::fprintf(stderr, "point (%.15Lg, %.15Lg): FastZone excess %.6Lg, oracle::hull_distance %.6Lg\n", x.x, x.y, f, e);
      report_finding("harness", "FastZone disagrees with oracle::hull_distance on its hull");
    }
  }
}

RigidMotion rigid_motion(Real s, Real alpha) {
  const Real half = alpha / 2;
  const Real x2 = half * half;
  const Real sinc = std::fabs(half) < Real(1e-2) ? 1 - x2 / 6 * (1 - x2 / 20 * (1 - x2 / 42 * (1 - x2 / 72)))
                                                 : std::sin(half) / half;
  const Real length = s * sinc;
  RigidMotion m;
  m.c = std::cos(alpha);
  m.s = std::sin(alpha);
  m.tx = length * std::cos(half);
  m.ty = length * std::sin(half);
  return m;
}

void cross_check_motion(std::span<const P2> footprint, Real s, Real alpha) {
  const RigidMotion m = rigid_motion(s, alpha);
  for (const P2& p : footprint) {
    const P2 a = m.apply(p);
    const P2 b = oracle::motion(s, alpha, p);
    const Real scale = std::max({Real(1), std::fabs(s), std::fabs(p.x), std::fabs(p.y)});
    if (oracle::norm(a - b) > 1e-15L * scale) {
      std::fprintf(stderr, "T(%.15Lg, %.15Lg) (%.9Lg, %.9Lg): harness (%.18Lg, %.18Lg), oracle (%.18Lg, %.18Lg)\n", s,
                   alpha, p.x, p.y, a.x, a.y, b.x, b.y);
      report_finding("harness", "rigid_motion disagrees with oracle::motion");
    }
  }
}

namespace {

struct SweepWorst {
  Real excess = -std::numeric_limits<Real>::infinity();
  Real s = 0, alpha = 0, lambda = 0;
  P2 footprint{}, image{};
};

void sweep(std::span<const P2> footprint, Real s, Real alpha, const FastZone& zone, std::span<const Real> lambdas,
           SweepWorst* worst) {
  for (const Real lambda : lambdas) {
    const RigidMotion m = rigid_motion(lambda * s, lambda * alpha);
    for (const P2& p : footprint) {
      const P2 image = m.apply(p);
      const Real e = zone.excess(image);
      if (e > worst->excess) *worst = {e, s, alpha, lambda, p, image};
    }
  }
}

[[noreturn]] void report_sweep(const char* requirement, const char* what, const SweepWorst& w) {
  std::fprintf(stderr, "%s: s=%.12Lg alpha=%.12Lg lambda=%.6Lg footprint (%.9Lg, %.9Lg) -> (%.12Lg, %.12Lg) excess %.6Lg m\n",
               requirement, w.s, w.alpha, w.lambda, w.footprint.x, w.footprint.y, w.image.x, w.image.y, w.excess);
  report_finding(requirement, what);
}

}  // namespace

namespace {

std::vector<Real> lambda_grid(const SweepPlan& plan, std::mt19937_64& rng) {
  std::vector<Real> lambdas;
  const int nl = std::max(plan.lambdas, 2);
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

void judge_containment(const VehicleConfig& config, const VelocityBox& velocity,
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
  std::mt19937_64 rng(1);
  const std::vector<Real> lambdas = lambda_grid(plan, rng);
  // SZ-2: (s, alpha) over the float braking box.
  const BrakingBoxT<Real> box{zone.box.s_min, zone.box.s_max, zone.box.alpha_min, zone.box.alpha_max};
  const SweepWorst sz2 = sweep_box(footprint, box, a, plan, rng, lambdas);
  if (sz2.excess > 0) report_sweep("SZ-2", "a motion of the braking box leaves A(W; q)", sz2);
  // SZ-3: (v, w) over the velocity box through BM in long double (latency included).
  const int gv = std::max(plan.velocity_grid, 1) + 1;
  SweepWorst sz3;
  const std::span<const Real> grid_lambdas(lambdas.data(), static_cast<std::size_t>(std::max(plan.lambdas, 2)));
  for (int i = 0; i < gv; ++i) {
    for (int j = 0; j < gv; ++j) {
      LD s, al;
      bm_long_double(config, grid_point(velocity.v_min, velocity.v_max, i, gv), grid_point(velocity.w_min, velocity.w_max, j, gv),
                     &s, &al);
      sweep(footprint, s, al, a, grid_lambdas, &sz3);
    }
  }
  if (sz3.excess > 0) report_sweep("SZ-3", "the area swept while braking from the velocity box leaves A(W; q)", sz3);
}

void judge_box_sweep(const VehicleConfig& config, const FastZone& zone, const BrakingBoxT<Real>& box,
                     const SweepPlan& plan, const char* requirement) {
  const std::vector<P2> footprint = oracle::footprint_samples(config.shape, plan.per_edge);
  std::mt19937_64 rng(1);
  const std::vector<Real> lambdas = lambda_grid(plan, rng);
  const SweepWorst w = sweep_box(footprint, box, zone, plan, rng, lambdas);
  if (w.excess > 0) report_sweep(requirement, "a motion of the braking box leaves the zone", w);
}

void judge_sz1(const VehicleConfig& config, std::span<const P2> w_ref, const BrakingBoxT<Real>& box, const SweepPlan& plan) {
  const std::size_t n = config.shape.size();
  const std::size_t per_motion = n * static_cast<std::size_t>(config.arc_segments + 1);
  if (w_ref.size() != n + 4 * per_motion) report_finding("SZ-1", "the reference W has not n + 4 n (L + 1) points");
  const std::vector<P2> footprint = oracle::footprint_samples(config.shape, plan.per_edge);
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
      if (worst.excess > 0) report_sweep("SZ-1", "a motion leaves conv(R u its step-2 points)", worst);
      ++block;
    }
  }
}

namespace {

/// oracle::buffered_boundary(hull, r, 16, 0.01, 9), the same points, with the arcs stepped by a
/// rotation instead of a cos/sin per point (its drift over one turn, ~1e-17 r, is far inside the
/// oracle's tolerance of 1e-15 of the scale).
std::vector<P2> boundary_samples(std::span<const P2> hull, Real r) {
  constexpr int kDirections = 16;
  constexpr Real kArcStep = 0.01L;
  constexpr int kPerEdge = 9;
  static const auto directions = [] {
    std::vector<P2> d;
    for (int k = 0; k < kDirections; ++k) {
      const Real a = 2 * oracle::kPi * k / kDirections;
      d.push_back({std::cos(a), std::sin(a)});
    }
    return d;
  }();
  std::vector<P2> out;
  const std::size_t h = hull.size();
  if (h == 0) return out;
  const auto arc = [&](P2 centre, P2 start, Real sweep) {
    const int steps = std::max(1, static_cast<int>(std::ceil(sweep / kArcStep)));
    const Real c = std::cos(sweep / steps), s = std::sin(sweep / steps);
    P2 u = start;
    for (int k = 0; k <= steps; ++k) {
      out.push_back(centre + r * u);
      u = {c * u.x - s * u.y, s * u.x + c * u.y};
    }
  };
  for (const P2& p : hull) {
    for (const P2& d : directions) out.push_back(p + r * d);
  }
  if (h == 1) {
    arc(hull[0], P2{1, 0}, 2 * oracle::kPi);
    return out;
  }
  std::vector<P2> normal(h);
  for (std::size_t i = 0; i < h; ++i) {
    const P2 e = hull[(i + 1) % h] - hull[i];
    const Real len = oracle::norm(e);
    normal[i] = {e.y / len, -e.x / len};
  }
  for (std::size_t i = 0; i < h; ++i) {
    const P2 n0 = normal[(i + h - 1) % h];
    const P2 n1 = normal[i];
    Real sweep = std::atan2(n1.y, n1.x) - std::atan2(n0.y, n0.x);
    while (sweep < 0) sweep += 2 * oracle::kPi;
    arc(hull[i], n0, sweep);
    const P2 a = hull[i] + r * n1;
    const P2 e = hull[(i + 1) % h] - hull[i];
    for (int k = 0; k < kPerEdge; ++k) out.push_back(a + (Real(k) / (kPerEdge - 1)) * e);
  }
  return out;
}

}  // namespace

Real paired_containment_excess(const FastZone& outer, std::span<const Vec2> w, std::span<const Vec2T<double>> inner,
                               Real inner_q, P2* worst, std::size_t budget, std::uint32_t offset) {
  if (w.size() != inner.size() || !(inner_q <= outer.q())) {
    std::vector<P2> points;
    points.reserve(inner.size());
    for (const Vec2T<double>& p : inner) points.push_back({p.x, p.y});
    return containment_excess(outer, points, inner_q, worst, budget, offset);
  }
  const Real slack = outer.q() - inner_q;
  Real best = -std::numeric_limits<Real>::infinity();
  std::vector<std::size_t> hard;
  for (std::size_t k = 0; k < inner.size(); ++k) {
    // Both points are exact in long double, whose range holds the squares of any double
    // difference: the distance rounds by a few 2^-64 relative.
    const Real dx = static_cast<Real>(inner[k].x) - static_cast<Real>(w[k].x);
    const Real dy = static_cast<Real>(inner[k].y) - static_cast<Real>(w[k].y);
    const Real bound = std::sqrt(dx * dx + dy * dy) * (1 + 0x1p-60L) - slack;
    if (bound <= 0) {
      if (bound > best) {
        best = bound;
        *worst = P2{inner[k].x, inner[k].y};
      }
    } else {
      hard.push_back(k);
    }
  }
  const std::size_t work = hard.size() * std::max<std::size_t>(outer.hull().size(), 1);
  const std::size_t stride = work <= budget ? 1 : (work + budget - 1) / budget;
  for (std::size_t i = offset % stride; i < hard.size(); i += stride) {
    const P2 p{inner[hard[i]].x, inner[hard[i]].y};
    const Real e = outer.excess(p) + inner_q;
    if (e > best) {
      best = e;
      *worst = p;
    }
  }
  return best;
}

Real containment_excess(const FastZone& outer, std::span<const P2> inner, Real inner_q, P2* worst,
                        std::size_t budget, std::uint32_t offset) {
  const std::vector<P2> hull = exact_hull(inner);
  Real best = -std::numeric_limits<Real>::infinity();
  const std::vector<P2> samples = boundary_samples(hull, inner_q);
  const std::size_t work = samples.size() * std::max<std::size_t>(outer.hull().size(), 1);
  const std::size_t stride = work <= budget ? 1 : (work + budget - 1) / budget;
  for (std::size_t i = offset % stride; i < samples.size(); i += stride) {
    const P2& p = samples[i];
    const Real e = outer.excess(p);
    if (e > best) {
      best = e;
      *worst = p;
    }
  }
  return best;
}

}  // namespace sams::fuzz
