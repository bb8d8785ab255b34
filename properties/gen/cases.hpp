// SPDX-License-Identifier: MIT
// A whole input (vehicle + velocity box) as the properties draw it, and its JSON form: the
// SPEC §5 configuration plus the box, which `sams replay` reads back.
#pragma once

#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include "properties/gen/braking_tables.hpp"
#include "properties/gen/footprints.hpp"
#include "properties/gen/scanners.hpp"
#include "properties/gen/velocity_boxes.hpp"
#include "reference/owned_config.hpp"
#include "sams/types.hpp"

namespace sams::gen {

/// The vehicle (config() is a view into it), the velocity box and the kind of box drawn.
struct Case : reference::OwnedConfig {
  VelocityBox box{};
  BoxKind kind = BoxKind::encoder;

  float radius() const {
    double d2 = 0;
    for (const Vec2& p : shape) d2 = std::max(d2, double(p.x) * p.x + double(p.y) * p.y);
    return static_cast<float>(std::sqrt(d2));
  }
};

/// 9 significant digits: the float reads back bit for bit.
inline std::string json_float(float f) { return reference::case_float(f); }

inline std::string to_json(const Case& c, const std::string& property) {
  std::string out = "{\"property\": \"" + property + "\", \"shape\": [";
  for (std::size_t i = 0; i < c.shape.size(); ++i) {
    out += (i ? ", [" : "[") + json_float(c.shape[i].x) + ", " + json_float(c.shape[i].y) + "]";
  }
  out += "], \"braking\": [";
  for (std::size_t j = 0; j < c.braking.size(); ++j) {
    out += (j ? ", [" : "[") + json_float(c.braking[j].v) + ", " + json_float(c.braking[j].s) + "]";
  }
  out += "], \"latency\": " + json_float(c.latency) + ", \"arc_segments\": " + std::to_string(c.arc_segments);
  if (c.has_scanner) {
    const ScannerConfig& s = c.scanner;
    out += ", \"scanner\": {\"pose\": [" + json_float(s.x) + ", " + json_float(s.y) + ", " + json_float(s.theta) +
           "], \"fov\": [" + json_float(s.fov_min) + ", " + json_float(s.fov_max) +
           "], \"sectors\": " + std::to_string(s.sectors) + ", \"unit\": " + json_float(s.unit) + "}";
  }
  out += reference::physics_members_json(c);
  out += ", \"velocity\": {\"v\": [" + json_float(c.box.v_min) + ", " + json_float(c.box.v_max) + "], \"w\": [" +
         json_float(c.box.w_min) + ", " + json_float(c.box.w_max) + "]}}";
  return out;
}

/// A case from the domain: footprint, convex table, latency 0-0.3 s (sometimes up to 10 s),
/// L 5-16 (sometimes up to 64), a box of any kind, a scanner in half the cases.
inline rc::Gen<Case> valid_case() {
  return rc::gen::exec([] {
    Case c;
    c.shape = *footprint();
    c.braking = *convex_table();
    c.latency = *rc::gen::weightedOneOf<float>({{6, uniform(0.0f, 0.3f)}, {1, uniform(0.0f, 10.0f)}});
    c.arc_segments = *rc::gen::weightedOneOf<int>({{6, sams::gen::in_range(5, 17)}, {1, sams::gen::in_range(17, 65)}});
    c.has_scanner = *rc::gen::arbitrary<bool>();
    if (c.has_scanner) c.scanner = *scanner(c.shape);
    const KindedBox kb = *velocity_box(c.braking.back().v, c.radius());
    c.box = kb.box;
    c.kind = kb.kind;
    return c;
  });
}

}  // namespace sams::gen

namespace rc {
template <>
struct Arbitrary<sams::gen::Case> {
  static Gen<sams::gen::Case> arbitrary() { return sams::gen::valid_case(); }
};
}  // namespace rc

namespace sams::gen {
inline void showValue(const Case& c, std::ostream& os) { os << to_json(c, "case"); }
}  // namespace sams::gen
