// SPDX-License-Identifier: MIT
// Step 3*'s other paths against the Wide one. The float filter
// (core/include/sams/detail/sampling_filter_impl.hpp): on many random zones, (a) every d_j,
// status and diagnostic of the filtered sweep equals the Wide sweep's, and (b) every certified
// float extent lies within its stated bound of the Wide extent. The filter's fallback rate is
// printed and recorded (RecordProperty), and kept low on the demo's zones. The streamed vertices
// (sampling_stream_impl.hpp, SAMS_SCAN_STREAMED): the same d_j, status and diagnostic on every
// one of those zones, and every vertex field equal to the work buffer's.
// REQ-FILE: NUM-1
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "sams/convex_hull.hpp"
#include "sams/detail/sampling_impl.hpp"
#include "sams/detail/sampling_stream_impl.hpp"
#include "sams/pipeline.hpp"
#include "scenes/demo_vehicle.hpp"
#include "test_util.hpp"

namespace sams::test {
namespace {

using detail::ScanFilterProbe;
using detail::ScanPath;

constexpr float kPiF = 3.14159265358979323846f;

/// Adds one probe's counts to a total.
void add(ScanFilterProbe* total, const ScanFilterProbe& p) {
  total->sectors += p.sectors;
  total->fallbacks += p.fallbacks;
  total->rays += p.rays;
  total->rays_certified += p.rays_certified;
  total->bound_violations += p.bound_violations;
  total->worst_ratio = std::max(total->worst_ratio, p.worst_ratio);
  total->walk_float += p.walk_float;
  total->walk_wide += p.walk_wide;
  total->walk_violations += p.walk_violations;
  total->start_violations += p.start_violations;
  total->first_wide += p.first_wide;
  total->first_violations += p.first_violations;
}

/// Expects the streamed vertices of `hull` to be the work buffer's after a successful Wide run,
/// field by field (== on each double: the same arithmetic gives the same bits, up to the sign of a
/// zero): all eight where that run swept, the placed ones (x, y, norm) where it stored the
/// farthest vertex's bound in every sector instead (q below 2^-12 of farthest + q, or one vertex).
void expect_streamed_vertices_equal(const PreparedScannerT<float>& scanner, std::span<const Vec2> hull, float q,
                                    const std::vector<SamplingVertexOf<float>>& work, const std::string& what) {
  detail::StreamedVertexState<float> cache(scanner, hull, static_cast<double>(q));
  const detail::StreamedVerticesT<float> streamed(&cache);
  ASSERT_EQ(streamed.size(), hull.size()) << what;
  double farthest = 0;
  for (std::size_t i = 0; i < hull.size(); ++i) farthest = std::max(farthest, streamed.placed(i).norm);
  const auto qw = static_cast<double>(q);
  const bool swept = hull.size() > 1 && qw >= (farthest + qw) / 4096;
  // In the walk's order and backwards, so that the cache is both hit and missed.
  for (const bool backwards : {false, true}) {
    for (std::size_t k = 0; k < hull.size(); ++k) {
      const std::size_t i = backwards ? hull.size() - 1 - k : k;
      const SamplingVertexOf<float>& b = work[i];
      const detail::PlacedVertex<double> p = streamed.placed(i);
      EXPECT_TRUE(p.x == b.x && p.y == b.y && p.norm == b.norm) << what << ": vertex " << i;
      if (!swept) continue;
      const SamplingVertexOf<float> a = streamed[i];
      const double fa[8] = {a.x, a.y, a.nx, a.ny, a.norm, a.arc_start, a.edge_start, a.support};
      const double fb[8] = {b.x, b.y, b.nx, b.ny, b.norm, b.arc_start, b.edge_start, b.support};
      for (int f = 0; f < 8; ++f) {
        if (!(fa[f] == fb[f])) {
          ADD_FAILURE() << what << ": vertex " << i << " field " << f << " streamed " << fa[f] << " buffered " << fb[f];
          return;
        }
      }
    }
  }
}

/// Runs the Wide path, the streamed one (with no work buffer) and the filtered one on one zone and
/// expects the same scan, status and diagnostic, and the streamed vertices equal to the Wide run's
/// work buffer when it succeeded; the probe of the filtered run goes into `total`. Returns the
/// Wide run's status.
Status expect_same_scan(const PreparedScannerT<float>& scanner, std::span<const Vec2> hull, float q, ScanFilterProbe* total,
                        const std::string& what, std::vector<std::int32_t>* filtered_out = nullptr) {
  const auto n = static_cast<std::size_t>(scanner.config.sectors);
  std::vector<SamplingVertexOf<float>> work_w(hull.size());
  std::vector<SamplingVertexOf<float>> work_f(hull.size());
  std::vector<std::int32_t> wide(n, -7);
  std::vector<std::int32_t> filtered(n, -7);
  Diagnostic dw;
  Diagnostic df;
  const Status sw = detail::sampling_by<ScanPath::wide, float>(scanner, hull, q, work_w, wide, &dw, nullptr);
  std::vector<std::int32_t> streamed(n, -7);
  Diagnostic ds;
  const Status ss = detail::sampling_by<ScanPath::wide_streamed, float>(scanner, hull, q, std::span<SamplingVertexOf<float>>(),
                                                                        streamed, &ds, nullptr);
  EXPECT_EQ(sw, ss) << what << ": streamed";
  EXPECT_EQ(describe_string(dw), describe_string(ds)) << what << ": streamed";
  EXPECT_EQ(wide, streamed) << what << ": streamed";
  if (sw == Status::safe) expect_streamed_vertices_equal(scanner, hull, q, work_w, what);
  ScanFilterProbe probe;
  const Status sf = detail::sampling_by<ScanPath::float_filter, float>(scanner, hull, q, work_f, filtered, &df, &probe);
  EXPECT_EQ(sw, sf) << what;
  EXPECT_EQ(describe_string(dw), describe_string(df)) << what;
  for (std::size_t j = 0; j < n; ++j) {
    if (wide[j] != filtered[j]) {
      ADD_FAILURE() << what << ": sector " << j << " wide " << wide[j] << " filtered " << filtered[j];
      break;
    }
  }
  EXPECT_EQ(probe.bound_violations, 0) << what << ": worst |x_f - x_W| / e = " << probe.worst_ratio;
  EXPECT_EQ(probe.walk_violations, 0) << what;
  EXPECT_EQ(probe.start_violations, 0) << what;
  EXPECT_EQ(probe.first_violations, 0) << what;
  add(total, probe);
  if (filtered_out != nullptr) *filtered_out = filtered;
  return sw;
}

void report(const char* name, const ScanFilterProbe& t) {
  const double rate = t.sectors > 0 ? static_cast<double>(t.fallbacks) / static_cast<double>(t.sectors) : 0.0;
  std::printf("%s: %lld sectors, %lld fallbacks (%.3f %%), %lld of %lld float extents certified, worst |x_f - x_W| / e = %.3g, "
              "order comparisons (walk, peak sectors) %lld in float, %lld in Wide, first feature chosen in Wide %lld times\n",
              name, static_cast<long long>(t.sectors), static_cast<long long>(t.fallbacks), 100.0 * rate,
              static_cast<long long>(t.rays_certified), static_cast<long long>(t.rays), t.worst_ratio,
              static_cast<long long>(t.walk_float), static_cast<long long>(t.walk_wide),
              static_cast<long long>(t.first_wide));
  testing::Test::RecordProperty("sectors", std::to_string(t.sectors));
  testing::Test::RecordProperty("fallbacks", std::to_string(t.fallbacks));
  testing::Test::RecordProperty("worst_ratio", std::to_string(t.worst_ratio));
  testing::Test::RecordProperty("walk_wide", std::to_string(t.walk_wide));
}

/// Reports the run's figures; every certified extent was within its bound and every float order
/// decision agreed with Wide.
void expect_within_bounds(const char* name, const ScanFilterProbe& total) {
  report(name, total);
  EXPECT_EQ(total.bound_violations, 0) << name;
  EXPECT_EQ(total.walk_violations, 0) << name;
}

// REQ: NUM-1
TEST(SamplingFilter, DemoZonesOfRandomBoxesAndPolygons) {
  // The zones compute_zone scans: the demo footprint and regular n-gons, random velocity boxes.
  Rng rng{0x5a3517u};
  const auto u = [&] { return rng.unit(); };
  ScanFilterProbe total;
  int zones = 0;
  for (int c = 0; c < 600; ++c) {
    const auto n = static_cast<std::int32_t>(rng.in(0, 16));
    const scenes::DemoVehicle demo = n < 3 ? scenes::DemoVehicle() : scenes::demo_with_regular_polygon(n);
    auto vehicle = std::make_unique<Vehicle>();
    Diagnostic d;
    ASSERT_EQ(prepare_vehicle(demo.config(), vehicle.get(), &d), Status::safe) << describe_string(d);
    const auto v0 = static_cast<float>(-1.0 + 3.5 * u());
    const auto v1 = static_cast<float>(v0 + 0.2 * u());
    const auto w0 = static_cast<float>(-1.0 + 2.0 * u());
    const auto w1 = static_cast<float>(w0 + 0.4 * u());
    OwnedBuffers buf(*vehicle);
    Zone zone;
    if (compute_zone(*vehicle, VelocityBox{v0, v1, w0, w1}, buf.buffers(), &zone, &d) != Status::safe) continue;
    const std::span<const Vec2> hull(buf.hull.data(), static_cast<std::size_t>(zone.hull_count));
    const std::string what = "case " + std::to_string(c);
    std::vector<std::int32_t> last_filtered;
    ASSERT_EQ(expect_same_scan(vehicle->scanner, hull, zone.radius.q, &total, what, &last_filtered), Status::safe)
        << what;
    // compute_zone's own scan (the platform's path) is the same too.
    EXPECT_EQ(last_filtered, buf.scan) << what;
    if (HasFailure()) return;
    ++zones;
  }
  expect_within_bounds("demo zones", total);
  EXPECT_GT(zones, 300);
  // The filter must pay on the zones it is for: at most 5 % of the sectors fall back.
  EXPECT_LT(total.fallbacks * 20, total.sectors);
}

// REQ: NUM-1
TEST(SamplingFilter, RandomHullsScannersAndBuffers) {
  // Direct calls: random convex hulls (some with near-degenerate short edges and vertex
  // clusters), scanners anywhere inside (at a vertex, on an edge, inside), q from q_num to 60 %
  // of the zone, 1 to 700 sectors, units from 2^-20 to 2^-10 of the zone.
  Rng rng{0xf117e7u};
  const auto u = [&] { return rng.unit(); };
  ScanFilterProbe total;
  int cases = 0;
  for (int c = 0; c < 3000; ++c) {
    const double m = std::ldexp(1.0, static_cast<int>(u() * 12) - 6);
    std::vector<Vec2> pts;
    const auto k = static_cast<int>(rng.in(1, 24));
    for (int i = 0; i < k; ++i) {
      const double a = u() * 6.283185307179586;
      const double r = m * (c % 3 == 0 ? 1.0 - 1e-4 * u() : u());
      pts.push_back({static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a))});
      if (u() < 0.2) {  // a near copy: an edge far shorter than q
        const double s = m * std::ldexp(1.0, -(8 + static_cast<int>(u() * 16)));
        pts.push_back({static_cast<float>(r * std::cos(a) + s * (u() - 0.5)),
                       static_cast<float>(r * std::sin(a) + s * (u() - 0.5))});
      }
    }
    const std::vector<Vec2> hull = hull_of(pts);
    if (HasFailure()) return;
    const RandomScan scan = random_scan(hull, 0.2, 0.4, 11, false, u);
    if (!(scan.largest > 0) || !scan.vehicle) continue;  // a point hull, or a scanner rounded outside
    const float q = scan.q;
    const auto& vehicle = scan.vehicle;
    const std::string what = "case " + std::to_string(c);
    (void)expect_same_scan(vehicle->scanner, hull, q, &total, what);
    if (HasFailure()) return;
    ++cases;
  }
  expect_within_bounds("random hulls", total);
  EXPECT_GT(cases, 2000);
  EXPECT_GT(total.rays_certified, 0);
}

// REQ: NUM-1
TEST(SamplingStreamed, RepeatedVerticesTinyQAndOneVertexGiveTheBufferedScan) {
  // What only a direct caller gives step 3*: a hull with vertices repeated (zero-length edges,
  // whose normal is handed on from the edge before; runs of up to three copies, and the copy
  // across the wrap from the last vertex to the first), q too small for the sweep (q = 0 and
  // q = 2^-16 of the zone: every sector gets the farthest vertex's bound), and a one-vertex
  // hull. The streamed path must give the buffered path's status, diagnostic and every d_j, and,
  // where the Wide run prepared its vertices, each of them field for field.
  Rng rng{0x57a3ed5u};
  const auto u = [&] { return rng.unit(); };
  ScanFilterProbe total;
  int repeated = 0;
  int cases = 0;
  for (int c = 0; c < 1500; ++c) {
    std::vector<Vec2> pts;
    const auto k = static_cast<int>(rng.in(1, 16));
    for (int i = 0; i < k; ++i) {
      const double a = u() * 6.283185307179586;
      const double r = 1.0 + u();
      pts.push_back({static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a))});
    }
    std::vector<Vec2> hull = hull_of(pts);
    if (HasFailure()) return;
    const RandomScan scan = random_scan(hull, 0.2, 0.4, 11, false, u);
    if (!(scan.largest > 0) || !scan.vehicle) continue;
    // Repeat some vertices in place (the hull stays counter-clockwise, with zero-length edges).
    std::vector<Vec2> with_repeats;
    for (std::size_t i = 0; i < hull.size(); ++i) {
      with_repeats.push_back(hull[i]);
      const std::int64_t copies = c % 2 == 0 && u() < 0.3 ? rng.in(1, 3) : 0;
      for (std::int64_t j = 0; j < copies; ++j) with_repeats.push_back(hull[i]);
      repeated += copies > 0 ? 1 : 0;
    }
    if (c % 7 == 0) with_repeats.push_back(hull[0]);  // the copy across the wrap
    const int q_kind = c % 5;
    const float q = q_kind == 0 ? 0.0f : q_kind == 1 ? static_cast<float>(std::ldexp(scan.largest, -16)) : scan.q;
    const std::string what = "case " + std::to_string(c) + " q kind " + std::to_string(q_kind);
    (void)expect_same_scan(scan.vehicle->scanner, with_repeats, q, &total, what);
    if (HasFailure()) return;
    ++cases;
  }
  // One vertex: the scanner on it.
  {
    const std::vector<Vec2> one{{0.5f, -0.25f}};
    const RandomScan scan = random_scan(std::vector<Vec2>{{0.5f, -0.25f}, {1.5f, -0.25f}, {0.5f, 0.75f}}, 0.2, 0.4, 11,
                                        false, u);
    if (scan.vehicle) {
      (void)expect_same_scan(scan.vehicle->scanner, one, 0.125f, &total, "one vertex");
    }
  }
  EXPECT_GT(cases, 1000);
  EXPECT_GT(repeated, 500);
}

}  // namespace
}  // namespace sams::test
