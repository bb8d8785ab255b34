// SPDX-License-Identifier: MIT
#include "reference/compare.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "reference/oracle_geometry.hpp"
#include "reference/oracle_suite.hpp"

namespace sams::reference {

namespace {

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

}  // namespace

Comparison compare_zones(const ReferenceZone<float>& f32, const ReferenceZone<Mp>& ref) {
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
  Mp scale(0);
  for (const Vec2T<Mp>& p : ref.points) {
    scale = std::max({scale, Mp(abs(p.x)), Mp(abs(p.y))});
  }
  c.scale = static_cast<double>(scale);
  const Mp point_bound = scale / 1000;
  c.point_bound = static_cast<double>(point_bound);
  const Mp alpha_scale = std::max({Mp(abs(ref.box.alpha_min)), Mp(abs(ref.box.alpha_max)), Mp("1e-3")});
  const Mp alpha_bound = alpha_scale / 1000;
  c.alpha_bound = static_cast<double>(alpha_bound);
  const auto normalised = [](float f, const Mp& r, const Mp& bound) {
    return bound > 0 ? static_cast<double>(abs(Mp(f) - r) / bound)
                     : (Mp(f) == r ? 0.0 : std::numeric_limits<double>::infinity());
  };
  const struct {
    const char* name;
    float f;
    const Mp& r;
    const Mp& bound;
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
    for (std::size_t k = 0; k < ref.points.size(); ++k) {
      const double ex = normalised(f32.points[k].x, ref.points[k].x, point_bound);
      const double ey = normalised(f32.points[k].y, ref.points[k].y, point_bound);
      c.point_errors.push_back({ex, ey});
      consider(&c, "W", static_cast<int>(k), ".x", ex);
      consider(&c, "W", static_cast<int>(k), ".y", ey);
    }
  }
  if (f32.scan.size() != ref.scan.size()) {
    consider(&c, "d.size", -1, "", std::numeric_limits<double>::infinity());
  } else {
    for (std::size_t j = 0; j < ref.scan.size(); ++j) {
      const double e = std::abs(static_cast<double>(f32.scan[j]) - static_cast<double>(ref.scan[j]));
      c.scan_errors.push_back(e);
      consider(&c, "d", static_cast<int>(j), "", e);
    }
  }
  c.num1_holds = c.worst_error <= 1.0;  // false for NaN
  // NUM-2: the reference zone without q_num inside the float zone.
  const std::vector<oracle::P2> outer_points = oracle::to_oracle_points(f32.points);
  const oracle::ConvexZone outer(outer_points, static_cast<oracle::Real>(f32.radius.q));
  const std::vector<oracle::P2> inner = oracle::to_oracle_points(ref.points);
  const Mp inner_q = ref.radius.q_a + ref.radius.q_b;
  const oracle::ContainmentReport r =
      oracle::check_contains(outer, inner, static_cast<oracle::Real>(inner_q));
  c.num2_checked = true;
  c.num2_holds = r.holds;
  c.num2_inner_q = static_cast<double>(inner_q);
  c.num2_worst_excess = static_cast<double>(r.worst_excess);
  c.num2_points = r.checked;
  return c;
}

Comparison compare(const VehicleConfig& config, const VelocityBox& velocity) {
  return compare_zones(core_zone_f32(config, velocity), reference_zone_mpfr(config, velocity));
}

std::string comparison_json(const Comparison& c) {
  using nlohmann::json;
  // JSON has no inf/NaN: such an error (a status mismatch, a size mismatch) is written as null.
  const auto number = [](double x) { return std::isfinite(x) ? json(x) : json(nullptr); };
  json j;
  j["status"] = status_name(c.status_f32);
  j["reference_status"] = status_name(c.status_ref);
  j["reference_digits"] = kReferenceDigits;
  j["compared"] = c.compared;
  j["scale"] = c.scale;
  j["bounds"] = {{"point", c.point_bound}, {"q", c.point_bound}, {"s", c.point_bound},
                 {"alpha", c.alpha_bound}, {"scan_units", 1.0}};
  json scalars = json::object();
  for (const ScalarError& s : c.scalars) {
    scalars[s.name] = {{"f32", s.f32}, {"ref", s.ref}, {"error", number(s.error)}};
  }
  j["outputs"] = scalars;
  json points = json::array();
  for (const auto& e : c.point_errors) {
    points.push_back({number(e[0]), number(e[1])});
  }
  j["points"] = points;
  json scan = json::array();
  for (const double e : c.scan_errors) {
    scan.push_back(number(e));
  }
  j["scan"] = scan;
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

}  // namespace sams::reference
