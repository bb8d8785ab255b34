// SPDX-License-Identifier: MIT
#include "judge/num1.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "judge/containment.hpp"
#include "judge/num2.hpp"
#include "judge/scan_extents.hpp"

namespace sams::judge {

namespace {

using reference::Mp;

/// Keeps the worst error; its name is "<what>" for a scalar, "<what>[index]<suffix>" otherwise.
void consider(Comparison* c, const char* what, int index, const char* suffix, double error) {
  // A NaN error is the worst there is and stays the worst (it compares false with everything).
  const bool worse = std::isnan(error) ? !std::isnan(c->worst_error)
                                       : (c->worst_name == "none" || error > c->worst_error);
  if (worse) {
    c->worst_error = error;
    c->worst_name = index < 0 ? std::string(what) : std::string(what) + "[" + std::to_string(index) + "]" + suffix;
    c->worst_index = index;
  }
}

/// |f - r| / bound in the reference's precision (0 or inf for a zero bound).
template <class R>
double normalised(float f, const R& r, const R& bound) {
  using std::abs;
  return bound > 0 ? static_cast<double>(abs(R(f) - r) / bound)
                   : (R(f) == r ? 0.0 : std::numeric_limits<double>::infinity());
}

template <class R>
R max_abs(const R& a, const R& b) {
  using std::abs;
  return std::max(R(abs(a)), R(abs(b)));
}

/// d_j against the exact scan of A(W_f32; q_f32): units outside [ceil((e - tol)/u), ceil((e + tol)/u)].
void judge_scan(Comparison* c, const reference::ReferenceZone<float>& f32, const ScannerConfig& scanner,
                const CompareOptions& o) {
  ScanGeometry own;
  if (o.scan == nullptr) own = scan_geometry(f32.points, f32.radius.q, scanner);
  ScanGeometry& g = o.scan != nullptr ? *o.scan : own;
  if (f32.scan.size() != g.sectors()) {
    consider(c, "d.size", -1, "", std::numeric_limits<double>::infinity());
    return;
  }
  const Real unit = scanner.unit;
  const std::size_t stride = o.depth == Depth::fast ? scan_stride(g.sectors(), g.hull.size(), o.scan_budget) : 1;
  c->exact_scan.reserve(f32.scan.size() / stride + 1);
  c->scan_errors.reserve(f32.scan.size() / stride + 1);
  for (std::size_t j = o.offset % stride; j < f32.scan.size(); j += stride) {
    const Real extent = sector_extent(g, j);
    const Real tol = oracle::kRelativeTolerance * std::max(Real(1), extent);
    const Real lo = std::ceil((extent - tol) / unit);
    const Real hi = std::ceil((extent + tol) / unit);
    const Real d = f32.scan[j];
    const double e = static_cast<double>(d < lo ? lo - d : (d > hi ? d - hi : Real(0)));
    c->exact_scan.push_back(static_cast<double>(extent / unit));
    c->scan_errors.push_back(e / kNum1ScanUnits);
    consider(c, "d", static_cast<int>(j), "", e / kNum1ScanUnits);
  }
}

}  // namespace

template <class R>
Comparison compare_zones(const reference::ReferenceZone<float>& f32, const reference::ReferenceZone<R>& ref,
                         const VehicleConfig& config, const CompareOptions& options) {
  using std::abs;
  Comparison c;
  c.status_f32 = f32.status;
  c.status_ref = ref.status;
  if (f32.status != ref.status) {
    c.worst_name = "status";
    c.worst_error = std::numeric_limits<double>::infinity();
    c.num1_holds = false;
    return c;
  }
  if (f32.status != Status::safe) {
    c.num1_holds = true;  // the same rejection: nothing to compare
    return c;
  }
  c.compared = true;
  R scale(0);
  for (const Vec2T<R>& p : ref.points) scale = std::max(scale, max_abs(p.x, p.y));
  c.scale = static_cast<double>(scale);
  const R point_bound = scale * R(kNum1PointRelative);
  c.point_bound = static_cast<double>(point_bound);
  const R alpha_scale = std::max(max_abs(ref.box.alpha_min, ref.box.alpha_max), R(kNum1AlphaFloor));
  const R alpha_bound = alpha_scale * R(kNum1PointRelative);
  c.alpha_bound = static_cast<double>(alpha_bound);
  const struct {
    const char* name;
    float f;
    const R& r;
    const R& bound;
  } scalars[5] = {{"s_min", f32.box.s_min, ref.box.s_min, point_bound},
                  {"s_max", f32.box.s_max, ref.box.s_max, point_bound},
                  {"alpha_min", f32.box.alpha_min, ref.box.alpha_min, alpha_bound},
                  {"alpha_max", f32.box.alpha_max, ref.box.alpha_max, alpha_bound},
                  {"q", f32.radius.q, ref.radius.q, point_bound}};
  for (const auto& s : scalars) {
    const double e = normalised(s.f, s.r, s.bound);
    c.scalars.push_back({s.name, static_cast<double>(s.f), static_cast<double>(s.r), e});
    consider(&c, s.name, -1, "", e);
  }
  if (f32.points.size() != ref.points.size()) {
    consider(&c, "W.size", -1, "", std::numeric_limits<double>::infinity());
  } else {
    c.point_errors.reserve(ref.points.size());
    for (std::size_t k = 0; k < ref.points.size(); ++k) {
      const double ex = normalised(f32.points[k].x, ref.points[k].x, point_bound);
      const double ey = normalised(f32.points[k].y, ref.points[k].y, point_bound);
      c.point_errors.push_back({ex, ey});
      consider(&c, "W", static_cast<int>(k), ".x", ex);
      consider(&c, "W", static_cast<int>(k), ".y", ey);
    }
  }
  if (config.has_scanner) judge_scan(&c, f32, config.scanner, options);
  c.num1_holds = c.worst_error <= 1.0;  // false for NaN
  // NUM-2: the reference zone without q_num inside the float zone.
  static thread_local std::vector<P2> inner;  // K x 32 bytes, reused per thread as in float_zone
  inner.clear();
  for (const Vec2T<R>& p : ref.points) inner.push_back({static_cast<Real>(p.x), static_cast<Real>(p.y)});
  const Real inner_q = static_cast<Real>(R(ref.radius.q_a + ref.radius.q_b));
  Num2Options o2;
  o2.depth = options.depth;
  o2.budget = options.budget;
  o2.offset = options.offset;
  o2.paired_w = f32.points;  // the same K points: the paired test is exact and fast
  const Num2Report r = options.zone != nullptr ? judge_num2(*options.zone, inner, inner_q, o2)
                                               : judge_num2(float_zone(f32), inner, inner_q, o2);
  c.num2_checked = true;
  c.num2_holds = r.verdict.passed();
  c.num2_inner_q = static_cast<double>(inner_q);
  c.num2_worst_excess = r.verdict.worst;
  c.num2_points = r.verdict.cases;
  return c;
}

template Comparison compare_zones<Mp>(const reference::ReferenceZone<float>&, const reference::ReferenceZone<Mp>&,
                                      const VehicleConfig&, const CompareOptions&);
template Comparison compare_zones<double>(const reference::ReferenceZone<float>&,
                                          const reference::ReferenceZone<double>&, const VehicleConfig&,
                                          const CompareOptions&);

Comparison compare(const VehicleConfig& config, const VelocityBox& velocity) {
  return compare_zones(reference::core_zone_f32(config, velocity), reference::reference_zone_mpfr(config, velocity),
                       config);
}

Verdict Comparison::num1() const {
  Verdict v = judged("NUM-1", num1_holds, scalars.size() + 2 * point_errors.size() + scan_errors.size(), worst_error, 1,
                     "of the bound",
                     compared ? "worst " + worst_name + " (" + std::to_string(worst_error) + " of its bound)"
                              : std::string("float32 ") + status_name(status_f32) + ", reference " + status_name(status_ref));
  if (!compared && num1_holds) v.outcome = Outcome::not_judged;
  return v;
}

Verdict Comparison::num2() const {
  Verdict v = judged("NUM-2", num2_holds, num2_points, num2_worst_excess, 0, "m",
                     "A(W_ref; q_A + q_B) with q = " + std::to_string(num2_inner_q) + " m against A(W_f32; q_f32)");
  if (!num2_checked) v.outcome = Outcome::not_judged;
  return v;
}

std::string comparison_json(const Comparison& c) {
  using nlohmann::json;
  // JSON has no inf/NaN: such an error (a status mismatch, a size mismatch) is written as null.
  const auto number = [](double x) { return std::isfinite(x) ? json(x) : json(nullptr); };
  json j;
  j["status"] = status_name(c.status_f32);
  j["reference_status"] = status_name(c.status_ref);
  j["reference_digits"] = reference::kReferenceDigits;
  j["compared"] = c.compared;
  j["scale"] = c.scale;
  j["bounds"] = {{"point", c.point_bound}, {"q", c.point_bound}, {"s", c.point_bound},
                 {"alpha", c.alpha_bound}, {"scan_units", kNum1ScanUnits}};
  json scalars = json::object();
  for (const ScalarError& s : c.scalars) {
    scalars[s.name] = {{"f32", s.f32}, {"ref", s.ref}, {"error", number(s.error)}};
  }
  j["outputs"] = scalars;
  json points = json::array();
  for (const auto& e : c.point_errors) points.push_back({number(e[0]), number(e[1])});
  j["points"] = points;
  json scan = json::array();
  for (const double e : c.scan_errors) scan.push_back(number(e));
  j["scan"] = scan;
  j["scan_reference"] = "exact scan of the float32 zone";
  j["worst"] = {{"name", c.worst_name}, {"index", c.worst_index}, {"error", number(c.worst_error)}};
  j["num1_holds"] = c.num1_holds;
  if (c.num2_checked) {
    j["num2"] = {{"holds", c.num2_holds},
                 {"inner_q", c.num2_inner_q},
                 {"worst_excess", number(c.num2_worst_excess)},
                 {"points_checked", c.num2_points}};
  }
  return j.dump();
}

}  // namespace sams::judge
