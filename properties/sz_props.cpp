// SPDX-License-Identifier: MIT
// SZ-1 (paper Fig. 8), SZ-2 (Fig. 9) and SZ-3 (end to end), judged by the swept-arc oracle: for
// sampled lambda, footprint boundary points and configurations, T(lambda s, lambda alpha) p lies in
// the zone.
#include "properties/support_reference.hpp"

namespace {

void check(const sams::gen::Case& c, const char* property, bool (*holds)(const sams::oracle::SuiteReport&)) {
  sams::props::classify(c);
  sams::props::OracleRun run(c);
  RC_PRE(run.checked);
  sams::props::keep_if_failing(holds(run.report), c, property, run.report.summary());
}

}  // namespace

RC_GTEST_PROP(SZ1, oneMotionIsCoveredByTheHullOfItsPoints, ()) {
  check(*sams::gen::valid_case(), "SZ1_oneMotionIsCoveredByTheHullOfItsPoints",
        [](const sams::oracle::SuiteReport& r) { return r.sz1.holds; });
}

RC_GTEST_PROP(SZ2, intervalZoneContainsEveryArcOfTheBrakingBox, ()) {
  check(*sams::gen::valid_case(), "SZ2_intervalZoneContainsEveryArcOfTheBrakingBox",
        [](const sams::oracle::SuiteReport& r) { return r.sz2.holds; });
}

RC_GTEST_PROP(SZ3, zoneContainsTheSweptAreaOfEveryVelocity, ()) {
  check(*sams::gen::valid_case(), "SZ3_zoneContainsTheSweptAreaOfEveryVelocity",
        [](const sams::oracle::SuiteReport& r) { return r.sz3.holds; });
}
