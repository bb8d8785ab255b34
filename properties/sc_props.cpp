// SPDX-License-Identifier: MIT
// SC-1 (paper Fig. 16): the scan covers A(W; q) inside the field of view, and no d_j exceeds the
// exact extent by more than 0.2 % + 1 unit, against the oracle's own exact sector extents.
#include "properties/support_reference.hpp"

// REQ: SC-1
RC_GTEST_PROP(SC1, scanCoversTheZoneAndIsTight, ()) {
  sams::gen::Case c = *sams::gen::valid_case();
  c.has_scanner = true;
  c.scanner = *sams::gen::scanner(c.shape);
  sams::props::classify(c);
  RC_CLASSIFY(c.scanner.sectors == 1, "one sector");
  RC_CLASSIFY(c.scanner.fov_max - c.scanner.fov_min > 6.28f, "full circle");
  sams::props::OracleRun run(c);
  RC_PRE(run.checked);
  sams::props::keep_if_failing(run.report.has_scan && run.report.sc1.passed(), c, "SC1_scanCoversTheZoneAndIsTight",
                               run.report.summary());
}
