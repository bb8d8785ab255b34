// SPDX-License-Identifier: MIT
// REQ-FILE: SC-1 IN-1 OVF-1
// Target `sampling`: step 3* through the whole cycle (compute_zone with a scanner) and SC-1 on
// every sector against the exact sector extents of A(W; q) (judge/sc1.hpp: the reference's
// independent scan oracle, own exact hull, exact ray exits, vertex peaks), and NUM-1's d_j
// against the exact scan of the same zone (judge/num1.hpp's bound, kNum1ScanUnits).
// The record is the zone record (fuzz_input.hpp) with the scanner always on. A random scanner
// position is almost never inside conv(R), so flags bits 1-2 choose how the position is taken:
//   0: as written in the record (raw bits: outside, on an edge, anything);
//   1: on footprint point i (i from the low byte of the x field): a scanner on a corner;
//   2: at the mean of the footprint points (inside for a convex footprint);
//   3: at the midpoint of footprint points i and j (on an edge or a chord).
// theta, the field of view, N and the unit stay raw. Findings: a crash, UB or trapped FP
// exception (OVF-1); IN-1 (including d_j <= 2^20 units decided from the exact extents); SC-1.
#include <cmath>
#include <cstdio>

#include "fuzz/zone_run.hpp"
#include "judge/sc1.hpp"
#ifdef SAMS_LIBFUZZER
#include "fuzz/zone_mutator.hpp"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sams;
  using judge::Domain;
  using judge::Layout;
  judge::ZoneInput in;
  judge::decode_zone(data, size, &in);
  fuzz::g_current_input = &in;
  in.config.has_scanner = true;
  const std::uint32_t mode = (fuzz::byte_at(data, size, Layout::kFlags) >> 1) & 3u;
  const std::size_t n = in.shape.size();
  if (mode != 0 && n > 0) {
    const std::size_t i = fuzz::byte_at(data, size, Layout::kScanner) % n;
    const std::size_t j = fuzz::byte_at(data, size, Layout::kScanner + 4) % n;
    ScannerConfig& s = in.config.scanner;
    if (mode == 1) {
      s.x = in.shape[i].x;
      s.y = in.shape[i].y;
    } else if (mode == 2) {
      double x = 0, y = 0;  // the mean in double, then rounded: inside up to that rounding
      for (const Vec2& p : in.shape) {
        x += p.x;
        y += p.y;
      }
      s.x = static_cast<float>(x / static_cast<double>(n));
      s.y = static_cast<float>(y / static_cast<double>(n));
    } else {
      s.x = static_cast<float>((static_cast<double>(in.shape[i].x) + in.shape[j].x) / 2);
      s.y = static_cast<float>((static_cast<double>(in.shape[i].y) + in.shape[j].y) / 2);
    }
  }
  const judge::CoreZone core = fuzz::run_judged(in).core;
  if (core.status != Status::safe) return 0;
  const reference::ReferenceZone<float>& zone = core.zone;
  judge::ScanGeometry g = judge::scan_geometry(zone.points, zone.radius.q, in.config.scanner);
  fuzz::require(judge::judge_sc1(g, zone.scan, in.config.scanner));
  // The judge's per-sector extent against oracle::sector_extents, on one input in eight.
  if (fuzz::input_hash(data, size) % 8 == 0) {
    if (const std::string e = judge::cross_check_extents(g, in.config.scanner); !e.empty()) {
      fuzz::report_finding("harness", e.c_str());
    }
  }
  // Every sector was checked, so the scan rule is decided: outside answered safe is a finding
  // (it would also be a coverage failure, since then some d_j unit < extent).
  long double largest = 0;
  for (std::size_t j = 0; j < g.sectors(); ++j) largest = std::fmax(largest, judge::sector_extent(g, j));
  if (judge::scan_in_domain({largest}, in.config.scanner.unit) == Domain::outside) {
    fuzz::report_finding("IN-1", "a sector beyond 2^20 units answered safe");
  }
  if (judge::scan_coordinate_rule(zone.points, in.config.scanner.unit) == Domain::outside) {
    fuzz::report_finding("IN-1", "a zone with coordinates beyond 2^20 units answered safe");
  }
  return 0;
}
