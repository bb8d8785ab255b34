// SPDX-License-Identifier: MIT
// BM-1: step 1 in float32 within its numerical bound of the MPFR reference. BM-2: the braking box
// of step 1* contains BM(v, w), evaluated at high precision by the oracle's own formula, for every
// (v, w) of the velocity box (grid, random points and the analytic extremes).
#include <cmath>

#include "properties/support_reference.hpp"
#include "reference/detail/run_zone.hpp"
#include "reference/oracle_braking.hpp"

namespace {

using sams::reference::Mp;

// Step 1 evaluates in double and rounds once to float: within 2^-21 relative of the exact BM
// (0.5 ulp of float plus double's rounding), with an absolute floor for results near zero.
bool within_bm1_bound(float f32, const Mp& ref) {
  const double r = static_cast<double>(ref);
  return std::fabs(static_cast<double>(f32) - r) <= std::ldexp(std::fabs(r), -21) + 1e-40;
}

}  // namespace

RC_GTEST_PROP(BM1, floatBrakingModelMatchesTheReference, ()) {
  const sams::gen::Case c = *sams::gen::valid_case();
  sams::props::classify(c);
  auto vehicle = std::make_unique<sams::Vehicle>();
  RC_PRE(sams::prepare_vehicle(c.config(), vehicle.get()) == sams::Status::safe);
  const float v = *sams::gen::uniform(c.box.v_min, c.box.v_max);
  const float w = *sams::gen::uniform(c.box.w_min, c.box.w_max);
  sams::BrakingConfig f32;
  RC_PRE(sams::braking_model(*vehicle, v, w, &f32) == sams::Status::safe);
  const sams::reference::detail::ConvertedConfig<Mp> converted(c.config());
  auto& ref_vehicle = sams::reference::detail::scratch_vehicle<Mp>();
  RC_ASSERT(sams::prepare_vehicle<Mp>(converted.config, &ref_vehicle) == sams::Status::safe);
  sams::BrakingConfigT<Mp> ref;
  RC_ASSERT(sams::braking_model<Mp>(ref_vehicle, Mp(v), Mp(w), &ref) == sams::Status::safe);
  // The case kept on failure is the point (v, w) itself, so that `sams replay` meets it again.
  sams::gen::Case at_point = c;
  at_point.box = {v, v, w, w};
  sams::props::keep_if_failing(within_bm1_bound(f32.s, ref.s) && within_bm1_bound(f32.alpha, ref.alpha), at_point,
                               "BM1_floatBrakingModelMatchesTheReference",
                               "BM(" + std::to_string(v) + ", " + std::to_string(w) + ") off the reference");
}

RC_GTEST_PROP(BM2, brakingBoxContainsEveryBmOfTheVelocityBox, ()) {
  const sams::gen::Case c = *sams::gen::valid_case();
  sams::props::classify(c);
  auto vehicle = std::make_unique<sams::Vehicle>();
  RC_PRE(sams::prepare_vehicle(c.config(), vehicle.get()) == sams::Status::safe);
  sams::BrakingBox box;
  RC_PRE(sams::braking_model_interval(*vehicle, c.box, &box) == sams::Status::safe);
  const sams::oracle::BrakingCoverageReport r = sams::oracle::check_braking_box(c.config(), c.box, box);
  sams::props::keep_if_failing(r.holds, c, "BM2_brakingBoxContainsEveryBmOfTheVelocityBox",
                               std::string("BM beyond ") + r.worst_bound + " by " + std::to_string(r.worst_excess));
}
