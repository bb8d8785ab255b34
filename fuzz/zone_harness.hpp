// SPDX-License-Identifier: MIT
// What the zone targets (zone_diff, zone_diff_mpfr, sampling) share: the float32 core run the way
// production runs it (a static prepared vehicle, static caller buffers of exactly the required
// size with a sentinel after each, FP traps around the float32 calls only), the IN-1 judgement
// against domain_oracle.hpp, and fast forms of the oracles (SC-1, SZ-2, SZ-3, NUM-2, BM-2) built
// from the reference's independent oracle functions (reference/oracle_*.hpp).
//
// zone_harness.cpp holds the definitions. The libFuzzer build compiles it like reference/ (-O2,
// strict FP, no coverage or sanitizers: the judge, not the subject); the ctest replay build
// compiles it with ASan + UBSan like everything else.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "fuzz/domain_oracle.hpp"
#include "fuzz/fuzz_input.hpp"
#include "reference/oracle_geometry.hpp"
#include "reference/oracle_swept.hpp"
#include "reference/reference.hpp"
#include "sams/pipeline.hpp"

namespace sams::fuzz {

using oracle::P2;
using oracle::Real;

/// The float32 core's answer on one input, with owned copies of its outputs.
struct CoreZone {
  Status prepared = Status::safe;  ///< prepare_vehicle
  Status status = Status::safe;    ///< compute_zone (= prepared when that failed)
  Diagnostic diagnostic{};
  reference::ReferenceZone<float> zone;  ///< status, box, radius, W, hull, scan when safe
};

/// Buffer sizing of one run: exact (every buffer exactly as large as required), or one buffer
/// one element short (then capacity_exceeded and nothing written is expected).
struct BufferPlan {
  bool short_one = false;
  int which = 0;  ///< 0 points, 1 scratch, 2 hull, 3 sampling, 4 scan
};

/// prepare_vehicle + compute_zone, each under FpTrap, into exactly sized static buffers; checks
/// that nothing was written past a buffer's size (IN-1) and, with a short buffer, that nothing at
/// all was written and the status is capacity_exceeded.
CoreZone run_core(const VehicleConfig& config, const VelocityBox& velocity, BufferPlan plan = {});

/// The rules of SPEC §3 that can be decided before the zone exists: configuration, velocity box
/// (u <= 1.5 v_m) and braking box (|alpha| / L, angle range).
Domain input_domain(const VehicleConfig& config, const VelocityBox& velocity);

/// IN-1 of one run: a configuration or input inside SPEC §3 refused, or one outside answered safe.
/// For scan_overflow the scan rule is judged from the exact extents of the zone computed without
/// the scanner (same W and q); for a safe zone the caller judges the scan rule with SC-1.
void judge_domain(const VehicleConfig& config, const VelocityBox& velocity, const CoreZone& core, Domain domain);

/// Whether the scan rules (max |W| <= 2^20 units, d_j <= 2^20 units) are borderline for this
/// input: from the float zone computed without the scanner and its exact extents.
bool scan_rule_borderline(const VehicleConfig& config, const VelocityBox& velocity);

/// The coordinate rule of the scan on a computed zone: max |W_k.x|, |W_k.y| against 2^20 units.
Domain scan_coordinate_rule(std::span<const Vec2> w, float unit);

// --- Hull ------------------------------------------------------------------------------------

/// The oracle's exact hull and orientation (reference/oracle_geometry.hpp): every hull of the
/// harness is exact, the zone's points being floats or doubles.
using oracle::exact_hull;
using oracle::orientation_sign;

// --- SC-1 ------------------------------------------------------------------------------------
// The exact extent of A(hull; q) in a sector as oracle_scan.hpp defines it (the far exits of the
// two boundary rays, and |P| + q of every hull vertex whose direction lies in the sector), from
// its own hull (exact_hull in C0, moved rigidly by oracle::to_scanner_frame), with the offset
// edges precomputed, each boundary ray evaluated once, and each vertex peak put in its sector by
// index, so that a scan costs O((N + hull) hull) instead of O(N hull) hypot calls.

struct ScanGeometry {
  std::vector<P2> hull;        ///< conv(W) in the scanner frame (exact_hull), counter-clockwise
  std::vector<Real> norms;     ///< |P| of each hull vertex
  std::vector<Real> directions;///< atan2 of each hull vertex
  std::vector<P2> edges;       ///< hull[i + 1] - hull[i]
  std::vector<P2> offsets;     ///< hull[i] moved out by q along the edge's outward normal
  std::vector<Real> angles;    ///< the N + 1 sector boundaries (oracle::sector_angles)
  std::vector<Real> rays;      ///< far exit of A(hull; q) along each boundary (computed lazily)
  std::vector<char> ray_done;
  std::vector<std::vector<std::size_t>> peaks;  ///< per sector: the vertices whose direction is in it
  Real q = 0;
  Real farthest = 0;           ///< max |P| + q: no sector extends beyond it
};

ScanGeometry scan_geometry(std::span<const Vec2> w, float q, const ScannerConfig& scanner);
/// The same from conv(W) in C0 (e.g. FastZone::hull()): re-hulling only the hull's vertices.
ScanGeometry scan_geometry_of_hull(std::span<const P2> hull_c0, Real q, const ScannerConfig& scanner);
/// The exact extent of sector j (m).
Real sector_extent(ScanGeometry& g, std::size_t j);

struct ScanCheck {
  std::size_t checked = 0;
  Real largest_extent = 0;  ///< over the checked sectors (m)
  int worst_short = -1;
  Real worst_shortfall_units = 0;
  int worst_excess = -1;
  Real worst_excess_units = 0;
};

/// SC-1 on sectors j = first, first + stride, ...: covered (d_j unit >= extent - 1e-15 max(1,
/// extent), oracle_geometry.hpp's tolerance) and tight (d_j unit <= 1.002 extent + unit); aborts
/// on a violation.
ScanCheck judge_scan(ScanGeometry& g, std::span<const std::int32_t> scan, const ScannerConfig& scanner,
                     std::size_t first, std::size_t stride);

/// NUM-1 for the d_j as the zone targets judge it. SPEC asks |d_j(f32) - d_j(ref)| <= 1 unit,
/// but the float32 zone A(W_f32; q_f32) is itself off the reference zone by W's rounding
/// (~2^-24 M), and a ray that leaves the zone at grazing incidence (facing >= q / t) moves by up
/// to t / q times that: at 1 um the float32 zone's exact extent can lie 17 units from the
/// reference zone's, and SC-1 asks d_j to cover the float32 zone (the open NUM-1 grazing finding,
/// corpus/README.md). No float32 core can do better, so a sector's bound is 1 unit plus the
/// distance between the exact extents of the two zones there: float_resolution's analogue for
/// d_j, a harness decision (reference/compare.hpp and the properties keep the SPEC's 1 unit).
/// Every sector beyond 1 unit is also judged by SC-1, the float32 d_j against its zone
/// (judge_scan) and the reference's d_j against the reference zone (`reference` names the
/// instantiation in the finding), so a sweep error on either side shows. SAMS_FUZZ_STRICT_NUM1=1
/// in the environment restores the plain 1 unit.
struct ScanNum1 {
  long worst = -1;         ///< the sector farthest beyond its bound, -1 when every d_j holds
  Real excess = 0;         ///< |d_f32 - d_ref| - bound there (units)
  Real float_extent = 0;   ///< exact extents there (units), of the float32 and reference zones
  Real ref_extent = 0;
  std::size_t widened = 0; ///< sectors beyond 1 unit that the zones' own difference explains
};
/// True when some |d_j(f32) - d_j(ref)| exceeds 1 unit (or N differs): judge_scan_num1 is needed.
inline bool scans_differ(std::span<const std::int32_t> a, std::span<const std::int32_t> b) {
  if (a.size() != b.size()) return true;
  for (std::size_t j = 0; j < a.size(); ++j) {
    if (a[j] - static_cast<std::int64_t>(b[j]) > 1 || b[j] - static_cast<std::int64_t>(a[j]) > 1) return true;
  }
  return false;
}
ScanNum1 judge_scan_num1(const reference::ReferenceZone<float>& f, std::span<const std::int32_t> ref_scan,
                         std::span<const P2> ref_points, Real ref_q, const ScannerConfig& scanner,
                         const char* reference);

/// The harness's extents against oracle::sector_extents (a self-check; aborts on disagreement).
void cross_check_extents(ScanGeometry& g, const ScannerConfig& scanner);

/// How many sectors of a scan the fast targets check: every sector while (N + 1) x hull stays
/// below `budget`, else every stride-th from an offset picked by the input.
std::size_t scan_stride(std::size_t sectors, std::size_t hull, std::size_t budget);

/// A cheap deterministic hash of the input (FNV-1a), for offsets that differ between inputs.
std::uint32_t input_hash(const std::uint8_t* data, std::size_t size);

// --- Containment -------------------------------------------------------------------------------

/// A(P; q) with the membership of oracle::ConvexZone (distance to conv(P) minus q, against the
/// same tolerance 1e-15 max(1, |coordinates|, q)), decided by signed distances to the edge lines
/// (unit normals precomputed; a first pass in double) and falling back to exact segment
/// distances (long double) only for the edges a point is near or beyond. exact_hull of P;
/// agrees with oracle::hull_distance on that hull (cross_check_zone).
class FastZone {
 public:
  FastZone(std::span<const P2> points, Real q);
  /// dist(x, conv(P)) - q - tolerance(x): <= 0 inside.
  [[nodiscard]] Real excess(P2 x) const;
  [[nodiscard]] const std::vector<P2>& hull() const { return hull_; }
  [[nodiscard]] Real q() const { return q_; }

 private:
  [[nodiscard]] Real distance(P2 x) const;
  std::vector<P2> hull_;
  std::vector<P2> normals_;  ///< outward unit normal of edge i (hull[i] -> hull[i + 1])
  // The same in double for a first pass that only sorts out the points far inside or far
  // outside (by 1e-9 of the scale, 10^7 times double's rounding); everything near is long double.
  std::vector<double> hx_, hy_, nx_, ny_;
  double margin_ = 0;
  Real q_ = 0;
  Real scale_ = 1;
};

FastZone float_zone(const reference::ReferenceZone<float>& zone);

struct SweepPlan {
  int lambdas = 5;         ///< grid of lambda in [0, 1], both ends
  int random_lambdas = 1;  ///< extra random lambda per configuration (seeded)
  int per_edge = 1;        ///< footprint points inside each edge of conv(R)
  int grid = 3;            ///< per axis of the braking box (SZ-2; corners included)
  int random_configs = 2;  ///< random (s, alpha) in the braking box
  int velocity_grid = 2;   ///< per axis - 1 of the velocity box (SZ-3, BM in long double)
  /// Membership tests x hull edges allowed (a big zone checks a subset of the footprint samples,
  /// from an input-dependent offset); unlimited by default.
  std::size_t budget = static_cast<std::size_t>(-1);
  std::uint32_t offset = 0;
};

/// SZ-2 over the float braking box and SZ-3 over the velocity box, on A(W; q) of the float zone:
/// T(lambda s, lambda alpha) p of every footprint sample (oracle::footprint_samples) stays in the
/// zone. The motion is SPEC §1 in long double, one transform per (lambda s, lambda alpha) for all
/// footprint points (rigid_motion; self-checked against oracle::motion). Aborts on a violation.
void judge_containment(const VehicleConfig& config, const VelocityBox& velocity,
                       const reference::ReferenceZone<float>& zone, const FastZone& a, const SweepPlan& plan);

/// SZ-1 (paper Fig. 8) on the reference's step 2: W_ref holds R, then the four corner motions
/// (s_min, a_min), (s_min, a_max), (s_max, a_min), (s_max, a_max), n (L + 1) points each; every
/// footprint sample's motion T(lambda s, lambda alpha) p stays in conv(R u block) (q = 0).
/// The same check as oracle::check_zone's sz1, on exact_hull. Aborts on a violation.
void judge_sz1(const VehicleConfig& config, std::span<const P2> w_ref, const BrakingBoxT<Real>& box, const SweepPlan& plan);

/// SZ-2 of a zone given by its points and q over a braking box (e.g. the margin-free reference
/// zone A(W_ref; q_A + q_B) over the reference box). Aborts with `requirement` on a violation.
void judge_box_sweep(const VehicleConfig& config, const FastZone& zone, const BrakingBoxT<Real>& box,
                     const SweepPlan& plan, const char* requirement);

/// NUM-2 for two zones of the same K, point k of one the rounding of point k of the other
/// (the float32 zone against the double reference): A(inner; r) lies in A(W; q) exactly when every
/// inner point is within q - r of conv(W) (support functions: h_inner + r <= h_W + q), and
/// |inner_k - W_k| bounds that distance from above since W_k is in conv(W). So each point costs
/// O(1) unless that bound fails, and only those take FastZone::excess (every stride-th of them
/// within `budget` membership tests x hull edges). Returns the worst excess found (> 0: outside,
/// with its point); falls back to containment_excess when r > q or the sizes differ.
Real paired_containment_excess(const FastZone& outer, std::span<const Vec2> w, std::span<const Vec2T<double>> inner,
                               Real inner_q, P2* worst, std::size_t budget = static_cast<std::size_t>(-1),
                               std::uint32_t offset = 0);

/// NUM-2 form: A(inner; inner_q) within `outer`, on the points of oracle::buffered_boundary(
/// hull(inner), inner_q, 16, 0.01, 9) as oracle::check_contains samples them (exact_hull). Returns the worst excess
/// (> 0: outside) and its point.
/// Within `budget` membership tests x hull edges (default: all), every stride-th sample from
/// `offset`.
Real containment_excess(const FastZone& outer, std::span<const P2> inner, Real inner_q, P2* worst,
                        std::size_t budget = static_cast<std::size_t>(-1), std::uint32_t offset = 0);

/// T(s, alpha) of SPEC §1 in long double as a matrix and a translation (own code: sinc by its
/// series below 1e-2, as oracle::motion; cos and sin of alpha directly).
struct RigidMotion {
  Real c = 1, s = 0, tx = 0, ty = 0;
  [[nodiscard]] P2 apply(P2 p) const { return {c * p.x - s * p.y + tx, s * p.x + c * p.y + ty}; }
};
RigidMotion rigid_motion(Real s, Real alpha);

/// rigid_motion against oracle::motion (a self-check; aborts on disagreement).
void cross_check_motion(std::span<const P2> footprint, Real s, Real alpha);

/// FastZone against oracle::hull_distance on its own hull, with oracle::ConvexZone's tolerance for
/// the points `w` and q (a self-check; aborts on disagreement).
void cross_check_zone(const FastZone& fast, std::span<const P2> w, Real q, std::span<const P2> queries);

}  // namespace sams::fuzz
