// SPDX-License-Identifier: MIT
// REQ-FILE: OVF-1 IN-1 NUM-1 NUM-2 BM-2 SZ-2 SZ-3 SC-1
// Target `zone_diff`: the zone record (fuzz_input.hpp) -> the float32 core (prepare_vehicle +
// compute_zone, FP traps on) -> the double reference (reference_zone_double) and the oracles.
// Findings (each aborts with "FINDING <requirement>: ..."):
// - a crash, UB or trapped FP exception (OVF-1);
// - IN-1: an input outside SPEC §3 answered safe, one inside refused (domain_oracle.hpp, with the
//   scanner rules and the core's rules on computed values; borderline inputs are not judged), a
//   buffer written past its size, a buffer one element short not refused (flags bit 1);
// - NUM-1 against the double reference: a status different from the reference's (unless the
//   input is borderline), or an output beyond the bound of compare.hpp (its normalisation);
// - NUM-2 against the double reference: A(W_d; q_A,d + q_B,d) not inside A(W_f32; q_f32);
// - BM-2 (long double BM on a grid), SZ-2 (braking box sweep), SZ-3 (velocity grid through the
//   long double BM), SC-1 (exact sector extents) on the float zone; on a big zone each of them
//   on an input-dependent subset (kBudget).
// The double reference shares the core's algorithm (the same templates), so NUM-1 here checks
// float32's rounding; the oracles (reference/oracle_*.hpp) check the algorithm. The MPFR
// comparison with the full oracle suite is `zone_diff_mpfr`.
#include <cmath>
#include <cstdio>
#include <string>

#include "fuzz/zone_harness.hpp"
#include "reference/oracle_tangent.hpp"
#ifdef SAMS_LIBFUZZER
#include "fuzz/zone_mutator.hpp"
#endif

namespace {

using namespace sams;
using fuzz::Domain;

/// Work per oracle (membership tests x hull edges; SC-1 ray-feature pairs: a tenth of it): a big
/// zone is checked on a deterministic, input-dependent subset, so that the target keeps >= 1,000
/// exec/s; zone_diff_mpfr and sampling check everything.
constexpr std::size_t kBudget = 200000;

/// NUM-1 of the float zone against the double zone, normalised as compare.hpp does (1 = at the
/// bound): s, q and every W coordinate by 0.001 max|W_ref|, alpha by 0.001 max(|alpha_ref|, 1e-3),
/// d_j in units; a bound is never taken below float32's resolution at the value
/// (fuzz::float_resolution), nor a d_j bound below the float32 zone's own distance from the
/// double zone in its sector (fuzz::judge_scan_num1): harness decisions, corpus/README.md.
void judge_num1(const reference::ReferenceZone<float>& f, const reference::ReferenceZone<double>& r,
                const ScannerConfig& scanner) {
  double scale = 0;
  for (const Vec2T<double>& p : r.points) scale = std::fmax(scale, std::fmax(std::fabs(p.x), std::fabs(p.y)));
  const double point_bound = scale / 1000;
  const double alpha_bound = std::fmax(std::fmax(std::fabs(r.box.alpha_min), std::fabs(r.box.alpha_max)), 1e-3) / 1000;
  const char* worst_name = "none";
  long worst_index = -1;
  double worst = 0, worst_f = 0, worst_r = 0;
  const auto consider = [&](const char* name, long index, float fv, double rv, double bound) {
    bound = std::fmax(bound, fuzz::float_resolution(rv));
    const double e = bound > 0 ? std::fabs(static_cast<double>(fv) - rv) / bound
                               : (static_cast<double>(fv) == rv ? 0.0 : INFINITY);
    if (!(e <= worst)) {  // NaN counts as worst
      worst = e;
      worst_name = name;
      worst_index = index;
      worst_f = fv;
      worst_r = rv;
    }
  };
  consider("s_min", -1, f.box.s_min, r.box.s_min, point_bound);
  consider("s_max", -1, f.box.s_max, r.box.s_max, point_bound);
  consider("alpha_min", -1, f.box.alpha_min, r.box.alpha_min, alpha_bound);
  consider("alpha_max", -1, f.box.alpha_max, r.box.alpha_max, alpha_bound);
  consider("q", -1, f.radius.q, r.radius.q, point_bound);
  if (f.points.size() != r.points.size() || f.scan.size() != r.scan.size()) {
    fuzz::report_finding("NUM-1", "the float and double zones differ in size (K or N)");
  }
  for (std::size_t k = 0; k < r.points.size(); ++k) {
    consider("W.x", static_cast<long>(k), f.points[k].x, r.points[k].x, point_bound);
    consider("W.y", static_cast<long>(k), f.points[k].y, r.points[k].y, point_bound);
  }
  if (!(worst <= 1.0)) {
    std::fprintf(stderr, "worst %s[%ld]: f32 %.9g, double %.17g, normalised error %.4g (scale %.9g m)\n", worst_name,
                 worst_index, worst_f, worst_r, worst, scale);
    static std::string what;
    what = std::string("a float32 output (") + (worst_name[0] == 'W' ? "W" : worst_name) +
           ") is beyond the NUM-1 bound of the double reference";
    fuzz::report_finding("NUM-1", what.c_str());
  }
  if (!fuzz::scans_differ(f.scan, r.scan)) return;
  std::vector<oracle::P2> wd;
  wd.reserve(r.points.size());
  for (const Vec2T<double>& p : r.points) wd.push_back({p.x, p.y});
  const fuzz::ScanNum1 d = fuzz::judge_scan_num1(f, r.scan, wd, r.radius.q, scanner, "double");
  if (d.worst >= 0) {
    const std::size_t j = static_cast<std::size_t>(d.worst);
    std::fprintf(stderr, "d[%zu]: f32 %d, double %d, %.4Lg units beyond the bound; exact extent of the f32 zone %.9Lg units, of the double zone %.9Lg units\n",
                 j, f.scan[j], r.scan[j], d.excess, d.float_extent, d.ref_extent);
    fuzz::report_finding("NUM-1", "a float32 output (d) is beyond the NUM-1 bound of the double reference");
  }
}

/// NUM-2 against the double reference: the margin-free double zone inside the float zone.
void judge_num2(const fuzz::FastZone& outer, std::span<const Vec2> w, const reference::ReferenceZone<double>& r,
                bool cross_check, std::uint32_t offset) {
  const oracle::Real inner_q = static_cast<oracle::Real>(r.radius.q_a) + r.radius.q_b;
  oracle::P2 worst{};
  const oracle::Real excess = fuzz::paired_containment_excess(outer, w, r.points, inner_q, &worst, kBudget, offset);
  if (excess > 0) {
    std::fprintf(stderr, "point (%.12Lg, %.12Lg) of A(W_d; %.9Lg) is %.6Lg m outside A(W_f32; %.9Lg)\n", worst.x,
                 worst.y, inner_q, excess, outer.q());
    fuzz::report_finding("NUM-2", "the margin-free double zone is not inside the float32 zone");
  }
  if (cross_check) {  // FastZone against oracle::ConvexZone on points in, on and beyond the zone
    std::vector<oracle::P2> inner;
    inner.reserve(r.points.size());
    for (const Vec2T<double>& p : r.points) inner.push_back({p.x, p.y});
    std::vector<oracle::P2> queries = oracle::buffered_boundary(fuzz::exact_hull(inner), inner_q, 16, 0.01L, 9);
    for (const oracle::P2& p : outer.hull()) queries.push_back(oracle::P2{p.x * 1.001L, p.y * 1.001L});
    fuzz::cross_check_zone(outer, outer.hull(), outer.q(), queries);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::ZoneInput in;
  fuzz::decode_zone(data, size, &in);
  fuzz::g_current_input = &in;
  const std::uint32_t flags = fuzz::byte_at(data, size, fuzz::Layout::kFlags);
  const fuzz::BufferPlan plan{(flags & 2u) != 0, static_cast<int>((flags >> 2) & 7u)};
  const fuzz::CoreZone core = fuzz::run_core(in.config, in.box, plan);
  if (plan.short_one) return 0;  // run_core judged the capacity rules
  const Domain domain = fuzz::input_domain(in.config, in.box);
  fuzz::judge_domain(in.config, in.box, core, domain);
  const reference::ReferenceZone<double> ref = reference::reference_zone_double(in.config, in.box);
  if (ref.status != core.status) {
    const bool scan_involved = ref.status == Status::scan_overflow || core.status == Status::scan_overflow;
    if (domain == Domain::borderline || (scan_involved && fuzz::scan_rule_borderline(in.config, in.box))) return 0;
    std::fprintf(stderr, "float32 %s, double %s (domain: %s)\n", status_name(core.status), status_name(ref.status),
                 fuzz::domain_name(domain));
    static std::string what;
    what = std::string("the float32 status differs from the double reference's (") + status_name(core.status) +
           " vs " + status_name(ref.status) + ")";
    fuzz::report_finding("NUM-1", what.c_str());
  }
  if (core.status != Status::safe) return 0;
  const reference::ReferenceZone<float>& zone = core.zone;
  judge_num1(zone, ref, in.config.scanner);
  fuzz::judge_bm2(in.config, in.box, zone.box, 4);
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
  const fuzz::FastZone a = fuzz::float_zone(zone);
  judge_num2(a, zone.points, ref, hash % 16 == 0, hash);
  if (hash % 16 == 0) {  // the harness's motion against oracle::motion
    const std::vector<oracle::P2> footprint = oracle::footprint_samples(in.config.shape, 1);
    fuzz::cross_check_motion(footprint, zone.box.s_max, zone.box.alpha_max);
    fuzz::cross_check_motion(footprint, zone.box.s_min, (static_cast<oracle::Real>(zone.box.alpha_min) + zone.box.alpha_max) / 2);
  }
  fuzz::SweepPlan sweep;
  sweep.budget = kBudget;
  sweep.offset = hash;
  fuzz::judge_containment(in.config, in.box, zone, a, sweep);
  if (in.config.has_scanner) {
    if (fuzz::scan_coordinate_rule(zone.points, in.config.scanner.unit) == Domain::outside) {
      fuzz::report_finding("IN-1", "a zone with coordinates beyond 2^20 units answered safe");
    }
    fuzz::ScanGeometry g = fuzz::scan_geometry_of_hull(a.hull(), zone.radius.q, in.config.scanner);
    const std::size_t stride = fuzz::scan_stride(zone.scan.size(), g.hull.size(), kBudget / 10);
    fuzz::judge_scan(g, zone.scan, in.config.scanner, hash % stride, stride);
  }
  return 0;
}
