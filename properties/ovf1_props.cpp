// SPDX-License-Identifier: MIT
// OVF-1: over the whole domain and beyond it, the float32 core raises no overflow, invalid
// operation or division by zero, and a `safe` answer has finite outputs and Int32 scan values.
#include <cmath>

#include "properties/gen/floats.hpp"
#include "properties/support.hpp"

namespace {

bool outputs_finite(const sams::props::CoreRun& run) {
  const sams::Zone& z = run.zone;
  bool ok = std::isfinite(z.box.s_min) && std::isfinite(z.box.s_max) && std::isfinite(z.box.alpha_min) &&
            std::isfinite(z.box.alpha_max) && std::isfinite(z.radius.q) && z.radius.q >= 0.0f;
  for (std::int32_t k = 0; k < z.point_count; ++k) {
    ok &= std::isfinite(run.storage->points[static_cast<std::size_t>(k)].x) &&
          std::isfinite(run.storage->points[static_cast<std::size_t>(k)].y);
  }
  for (std::int32_t j = 0; j < z.scan_count; ++j) ok &= run.storage->scan[static_cast<std::size_t>(j)] >= 0;
  return ok;
}

}  // namespace

// REQ: OVF-1
RC_GTEST_PROP(OVF1, noFloatingPointExceptionInTheDomain, ()) {
  const sams::gen::Case c = *sams::gen::valid_case();
  sams::props::classify(c);
  sams::props::CoreRun run(c);
  RC_CLASSIFY(run.status == sams::Status::safe, "safe");
  sams::props::keep_if_failing(!run.fp_flags, c, "OVF1_noFloatingPointExceptionInTheDomain",
                               std::string("an FP exception flag was raised; status ") + sams::status_name(run.status));
  if (run.status == sams::Status::safe) {
    sams::props::keep_if_failing(outputs_finite(run), c, "OVF1_noFloatingPointExceptionInTheDomain",
                                 "a safe zone has a non-finite or negative output");
  }
}

// REQ: OVF-1
RC_GTEST_PROP(OVF1, noFloatingPointExceptionOnAdversarialValues, ()) {
  sams::gen::Case c = *sams::gen::valid_case();
  // Up to three fields replaced by special values (NaN, inf, subnormals, FLT_MAX, limits +- ulp).
  const int count = *sams::gen::in_range(1, 4);
  for (int i = 0; i < count; ++i) {
    const float f = *sams::gen::adversarial_float();
    switch (*sams::gen::in_range(0, 8)) {
      case 0: c.shape[0].y = f; break;
      case 1: c.braking.back().s = f; break;
      case 2: c.braking[0].v = f; break;
      case 3: c.latency = f; break;
      case 4: c.box.v_min = f; break;
      case 5: c.box.w_max = f; break;
      case 6: c.scanner.theta = f; break;
      default: c.scanner.unit = f; break;
    }
  }
  sams::props::CoreRun run(c);
  RC_TAG(sams::status_name(run.status));
  sams::props::keep_if_failing(!run.fp_flags, c, "OVF1_noFloatingPointExceptionOnAdversarialValues",
                               std::string("an FP exception flag was raised; status ") + sams::status_name(run.status));
  if (run.status == sams::Status::safe) {
    sams::props::keep_if_failing(outputs_finite(run), c, "OVF1_noFloatingPointExceptionOnAdversarialValues",
                                 "a safe zone has a non-finite or negative output");
  }
}
