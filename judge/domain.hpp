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

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

#include "reference/oracle_geometry.hpp"
#include "judge/verdict.hpp"
#include "sams/status.hpp"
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

/// One rule an input breaks (outside) or meets within rounding of its limit (borderline), in
/// words that name the field, index and value, with the statuses a core refusing for it may give.
struct DomainFinding {
  Domain outcome = Domain::outside;
  std::string rule;
  std::vector<Status> statuses;
};

/// Where the rules below say what they found. The fuzz targets pass none (the verdict alone, no
/// text is made); `sams replay` and the tests pass one and get every broken or borderline rule,
/// not only the first, and the rules that could not be judged because a prerequisite broke.
struct DomainLog {
  std::vector<DomainFinding> findings;
  std::vector<std::string> not_evaluated;

  /// Every status that names a broken or borderline rule (IN-1: a refusal must give one of them).
  [[nodiscard]] std::vector<Status> statuses() const;
  [[nodiscard]] std::vector<std::string> rules(Domain outcome) const;
};

/// A number in a rule's words (9 significant digits).
struct DomainText : std::string {
  explicit DomainText(long double v);
};

/// The outcome of a rule that has no borderline band.
inline Domain outside_if(bool broken) { return broken ? Domain::outside : Domain::inside; }

/// Records a rule's outcome when it is not inside; `text` is called only then, and only with a log.
template <class Text>
Domain note(DomainLog* log, Domain outcome, Text&& text, std::initializer_list<Status> statuses) {
  if (log != nullptr && outcome != Domain::inside) {
    log->findings.push_back({outcome, text(), std::vector<Status>(statuses)});
  }
  return outcome;
}
inline void not_evaluated(DomainLog* log, const char* rule) {
  if (log != nullptr) log->not_evaluated.emplace_back(rule);
}

/// The footprint: 1 ... 64 points, finite, |x|, |y| <= 100 m, D >= 1 mm (decided on D^2 against
/// the float limit squared, exact in long double: only a D^2 within 2^-60 relative is borderline).
Domain shape_in_domain(const VehicleConfig& c, DomainLog* log = nullptr);

/// The braking table: 1 ... 16 measurements, finite, v_1 >= 1 mm/s, increasing, v <= 30 m/s,
/// 0 < s <= 1000 m, s / v <= 1000 s, convex (slopes never decrease; a slope within 1e-12 relative
/// of the previous one is borderline: the cross-multiplied long double test rounds there).
Domain table_in_domain(const VehicleConfig& c, DomainLog* log = nullptr);

/// Latency in [0, 10] s and 5 <= L <= 64.
Domain timing_in_domain(const VehicleConfig& c, DomainLog* log = nullptr);

/// The scanner rules (when there is one): finite pose, unit in [1e-6, 1] m, 1 <= N <= 4096,
/// -pi <= phi_0 < phi_1 <= pi (|phi| up to the float nearest pi is borderline), the position in
/// conv(R) or on its boundary (point_in_hull).
Domain scanner_in_domain(const VehicleConfig& c, DomainLog* log = nullptr);

/// The physics rules (docs/requirements.md §5 `physics`): mass, brakes, coordinates, inertia, and
/// the largest dissipation ratio rho <= 1000. rho's supremum is sampled over 1440 directions by the
/// MPFR oracle; the core bounds it per sector (docs/braking-model.md §5), so within a factor 2 of
/// the limit the rule is borderline, and a kind whose brakes all share one point of the y axis
/// (rho unbounded at the pivot) is outside.
Domain physics_in_domain(const VehicleConfig& c, DomainLog* log = nullptr);

/// The configuration as a whole: shape, table, latency, L, scanner, physics.
Domain config_in_domain(const VehicleConfig& c, DomainLog* log = nullptr);

/// config_in_domain's verdict with the two that later rules need as their prerequisites: each
/// rule is judged once per input (the scanner's and physics' rules need the shape, the velocity
/// box's the shape and the table).
struct ConfigDomain {
  Domain shape = Domain::inside;
  Domain table = Domain::inside;
  Domain all = Domain::inside;
};
ConfigDomain config_domain(const VehicleConfig& c, DomainLog* log = nullptr);

/// The velocity box: finite, not reversed, |v| <= 30 m/s, |w| <= 20 rad/s, and u <= 1.5 v_m at
/// every corner (u convex in (v, w)): u^2 = v^2 + D^2 w^2, for BM* the energy-equivalent speed
/// u*^2 = v^2 - 2 y_g v w + (J / m) w^2 (docs/braking-model.md (3.1)); within 1e-5 relative of the
/// limit borderline (the float check may go either way). Needs a valid shape and table.
Domain velocity_in_domain(const VehicleConfig& c, const VelocityBox& b, DomainLog* log = nullptr);

/// The rules on the braking box (SPEC §3 and the core's extension, both on alpha): |alpha| / L <
/// pi/2 at alpha_min and alpha_max, and alpha_max - alpha_min <= 2 pi. alpha is taken from BM in
/// long double at the candidates, where its extremes are (tau is non-decreasing in u for a convex
/// table, oracle_braking.hpp); the core's float box is an outward rounding of the same values, so
/// both rules are borderline within 1e-5 relative. BM*'s box is an enclosure over sub-boxes
/// (docs/braking-model.md §6), up to a few per cent above BM*'s supremum: judged from a 9 x 9 grid,
/// borderline within 5 %. Call with a configuration and a velocity box that are not outside.
Domain braking_box_in_domain(const VehicleConfig& c, const VelocityBox& b, DomainLog* log = nullptr);

/// Whether p lies in conv(pts) or on its boundary. The truth comes from an own monotone chain
/// with the exact orientation and exact edge tests. The core decides with double orientations,
/// which err for points within ~2^-50 M of the boundary (M the largest coordinate) and, at mixed
/// magnitudes, build a hull that differs from the true one by that much; so a position within
/// 2^-40 M of the boundary is borderline, unless it is decided exactly: a footprint point is
/// inside, and so is a point on an edge whose orientation terms are exactly zero.
Domain point_in_hull(std::vector<Vec2> pts, const Vec2& p);

/// The exact orientation sign of three float points (oracle::orientation_sign: every float is a
/// long double, and that predicate is exact for any long double input).
inline int orientation_sign_exact(const Vec2& a, const Vec2& b, const Vec2& c) {
  return oracle::orientation_sign({a.x, a.y}, {b.x, b.y}, {c.x, c.y});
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
/// (u <= 1.5 v_m) and braking box (|alpha| / L, angle range). With a log, every rule is judged
/// that its prerequisites allow, and the scan rule on d_j (it needs the zone) is named not judged.
Domain input_domain(const VehicleConfig& config, const VelocityBox& velocity, DomainLog* log = nullptr);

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
