// SPDX-License-Identifier: MIT
#include "judge/domain.hpp"

#include <algorithm>
#include <cstdio>

#include "judge/core_run.hpp"
#include "judge/scan_extents.hpp"

namespace sams::judge {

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
  const Domain config_domain = config_in_domain(config);
  if (core.prepared != Status::safe) {
    if (config_domain == Domain::inside) {
      std::snprintf(text, sizeof text, "prepare_vehicle: %s (field %s, index %d): a configuration inside the domain was rejected",
                    status_name(core.prepared), core.diagnostic.field ? core.diagnostic.field : "-", core.diagnostic.index);
      return fail(text);
    }
    v.witness = std::string("configuration refused with ") + status_name(core.prepared);
    return v;
  }
  if (config_domain == Domain::outside) return fail("a configuration outside the domain was accepted");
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
