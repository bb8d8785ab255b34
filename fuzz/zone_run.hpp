// SPDX-License-Identifier: MIT
// What the zone targets (zone_diff, zone_diff_mpfr, sampling) do first and last with the judges:
// run the float32 core as production runs it (FP traps on, exact buffers), judge its buffers and
// its answer against the domain (IN-1); and turn a comparison's NUM-1 and NUM-2 into findings.
#pragma once

#include <cstdio>

#include "fuzz/fuzz_input.hpp"
#include "judge/core_run.hpp"
#include "judge/domain.hpp"
#include "judge/num1.hpp"

namespace sams::fuzz {

struct JudgedRun {
  judge::CoreZone core;
  judge::Domain domain = judge::Domain::inside;  ///< not evaluated for a run with a short buffer
};

/// The core on `in` with `plan`'s buffers; a finding when a buffer is written past its size, a
/// short one is not refused, or (with exact buffers) the answer breaks IN-1.
inline JudgedRun run_judged(const judge::ZoneInput& in, judge::BufferPlan plan = {}) {
  judge::CoreRunOptions run;
  run.trap = true;
  run.plan = plan;
  JudgedRun out{judge::run_core(in.config, in.box, run)};
  require(out.core.buffers);
  if (plan.short_one) return out;  // run_core judged the capacity rules
  out.domain = judge::input_domain(in.config, in.box);
  require(judge::judge_in1(in.config, in.box, out.core, out.domain));
  return out;
}

/// NUM-1 and NUM-2 of `cmp` as findings; the comparison is printed first when NUM-1 fails.
inline void require_num(const judge::Comparison& cmp) {
  if (!cmp.num1_holds) std::fprintf(stderr, "%s\n", judge::comparison_json(cmp).substr(0, 2000).c_str());
  require(cmp.num1());
  require(cmp.num2());
}

}  // namespace sams::fuzz
