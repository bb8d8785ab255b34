// SPDX-License-Identifier: MIT
// REQ-FILE: OVF-1 IN-1 NUM-1 NUM-2 BM-2 SZ-2 SZ-3 SC-1
// Target `zone_diff`: the zone record (fuzz_input.hpp) -> the float32 core (prepare_vehicle +
// compute_zone, FP traps on) -> the double reference (reference_zone_double) and the oracles.
// Findings (each aborts with "FINDING <requirement>: ..."):
// - a crash, UB or trapped FP exception (OVF-1);
// - IN-1: an input outside SPEC §3 answered safe, one inside refused (judge/domain.hpp, with the
//   scanner rules and the core's rules on computed values; borderline inputs are not judged), a
//   buffer written past its size, a buffer one element short not refused (flags bit 1);
// - NUM-1 against the double reference: a status different from the reference's (unless the
//   input is borderline), or an output beyond judge/num1.hpp's bounds (the one definition; d_j
//   against the exact scan of the float32 zone);
// - NUM-2 against the double reference: A(W_d; q_A,d + q_B,d) not inside A(W_f32; q_f32);
// - BM-2 (the MPFR BM on a grid), SZ-2 (braking box sweep), SZ-3 (velocity grid through the
//   long double BM), SC-1 (exact sector extents) on the float zone; on a big zone each of them
//   on an input-dependent subset (kBudget).
// The double reference shares the core's algorithm (the same templates), so NUM-1 here checks
// float32's rounding; the oracles (reference/oracle_*.hpp) check the algorithm. The MPFR
// comparison with the full oracle suite is `zone_diff_mpfr`.
#include <cmath>
#include <cstdio>
#include <string>

#include "fuzz/zone_run.hpp"
#include "judge/bm.hpp"
#include "judge/sc1.hpp"
#include "judge/sweep.hpp"
#include "reference/oracle_points.hpp"
#include "reference/oracle_swept.hpp"
#include "reference/oracle_tangent.hpp"
#ifdef SAMS_LIBFUZZER
#include "fuzz/zone_mutator.hpp"
#endif

namespace {

using namespace sams;
using judge::Domain;

/// Work per judge (membership tests x hull edges; SC-1 ray-feature pairs: a tenth of it): a big
/// zone is judged at Depth::fast on a deterministic, input-dependent subset, so that the target
/// keeps >= 1,000 exec/s; zone_diff_mpfr and sampling judge everything.
constexpr std::size_t kBudget = 200000;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  judge::ZoneInput in;
  judge::decode_zone(data, size, &in);
  fuzz::g_current_input = &in;
  const std::uint32_t flags = judge::byte_at(data, size, judge::Layout::kFlags);
  const judge::BufferPlan plan{(flags & 2u) != 0, static_cast<int>((flags >> 2) & 7u)};
  const fuzz::JudgedRun judged = fuzz::run_judged(in, plan);
  if (plan.short_one) return 0;  // run_judged judged the capacity rules
  const judge::CoreZone& core = judged.core;
  const Domain domain = judged.domain;
  const reference::ReferenceZone<double> ref = reference::reference_zone_double(in.config, in.box);
  if (ref.status != core.status) {
    const bool scan_involved = ref.status == Status::scan_overflow || core.status == Status::scan_overflow;
    if (domain == Domain::borderline || (scan_involved && judge::scan_rule_borderline(in.config, in.box))) return 0;
    std::fprintf(stderr, "float32 %s, double %s (domain: %s)\n", status_name(core.status), status_name(ref.status),
                 judge::domain_name(domain));
    static std::string what;
    what = std::string("the float32 status differs from the double reference's (") + status_name(core.status) +
           " vs " + status_name(ref.status) + ")";
    fuzz::report_finding("NUM-1", what.c_str());
  }
  if (core.status != Status::safe) return 0;
  const reference::ReferenceZone<float>& zone = core.zone;
  fuzz::require(judge::judge_bm2(in.config, in.box, zone.box, 5, 0));
  // Step 2*'s points against the exact tangent polygon: the reference shares the template, so
  // only this sees a construction that is too large (containment still holds).
  if (const oracle::TangentReport t = oracle::check_tangent_points(in.config.shape, in.config.arc_segments, zone.box,
                                                                   zone.points);
      !t.holds) {
    std::fprintf(stderr, "W[%d] = (%a, %a), exact (%La, %La): %Lg of the allowed distance\n", t.worst_index,
                 t.worst_point.x, t.worst_point.y, t.exact_x, t.exact_y, t.worst);
    fuzz::report_finding("SZ-1", "a point of step 2* is off the exact tangent polygon (Fig. 8)");
  }
  const std::uint32_t hash = fuzz::input_hash(data, size);
  const judge::FastZone a = judge::float_zone(zone);
  judge::ScanGeometry g;
  if (in.config.has_scanner) g = judge::scan_geometry_of_hull(a.hull(), zone.radius.q, in.config.scanner);
  judge::CompareOptions compare;
  compare.depth = judge::Depth::fast;
  compare.budget = kBudget;
  compare.scan_budget = kBudget / 10;  // the sectors SC-1 visits below (same offset): rays computed once
  compare.offset = hash;
  compare.scan = in.config.has_scanner ? &g : nullptr;
  compare.zone = &a;
  const judge::Comparison cmp =
      judge::compare_zones(zone, ref, in.config, compare);
  fuzz::require_num(cmp);
  if (hash % 16 == 0) {  // the judges' building blocks against independent forms
    const std::vector<oracle::P2> footprint = oracle::footprint_samples(in.config.shape, 1);
    for (const std::string& e : {judge::cross_check_motion(footprint, zone.box.s_max, zone.box.alpha_max),
                                 judge::cross_check_zone(a, a.hull(), a.q(), oracle::buffered_boundary(a.hull(), a.q() * 1.001L, 16, 0.01L, 9))}) {
      if (!e.empty()) fuzz::report_finding("harness", e.c_str());
    }
  }
  judge::SweepPlan sweep = judge::SweepPlan::fast();
  sweep.budget = kBudget;
  sweep.offset = hash;
  for (const judge::Verdict& v : judge::judge_sweeps(in.config, in.box, zone, a, sweep)) fuzz::require(v);
  if (in.config.has_scanner) {
    if (judge::scan_coordinate_rule(zone.points, in.config.scanner.unit) == Domain::outside) {
      fuzz::report_finding("IN-1", "a zone with coordinates beyond 2^20 units answered safe");
    }
    judge::Sc1Options sc1;
    sc1.depth = judge::Depth::fast;
    sc1.budget = kBudget / 10;
    sc1.offset = hash;
    fuzz::require(judge::judge_sc1(g, zone.scan, in.config.scanner, sc1));
  }
  return 0;
}
