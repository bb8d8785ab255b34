// SPDX-License-Identifier: MIT
#include "replay_checks.hpp"

#include <algorithm>
#include <cfenv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <memory>

#include "reference/oracle_tangent.hpp"
#include "judge/domain.hpp"
#include "judge/hull.hpp"
#include "judge/num1.hpp"
#include "reference/oracle_braking.hpp"
#include "reference/oracle_geometry.hpp"
#include "judge/sc1.hpp"
#include "judge/suite.hpp"
#include "reference/oracle_points.hpp"
#include "reference/reference.hpp"
#include "sams/pipeline.hpp"

namespace sams::cli {
namespace {

using LD = long double;
using reference::Mp;

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", v);
  return buffer;
}

std::string point(LD x, LD y) { return "(" + num(static_cast<double>(x)) + ", " + num(static_cast<double>(y)) + ")"; }

ReplayCheck make(const char* id, const char* verdict, std::string detail, std::optional<double> worst = {}) {
  return ReplayCheck{id, verdict, std::move(detail), worst};
}
ReplayCheck pass(const char* id, std::string detail, std::optional<double> worst = {}) {
  return make(id, "pass", std::move(detail), worst);
}
ReplayCheck fail(const char* id, std::string detail, std::optional<double> worst = {}) {
  return make(id, "fail", std::move(detail), worst);
}
ReplayCheck not_run(const char* id, std::string detail) { return make(id, "not-run", std::move(detail)); }
ReplayCheck verdict(const char* id, bool holds, std::string detail, std::optional<double> worst = {}) {
  return make(id, holds ? "pass" : "fail", std::move(detail), worst);
}

// ---------------------------------------------------------------------------------------------
// The domain of docs/requirements.md §3 as judge/domain.hpp decides it, every rule an input breaks
// in words (the log), with the statuses that name them.

DomainVerdict restate_domain(const VehicleConfig& c, const VelocityBox& b) {
  judge::DomainLog log;
  const judge::Domain d = judge::input_domain(c, b, &log);
  DomainVerdict v;
  v.verdict = judge::domain_name(d);
  v.broken = log.rules(judge::Domain::outside);
  v.borderline = log.rules(judge::Domain::borderline);
  v.not_evaluated = log.not_evaluated;
  v.statuses = log.statuses();
  return v;
}

// ---------------------------------------------------------------------------------------------
// The float32 core, called directly (no copies), with the FP flags and the allocations of the
// production calls alone.

struct DirectRun {
  std::unique_ptr<Vehicle> vehicle = std::make_unique<Vehicle>();
  std::unique_ptr<ZoneStorage> storage = std::make_unique<ZoneStorage>();
  Zone zone{};
  Diagnostic why{};
  Status prepared = Status::safe;
  Status status = Status::safe;
  int flags = 0;
  long allocations = 0;

  DirectRun(const VehicleConfig& config, const VelocityBox& box) {
    const ZoneBuffers buffers = storage->buffers();
    const long before = judge::allocation_count();
    std::feclearexcept(FE_ALL_EXCEPT);
    prepared = prepare_vehicle(config, vehicle.get(), &why);
    status = prepared == Status::safe ? compute_zone(*vehicle, box, buffers, &zone, &why) : prepared;
    flags = std::fetestexcept(FE_OVERFLOW | FE_INVALID | FE_DIVBYZERO);
    std::feclearexcept(FE_ALL_EXCEPT);
    allocations = judge::allocation_count() - before;
  }

  [[nodiscard]] std::span<const Vec2> points() const {
    return std::span<const Vec2>(storage->points).first(static_cast<std::size_t>(zone.point_count));
  }
  [[nodiscard]] std::span<const Vec2> hull() const {
    return std::span<const Vec2>(storage->hull).first(static_cast<std::size_t>(zone.hull_count));
  }
  [[nodiscard]] std::span<const std::int32_t> scan() const {
    return std::span<const std::int32_t>(storage->scan).first(static_cast<std::size_t>(zone.scan_count));
  }
};

template <class T>
bool same_bytes(std::span<const T> a, std::span<const T> b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size_bytes()) == 0);
}

template <class T>
bool same_bytes(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

bool same_text(const char* a, const char* b) { return a == b || (a && b && std::strcmp(a, b) == 0); }

bool same_diagnostic(const Diagnostic& a, const Diagnostic& b) {
  return a.status == b.status && same_text(a.field, b.field) && a.index == b.index && same_text(a.member, b.member) &&
         same_bytes(a.value, b.value) && same_bytes(a.limit, b.limit);
}

bool same_run(const DirectRun& a, const DirectRun& b) {
  return a.prepared == b.prepared && a.status == b.status && same_diagnostic(a.why, b.why) &&
         same_bytes(a.zone, b.zone) && same_bytes(a.points(), b.points()) && same_bytes(a.hull(), b.hull()) &&
         same_bytes(a.scan(), b.scan());
}

bool same_as_owned(const DirectRun& a, const reference::ReferenceZone<float>& z) {
  return a.status == z.status && same_bytes(a.zone.box, z.box) && same_bytes(a.zone.radius, z.radius) &&
         same_bytes(a.points(), std::span<const Vec2>(z.points)) && same_bytes(a.hull(), std::span<const Vec2>(z.hull)) &&
         same_bytes(a.scan(), std::span<const std::int32_t>(z.scan));
}

std::string flag_names(int flags) {
  std::string s;
  const auto add = [&s](const char* name) { s += (s.empty() ? "" : ", ") + std::string(name); };
  if (flags & FE_OVERFLOW) add("FE_OVERFLOW");
  if (flags & FE_INVALID) add("FE_INVALID");
  if (flags & FE_DIVBYZERO) add("FE_DIVBYZERO");
  return s;
}

bool outputs_finite(const DirectRun& r) {
  const Zone& z = r.zone;
  bool ok = std::isfinite(z.box.s_min) && std::isfinite(z.box.s_max) && std::isfinite(z.box.alpha_min) &&
            std::isfinite(z.box.alpha_max) && std::isfinite(z.radius.q) && z.radius.q >= 0.0f;
  for (const auto span : {r.points(), r.hull()}) {
    for (const Vec2& p : span) ok = ok && std::isfinite(p.x) && std::isfinite(p.y);
  }
  for (const std::int32_t d : r.scan()) ok = ok && d >= 0;
  return ok;
}

/// IN-1's buffer half: compute_zone with each buffer one element too small must answer
/// capacity_exceeded and leave every byte behind the given capacity untouched.
std::string capacity_problem(const Vehicle& vehicle, const VelocityBox& box) {
  const std::size_t k = static_cast<std::size_t>(zone_point_count(vehicle.shape_count, vehicle.arc_segments));
  const std::size_t sectors = vehicle.has_scanner ? static_cast<std::size_t>(vehicle.scanner.config.sectors) : 0;
  const char* names[] = {"points", "scratch", "hull", "sampling", "scan"};
  constexpr unsigned char kSentinel = 0xA5;
  constexpr std::size_t kSlack = 8;
  for (int which = 0; which < 5; ++which) {
    if ((which == 3 && !vehicle.has_scanner) || (which == 4 && sectors == 0)) {
      continue;
    }
    const std::size_t need[5] = {k, k, static_cast<std::size_t>(hull_capacity(static_cast<std::int32_t>(k))),
                                 vehicle.has_scanner ? k : 0, sectors};
    std::vector<Vec2> points(need[0] + kSlack), scratch(need[1] + kSlack), hull(need[2] + kSlack);
    std::vector<SamplingVertexOf<float>> sampling(need[3] + kSlack);
    std::vector<std::int32_t> scan(need[4] + kSlack);
    const auto fill = [](auto& v) { std::memset(static_cast<void*>(v.data()), kSentinel, v.size() * sizeof(v[0])); };
    fill(points), fill(scratch), fill(hull), fill(sampling), fill(scan);
    std::size_t given[5];
    for (int i = 0; i < 5; ++i) given[i] = need[i] - (i == which ? 1 : 0);
    const ZoneBuffers buffers{std::span(points.data(), given[0]), std::span(scratch.data(), given[1]),
                              std::span(hull.data(), given[2]), std::span(sampling.data(), given[3]),
                              std::span(scan.data(), given[4])};
    Zone zone;
    const Status st = compute_zone(vehicle, box, buffers, &zone);
    const auto untouched = [](const auto& v, std::size_t from) {
      const auto* bytes = reinterpret_cast<const unsigned char*>(v.data());
      for (std::size_t i = from * sizeof(v[0]); i < v.size() * sizeof(v[0]); ++i) {
        if (bytes[i] != kSentinel) return false;
      }
      return true;
    };
    const bool clean = untouched(points, given[0]) && untouched(scratch, given[1]) && untouched(hull, given[2]) &&
                       untouched(sampling, given[3]) && untouched(scan, given[4]);
    if (st != Status::capacity_exceeded || !clean) {
      return std::string("with ") + names[which] + " one element too small (" + std::to_string(given[which]) +
             " of " + std::to_string(need[which]) + ") compute_zone answered " + status_name(st) +
             (clean ? "" : " and wrote past a buffer's capacity");
    }
  }
  return "";
}

/// The hull step's contract on the core's output (judge/hull.hpp, exact).
std::string hull_problem(std::span<const Vec2> w, std::span<const Vec2> hull) {
  const judge::HullProblem p = judge::hull_problem(w, hull);
  return p.ok() ? "" : std::string(p.what) + " at " + point(p.point.x, p.point.y);
}

std::string sweep_detail(const oracle::SweepReport& r, const char* what) {
  std::string s = std::string(what) + ": " + std::to_string(r.checked) + " points checked, worst excess " +
                  num(static_cast<double>(r.worst_excess)) + " m";
  if (!r.holds) {
    s += " (footprint point " + point(r.footprint_point.x, r.footprint_point.y) + " moved by s = " +
         num(static_cast<double>(r.s)) + ", alpha = " + num(static_cast<double>(r.alpha)) + ", lambda = " +
         num(static_cast<double>(r.lambda)) + " to " + point(r.image.x, r.image.y) + ")";
  }
  return s;
}

ReplayCheck bm2_check(const oracle::BrakingCoverageReport& r) {
  std::string d = "BM(v, w) inside the braking box at " + std::to_string(r.checked) +
                  " samples of the velocity box (oracle BM in MPFR); worst excess " + num(r.worst_excess) + " m|rad";
  if (!r.holds) {
    d += std::string(" beyond ") + r.worst_bound + " at (v, w) = " + point(r.worst_v, r.worst_w);
  }
  return verdict("BM-2", r.holds, d, r.worst_excess);
}

ReplayCheck sc1_check(const judge::Verdict& v) {
  return verdict("SC-1", !v.failed(), std::to_string(v.cases) + " sectors (judge/sc1.hpp): worst " + num(v.worst) +
                                          " units beyond the limit; " + v.witness,
                 v.worst);
}

std::string scalar_summary(const judge::Comparison& c) {
  return "worst " + c.worst_name + " at " + num(c.worst_error) + " of its bound (scale " + num(c.scale) +
         " m, point bound " + num(c.point_bound) + " m)";
}

}  // namespace

std::vector<std::string> ReplayResult::failing() const {
  std::vector<std::string> ids;
  for (const ReplayCheck& c : checks) {
    if (c.verdict == "fail") ids.push_back(c.id);
  }
  return ids;
}

ReplayResult run_replay_checks(const VehicleConfig& config, const VelocityBox& box, const ReplayOptions& options) {
  ReplayResult out;
  const DirectRun first(config, box);
  const DirectRun second(config, box);
  const bool safe = first.status == Status::safe;
  out.status = status_name(first.status);
  out.domain = restate_domain(config, box);
  const DomainVerdict& dom = out.domain;
  const std::string rules = dom.broken.empty() ? "" : dom.broken.front() + (dom.broken.size() > 1 ? " (+" +
                                                      std::to_string(dom.broken.size() - 1) + " more)" : "");

  // domain: an input inside SPEC §3 (restated) must not be rejected.
  if (!safe && dom.verdict == "inside") {
    if (first.status == Status::scan_overflow || first.status == Status::capacity_exceeded) {
      out.checks.push_back(pass("domain", std::string("rejected with ") + out.status +
                                              ", a rule the restatement cannot judge before the zone exists"));
    } else {
      out.checks.push_back(fail("domain", std::string("the core rejected an input inside SPEC §3 (restated) with ") +
                                              out.status + ": not unsafe (the vehicle stops), but the core's "
                                              "domain is stricter than SPEC §3 and its documented extensions"));
    }
  } else {
    out.checks.push_back(pass("domain", "SPEC §3 restated: " + dom.verdict + (rules.empty() ? "" : ", " + rules) +
                                            "; the core answered " + out.status +
                                            (dom.verdict == "outside" && safe ? " (IN-1 judges that)" : "")));
  }

  // IN-1: out of the domain is never safe, and gets the status of a rule it breaks; buffers.
  std::string in1;
  if (dom.verdict == "outside" && safe) {
    in1 = "an input outside SPEC §3 was answered safe: " + rules;
  } else if (dom.verdict == "outside" &&
             std::find(dom.statuses.begin(), dom.statuses.end(), first.status) == dom.statuses.end()) {
    in1 = std::string("rejected with ") + out.status + ", which names none of the rules broken: " + rules;
  } else if (first.prepared == Status::safe) {
    in1 = capacity_problem(*first.vehicle, box);
  }
  if (in1.empty()) {
    const std::string buffers = first.prepared == Status::safe ? "; every buffer one element too small is refused "
                                                                 "(capacity_exceeded) and nothing is written past it"
                                                               : "";
    out.checks.push_back(pass("IN-1", std::string(dom.verdict == "outside" ? "out of the domain and rejected with "
                                                                          : "answered ") +
                                          out.status + buffers));
  } else {
    out.checks.push_back(fail("IN-1", in1));
  }

  // OVF-1: no FP exception inside the production calls; a safe zone is finite.
  const int flags = first.flags | second.flags;
  if (flags != 0) {
    out.checks.push_back(fail("OVF-1", "prepare_vehicle + compute_zone raised " + flag_names(flags) +
                                           " (status " + out.status + ")"));
  } else if (safe && !(outputs_finite(first) && outputs_finite(second))) {
    out.checks.push_back(fail("OVF-1", "the core answered safe with a non-finite or negative output"));
  } else {
    out.checks.push_back(pass("OVF-1", "no FE_OVERFLOW, FE_INVALID or FE_DIVBYZERO inside prepare_vehicle + "
                                       "compute_zone (two runs)" + std::string(safe ? "; every output finite" : "")));
  }

  reference::ReferenceZone<float> f32;
  if (safe) {
    f32 = reference::core_zone_f32(config, box);
  }
  // DET-1: no allocation, two runs bit-identical (and the owned copy the oracles see).
  {
    std::string det;
    if (first.allocations != 0 || second.allocations != 0) {
      det = std::to_string(std::max(first.allocations, second.allocations)) +
            " allocations in prepare_vehicle + compute_zone";
    } else if (!same_run(first, second)) {
      det = "two runs on identical inputs differ";
    } else if (safe && !same_as_owned(first, f32)) {
      det = "the run with exact-size buffers (reference::core_zone_f32) differs from the run with full storage";
    }
    out.checks.push_back(det.empty() ? pass("DET-1", "no allocation; two runs bit-identical (status, diagnostic, "
                                                     "box, q, W, hull, scan)" +
                                                     std::string(safe ? "; equal to the exact-size-buffer run" : ""))
                                     : fail("DET-1", det));
  }

  if (!safe) {
    const std::string why = std::string("the core rejected the input (") + out.status + "): no zone to check";
    for (const char* id : {"BM-1", "BM-2", "SZ-1", "SZ-2", "SZ-3", "SC-1", "HULL"}) {
      out.checks.push_back(not_run(id, why));
    }
    // NUM-1 still demands the same answer from the reference.
    const judge::Comparison c = judge::compare(config, box);
    out.reference_status = status_name(c.status_ref);
    out.checks.push_back(verdict("NUM-1", c.num1_holds,
                                 std::string("float32 core ") + status_name(c.status_f32) + ", MPFR reference " +
                                     status_name(c.status_ref) + (c.num1_holds ? ": the same rejection" : "")));
    out.checks.push_back(not_run("NUM-2", why));
    return out;
  }

  const reference::ReferenceZone<Mp> ref = reference::reference_zone_mpfr(config, box);
  out.reference_status = status_name(ref.status);
  if (options.break_q_half) {
    f32.radius.q /= 2;
  }
  out.checks.push_back(check_bm1(config, box, *first.vehicle));
  const std::vector<oracle::P2> w = oracle::to_oracle_points(f32.points);
  // SZ-1's construction too: containment passes a zone too large, this pins W to Fig. 8.
  const oracle::TangentReport tangent = oracle::check_tangent_points(config.shape, config.arc_segments, f32.box, f32.points);
  const std::string tangent_detail = "step 2*'s points on the exact tangent polygon (Fig. 8): worst " +
                                     num(static_cast<double>(tangent.worst)) + " of the allowed distance, at W[" +
                                     std::to_string(tangent.worst_index) + "]";
  if (ref.status == Status::safe) {
    const judge::SuiteReport s = judge::check_zone(config, box, f32, ref);
    out.checks.push_back(bm2_check(s.bm2));
    out.checks.push_back(verdict("SZ-1", s.sz1.holds && tangent.holds,
                                 sweep_detail(s.sz1, "the reference's step 2, q = 0") + "; " + tangent_detail,
                                 static_cast<double>(s.sz1.worst_excess)));
    const bool sz2 = s.sz2.holds && s.sz2_margin_free.holds;
    out.checks.push_back(verdict("SZ-2", sz2,
                                 sweep_detail(s.sz2, "A(W; q) over the braking box") + "; " +
                                     sweep_detail(s.sz2_margin_free, "A(W_ref; q_A + q_B) over its box"),
                                 static_cast<double>(std::max(s.sz2.worst_excess, s.sz2_margin_free.worst_excess))));
    out.checks.push_back(verdict("SZ-3", s.sz3.holds, sweep_detail(s.sz3, "A(W; q) over the velocity box"),
                                 static_cast<double>(s.sz3.worst_excess)));
    out.checks.push_back(s.has_scan ? sc1_check(s.sc1) : not_run("SC-1", "no scanner"));
  } else {
    // The reference rejects what the core accepted (NUM-1 fails below); the oracles that need
    // only the float zone still run, as judge::check_zone composes them.
    const judge::SuiteOptions o;
    out.checks.push_back(bm2_check(oracle::check_braking_box(config, box, f32.box, o.bm_grid, o.bm_random, o.sweep.seed)));
    out.checks.push_back(verdict("SZ-1", tangent.holds,
                                 tangent_detail + "; the sweep of the reference's step 2 not run (the reference "
                                                  "rejected the input: " + out.reference_status + ")"));
    const judge::FastZone a(w, f32.radius.q);
    const std::vector<oracle::P2> footprint = oracle::footprint_samples(config.shape, o.sweep.per_edge);
    const BrakingBoxT<oracle::Real> b{f32.box.s_min, f32.box.s_max, f32.box.alpha_min, f32.box.alpha_max};
    const oracle::SweepReport sz2 = judge::sweep_braking_box(footprint, b, a, o.sweep);
    out.checks.push_back(verdict("SZ-2", sz2.holds, sweep_detail(sz2, "A(W; q) over the braking box"),
                                 static_cast<double>(sz2.worst_excess)));
    const oracle::SweepReport sz3 = judge::sweep_velocity_box(config, box, footprint, a, o.sweep);
    out.checks.push_back(verdict("SZ-3", sz3.holds, sweep_detail(sz3, "A(W; q) over the velocity box"),
                                 static_cast<double>(sz3.worst_excess)));
    out.checks.push_back(config.has_scanner
                             ? sc1_check(judge::judge_sc1(std::span<const oracle::P2>(w), f32.radius.q, config.scanner, f32.scan))
                             : not_run("SC-1", "no scanner"));
  }
  const std::string hull = hull_problem(first.points(), first.hull());
  out.checks.push_back(hull.empty() ? pass("HULL", std::to_string(first.hull().size()) + " hull vertices of " +
                                                       std::to_string(first.points().size()) +
                                                       " points: exactly counter-clockwise, strictly convex, complete")
                                    : fail("HULL", hull));
  const judge::Comparison c = judge::compare_zones(f32, ref, config);
  if (!c.compared) {
    out.checks.push_back(fail("NUM-1", std::string("float32 core safe, MPFR reference ") + out.reference_status));
    out.checks.push_back(not_run("NUM-2", "the reference has no zone"));
  } else {
    out.checks.push_back(verdict("NUM-1", c.num1_holds, scalar_summary(c), c.worst_error));
    out.checks.push_back(verdict("NUM-2", c.num2_holds,
                                 "A(W_ref; q_A + q_B) inside A(W_f32; q_f32) at " + std::to_string(c.num2_points) +
                                     " boundary points; worst excess " + num(c.num2_worst_excess) + " m",
                                 c.num2_worst_excess));
  }
  return out;
}

}  // namespace sams::cli
