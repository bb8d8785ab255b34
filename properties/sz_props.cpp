// SPDX-License-Identifier: MIT
// SZ-1 (paper Fig. 8), SZ-2 (Fig. 9) and SZ-3 (end to end), judged by the swept-arc oracle: for
// sampled lambda, footprint boundary points and configurations, T(lambda s, lambda alpha) p lies in
// the zone.
#include "properties/support_reference.hpp"
#include "reference/oracle_tangent.hpp"

namespace {

void check(const sams::gen::Case& c, const char* property, bool (*holds)(const sams::judge::SuiteReport&)) {
  sams::props::classify(c);
  sams::props::OracleRun run(c);
  RC_PRE(run.checked);
  sams::props::keep_if_failing(holds(run.report), c, property, run.report.summary());
}

}  // namespace

// REQ: SZ-1
RC_GTEST_PROP(SZ1, oneMotionIsCoveredByTheHullOfItsPoints, ()) {
  check(*sams::gen::valid_case(), "SZ1_oneMotionIsCoveredByTheHullOfItsPoints",
        [](const sams::judge::SuiteReport& r) { return r.sz1.holds; });
}

// REQ: SZ-2
RC_GTEST_PROP(SZ2, intervalZoneContainsEveryArcOfTheBrakingBox, ()) {
  check(*sams::gen::valid_case(), "SZ2_intervalZoneContainsEveryArcOfTheBrakingBox",
        [](const sams::judge::SuiteReport& r) { return r.sz2.holds; });
}

// REQ: SZ-3
RC_GTEST_PROP(SZ3, zoneContainsTheSweptAreaOfEveryVelocity, ()) {
  check(*sams::gen::valid_case(), "SZ3_zoneContainsTheSweptAreaOfEveryVelocity",
        [](const sams::judge::SuiteReport& r) { return r.sz3.holds; });
}

// Containment (SZ-1, SZ-2) passes a zone that is too large; this pins step 2*'s points to the
// paper's tangent construction (reference/oracle_tangent.hpp), independently of the reference.
// REQ: SZ-1
RC_GTEST_PROP(SZ1, tangentPointsLieOnTheExactTangentPolygon, ()) {
  const sams::gen::Case c = *sams::gen::valid_case();
  sams::props::classify(c);
  const sams::props::CoreRun run(c);
  RC_PRE(run.status == sams::Status::safe);
  const sams::Zone& z = run.zone;
  const std::span<const sams::Vec2> w(run.storage->points.data(), static_cast<std::size_t>(z.point_count));
  const sams::oracle::TangentReport r = sams::oracle::check_tangent_points(c.shape, c.arc_segments, z.box, w);
  RC_CLASSIFY(z.box.alpha_min != z.box.alpha_max, "turning");
  sams::props::keep_if_failing(r.holds, c, "SZ1_tangentPointsLieOnTheExactTangentPolygon",
                               "W[" + std::to_string(r.worst_index) + "] is " + std::to_string(static_cast<double>(r.worst)) +
                                   " times its allowed distance from the tangent polygon");
}
