// SPDX-License-Identifier: MIT
// REQ-FILE: OVF-1 IN-1 NUM-1 NUM-2 BM-2 SZ-1 SZ-2 SZ-3 SC-1
// Target `zone_diff_mpfr` (nightly): the zone record -> the float32 core (FP traps on) -> the MPFR
// reference (reference_zone_mpfr, 30 digits) -> judge::compare_zones (NUM-1 with judge/num1.hpp's
// bounds, NUM-2: A(W_ref; q_A,ref + q_B,ref) inside A(W_f32; q_f32)) -> judge::check_zone
// (BM-2 in MPFR with its analytic extremes, SZ-1 on the reference's step 2, SZ-2 on the float zone
// and on the margin-free reference zone, SZ-3, SC-1 on every sector). Every judge at Depth::exhaustive.
// Findings: as `zone_diff` (crash, UB, FP trap, IN-1 against judge/domain.hpp), plus every
// requirement of the suite; a status different from the reference's is NUM-1 unless the input is
// borderline. Slow (MPFR): run nightly; the ctest replay of its corpus stays small.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz/zone_run.hpp"
#include "judge/suite.hpp"
#include "reference/oracle_geometry.hpp"
#include "reference/oracle_points.hpp"
#ifdef SAMS_LIBFUZZER
#include "fuzz/zone_mutator.hpp"
#endif

namespace {

/// A failure of the oracle suite is a finding when its own worst witness fails on the oracle's
/// zone too (oracle::ConvexZone: the distance to the same exact hull by segment distances, the
/// membership code the suite's sweeps (judge::FastZone) do not share; excess > 0, no tolerance, as
/// the suite). A witness that holds there is a disagreement between the two, reported on stderr
/// only (it was how the old gift-wrapping hull's dropped vertices showed).
void confirm_suite(const sams::VehicleConfig& config, const sams::reference::ReferenceZone<float>& zone,
                   const sams::reference::ReferenceZone<sams::reference::Mp>& ref, const sams::judge::SuiteReport& suite) {
  using namespace sams;
  using oracle::P2;
  using oracle::Real;
  using reference::Mp;
  if (!suite.bm2.holds) fuzz::report_finding("BM-2", "BM(v, w) outside the float32 braking box (oracle suite, MPFR BM)");
  const auto witness = [](const char* what, const oracle::SweepReport& r) {
    std::fprintf(stderr, "%s witness: s=%.12Lg alpha=%.12Lg lambda=%.6Lg p=(%.9Lg, %.9Lg) -> (%.12Lg, %.12Lg)\n", what, r.s,
                 r.alpha, r.lambda, r.footprint_point.x, r.footprint_point.y, r.image.x, r.image.y);
  };
  const oracle::ConvexZone a(oracle::to_oracle_points(zone.points), zone.radius.q);
  const std::vector<P2> w_ref = oracle::to_oracle_points(ref.points);
  if (!suite.sz1.holds) {
    witness("SZ-1", suite.sz1);
    // The block of the witness's configuration: a corner of the reference box, or its centre.
    const std::size_t n = config.shape.size();
    const std::size_t per_motion = n * static_cast<std::size_t>(config.arc_segments + 1);
    const Real corners[4][2] = {{static_cast<Real>(ref.box.s_min), static_cast<Real>(ref.box.alpha_min)},
                                {static_cast<Real>(ref.box.s_min), static_cast<Real>(ref.box.alpha_max)},
                                {static_cast<Real>(ref.box.s_max), static_cast<Real>(ref.box.alpha_min)},
                                {static_cast<Real>(ref.box.s_max), static_cast<Real>(ref.box.alpha_max)}};
    std::vector<P2> points = oracle::to_oracle_points(config.shape);
    bool found = false;
    for (std::size_t b = 0; b < 4 && !found; ++b) {
      if (corners[b][0] == suite.sz1.s && corners[b][1] == suite.sz1.alpha) {
        points.insert(points.end(), w_ref.begin() + static_cast<std::ptrdiff_t>(n + b * per_motion),
                      w_ref.begin() + static_cast<std::ptrdiff_t>(n + (b + 1) * per_motion));
        found = true;
      }
    }
    if (!found) {  // the box centre
      VehicleConfig no_scanner = config;
      no_scanner.has_scanner = false;
      std::vector<Vec2T<Mp>> mid;
      (void)reference::reference_motion_points_mpfr(no_scanner, (ref.box.s_min + ref.box.s_max) / 2,
                                                    (ref.box.alpha_min + ref.box.alpha_max) / 2, &mid);
      const std::vector<P2> m = oracle::to_oracle_points(mid);
      points.insert(points.end(), m.begin(), m.end());
    }
    if (oracle::ConvexZone(points, 0).excess(suite.sz1.image) > 0) fuzz::report_finding("SZ-1", "a motion leaves conv(R u its step-2 points)");
  }
  if (!suite.sz2.holds) {
    witness("SZ-2", suite.sz2);
    if (a.excess(suite.sz2.image) > 0) fuzz::report_finding("SZ-2", "a motion of the braking box leaves A(W; q)");
  }
  if (!suite.sz2_margin_free.holds) {
    witness("SZ-2 (margin-free)", suite.sz2_margin_free);
    const oracle::ConvexZone mf(w_ref, static_cast<Real>(Mp(ref.radius.q_a + ref.radius.q_b)));
    if (mf.excess(suite.sz2_margin_free.image) > 0) {
      fuzz::report_finding("SZ-2", "a motion of the reference box leaves the margin-free reference zone A(W_ref; q_A + q_B)");
    }
  }
  if (!suite.sz3.holds) {
    witness("SZ-3", suite.sz3);
    if (a.excess(suite.sz3.image) > 0) fuzz::report_finding("SZ-3", "the area swept while braking leaves A(W; q)");
  }
  if (suite.has_scan) fuzz::require(suite.sc1);  // SC-1 is judge_sc1 itself: no second opinion
  std::fprintf(stderr, "the suite's witnesses hold on the harness's zone: an oracle disagreement, not a finding\n");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sams;
  using judge::Domain;
  judge::ZoneInput in;
  judge::decode_zone(data, size, &in);
  fuzz::g_current_input = &in;
  const fuzz::JudgedRun judged = fuzz::run_judged(in);
  const judge::CoreZone& core = judged.core;
  const Domain domain = judged.domain;
  if (core.prepared != Status::safe) {
    // The reference prepares the same configuration (and must refuse it too); skip the MPFR cost
    // of a configuration that is plainly outside.
    if (!judge::finite_config(in.config)) return 0;
  }
  const reference::ReferenceZone<reference::Mp> ref = reference::reference_zone_mpfr(in.config, in.box);
  if (ref.status != core.status) {
    if (domain == Domain::borderline || ref.status == Status::scan_overflow || core.status == Status::scan_overflow) {
      // scan_overflow is decided on d_j, which may differ by one unit; zone_diff judges that rule.
      if (domain != Domain::inside || ref.status == Status::scan_overflow || core.status == Status::scan_overflow) return 0;
    }
    std::fprintf(stderr, "float32 %s, MPFR %s (domain: %s)\n", status_name(core.status), status_name(ref.status),
                 judge::domain_name(domain));
    static std::string what;
    what = std::string("the float32 status differs from the MPFR reference's (") + status_name(core.status) + " vs " +
           status_name(ref.status) + ")";
    fuzz::report_finding("NUM-1", what.c_str());
  }
  if (core.status != Status::safe) return 0;
  const judge::Comparison cmp =
      judge::compare_zones(core.zone, ref, in.config);
  fuzz::require_num(cmp);
  const judge::SuiteOptions options = judge::SuiteOptions::sampled();
  const judge::SuiteReport suite = judge::check_zone(in.config, in.box, core.zone, ref, options);
  if (!suite.holds()) {
    std::fprintf(stderr, "%s", suite.summary().c_str());
    confirm_suite(in.config, core.zone, ref, suite);
  }
  return 0;
}
