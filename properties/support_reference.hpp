// SPDX-License-Identifier: MIT
// Properties that judge the core by the reference: the float32 zone, the MPFR zone of the same
// input, and every oracle on them (judge/suite.hpp).
#pragma once

#include "properties/support.hpp"
#include "judge/num1.hpp"
#include "judge/suite.hpp"
#include "reference/reference.hpp"

namespace sams::props {

struct OracleRun {
  reference::ReferenceZone<float> zone;
  reference::ReferenceZone<reference::Mp> ref;
  judge::SuiteReport report;
  bool checked = false;

  explicit OracleRun(const gen::Case& c) {
    const VehicleConfig config = c.config();
    zone = reference::core_zone_f32(config, c.box);
    if (zone.status != Status::safe) return;
    ref = reference::reference_zone_mpfr(config, c.box);
    if (ref.status != Status::safe) return;
    report = judge::check_zone(config, c.box, zone, ref);
    checked = true;
  }
};

}  // namespace sams::props
