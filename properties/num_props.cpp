// SPDX-License-Identifier: MIT
// NUM-1: every float32 output within its bound of the MPFR reference on the same input. NUM-2:
// the float32 zone contains the reference zone without its numerical margin.
#include "properties/support_reference.hpp"

// REQ: NUM-1
RC_GTEST_PROP(NUM1, everyOutputIsWithinItsBoundOfTheReference, ()) {
  const sams::gen::Case c = *sams::gen::valid_case();
  sams::props::classify(c);
  const sams::judge::Comparison cmp = sams::judge::compare(c.config(), c.box);
  RC_PRE(cmp.compared);
  sams::props::keep_if_failing(cmp.num1_holds, c, "NUM1_everyOutputIsWithinItsBoundOfTheReference",
                               "worst " + cmp.worst_name + " = " + std::to_string(cmp.worst_error) + " of its bound");
}

// REQ: NUM-2
RC_GTEST_PROP(NUM2, floatZoneContainsTheMarginFreeReferenceZone, ()) {
  const sams::gen::Case c = *sams::gen::valid_case();
  sams::props::classify(c);
  const sams::judge::Comparison cmp = sams::judge::compare(c.config(), c.box);
  RC_PRE(cmp.compared && cmp.num2_checked);
  sams::props::keep_if_failing(cmp.num2_holds, c, "NUM2_floatZoneContainsTheMarginFreeReferenceZone",
                               "reference zone outside by " + std::to_string(cmp.num2_worst_excess) + " m");
}
