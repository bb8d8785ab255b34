// SPDX-License-Identifier: MIT
// Step 3*'s float filter: each ray's extent in float with a forward error bound that also covers
// the Wide (double) evaluation, so that a sector's d_j is certified equal to the Wide path's d_j
// or else computed by the Wide path. Every d_j is the Wide path's, bit for bit; the filter only
// saves the Wide arithmetic (software calls on an FPU without double, Cortex-M4F).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <type_traits>

#include "sams/detail/common.hpp"
#include "sams/detail/sampling_filter_walk_impl.hpp"
#include "sams/detail/sampling_walk_impl.hpp"
#include "sams/limits.hpp"
#include "sams/types.hpp"

namespace sams::detail {

/// Ray j's direction and pseudo-angle rounded to float: the prepared scanner's copy where it keeps
/// one (rays_f), else rounded here; the same three floats either way.
template <class S>
ScanRayT<float> float_ray(const PreparedScannerT<S>& scanner, std::int32_t j) {
  const auto at = static_cast<std::size_t>(j);
  if constexpr (kScanRaysInFloat<S>) {
    return scanner.rays_f[at];
  } else {
    const ScanRayT<WideOf<S>>& r = scanner.rays[at];
    return {static_cast<float>(r.ux), static_cast<float>(r.uy), static_cast<float>(r.pseudo)};
  }
}

/// Smallest integer d with d * unit >= extent, as d = ceil(extent * scale) where scale is
/// (1 + 2^-20) / unit, at most kMaxScanUnits: the extent is raised by 2^-20 relative because the Wide evaluation of a
/// grazing ray loses up to rho/q * 2^-52 < 2^-40 relative; the allowed excess is 0.2 % + 1 unit.
/// The ceiling is taken by truncation and one step up (no libm call on the hot path). A NaN
/// extent (none is known) is refused with the overflow, never clamped to 0: max_of keeps its first
/// argument when the comparison fails, so the extent comes first (the other order stores d = 0,
/// a sector with no zone).
template <class W>
Status store_sector(const W& extent, const W& scale, std::int32_t sector, std::int32_t* out,
                    Diagnostic* d) {
  const W units = max_of(extent, W(0)) * scale;
  if (!(units <= W(kMaxScanUnits))) {
    return reject(d, Status::scan_overflow, "scan", sector, nullptr, to_double(units), kMaxScanUnits);
  }
  std::int32_t whole = static_cast<std::int32_t>(units);
  if (W(whole) < units) {
    ++whole;
  }
  *out = whole;
  return Status::safe;
}

/// Which arithmetic step 3*'s sweep uses; every d_j is the same on all three (the filter
/// certifies or defers to Wide; the streamed vertices are the buffered ones). `wide`: every
/// extent in WideOf<S>, the vertices prepared once in the work buffer. `float_filter`: float
/// extents with a certified error bound, Wide only where the bound does not fix d_j.
/// `wide_streamed`: as `wide`, each vertex derived from the hull where it is read
/// (StreamedVerticesT), so no work buffer.
enum class ScanPath : std::uint8_t { wide, float_filter, wide_streamed };

/// A build that gives up the work buffer (SAMS_SCAN_STREAMED) streams. Otherwise the filter pays
/// where Wide (double) arithmetic is software and float is not (kWideInSoftware); elsewhere
/// double costs what float does and the filter's bounds are extra work. The filter reads the
/// buffer, so a streamed build without a double FPU does the Wide sweep in software
/// (target/README.md gives what that costs).
inline constexpr ScanPath kScanPath = SAMS_SCAN_STREAMED ? ScanPath::wide_streamed
                                      : kWideInSoftware  ? ScanPath::float_filter
                                                         : ScanPath::wide;

/// Whether step 3* on the platform's path reads the work buffer (ZoneBuffersT::sampling).
inline constexpr bool kScanNeedsWork = kScanPath != ScanPath::wide_streamed;

/// The analysis below is for float extents beside double ones.
template <class S>
inline constexpr bool kScanFilterFits = std::is_same_v<S, float> && std::is_same_v<WideOf<S>, double>;

/// Whether sampling_by<path, S> sweeps with the float filter: a constant of the build (the path
/// and the scalar are template arguments), settled by the compiler, with no branch at run time.
template <ScanPath path, class S>
inline constexpr bool kFilteredScan = path == ScanPath::float_filter && kScanFilterFits<S>;


/// The error analysis (standard model, u = 2^-24 for float; every Wide (double) operation and
/// conversion has relative error <= 2^-53):
/// * Inputs: the Wide path's values (vertex P = (x, y), |P| = r, normals n, support n.P + q, ray
///   direction u with |u| = 1 +- 2^-50) are converted to float once, each with relative error
///   <= u; q is a float already (exact). Cauchy-Schwarz bounds |x ux| + |y uy| <= r (1 + 2u).
/// * Each bound e below is >= (float error vs the exact value of the Wide path's formula on its
///   own inputs) + (Wide error vs the same value). The Wide path runs the same formula with
///   2^-53 in place of 2^-24 and no conversions, so its error is below 2^-28 of the float bound's
///   first-order terms; every coefficient below exceeds the float analysis's by >= 6 %, which
///   covers the Wide error, the second-order terms and the float rounding of the bound itself.
/// * Underflow adds at most 2^-126 absolute per operation (also with flush-to-zero): the
///   absolute terms kTinyLength and kTinyArea (2^-100) cover it, the filter runs only while
///   2^-30 <= q and farthest + q <= 2^30 (so u q >= 2^-54 dominates them and no square
///   overflows), and a NaN fails every certification comparison (written so that it does).
/// * FMA contraction (which the project turns off) would only remove roundings.
inline constexpr float kFilterU = 0x1p-24f;
inline constexpr float kTinyLength = 0x1p-100f;
inline constexpr float kTinyArea = 0x1p-100f;

/// A ray's extent in float, x, with |x - x_W| <= e when `ok`; otherwise the Wide path decides.
struct FloatExtent {
  float x = 0.0f;
  float e = 0.0f;
  bool ok = false;
};

/// The float copy of the walk's current feature (rebuilt when the walk moves on, about 2 ng
/// times per cycle).
struct FloatFeature {
  std::int32_t f = -1;
  float px = 0.0f;  ///< disk: P_i in the scanner frame, r = |P_i|
  float py = 0.0f;
  float r = 0.0f;
  float bnx = 0.0f;  ///< disk: normal of the edge before P_i (cone test)
  float bny = 0.0f;
  float nx = 0.0f;  ///< normal of edge i (disk: cone test; edge: the line)
  float ny = 0.0f;
  float support = 0.0f;  ///< edge: n_i . P_i + q
  float reach = 0.0f;    ///< edge: max(|P_i|, |P_i+1|) + q, as edge_extent's cap test
};

template <class W>
FloatFeature float_feature(std::span<const SamplingVertexT<W>> v, std::int32_t f, float q) {
  const auto ng = static_cast<std::int32_t>(v.size());
  const std::int32_t i = f >> 1;
  const SamplingVertexT<W>& p = v[static_cast<std::size_t>(i)];
  FloatFeature g;
  g.f = f;
  g.nx = static_cast<float>(p.nx);
  g.ny = static_cast<float>(p.ny);
  if ((f & 1) == 0) {
    const SamplingVertexT<W>& before = v[previous_vertex(i, ng)];
    g.px = static_cast<float>(p.x);
    g.py = static_cast<float>(p.y);
    g.r = static_cast<float>(p.norm);
    g.bnx = static_cast<float>(before.nx);
    g.bny = static_cast<float>(before.ny);
  } else {
    const SamplingVertexT<W>& next = v[next_vertex(i, ng)];
    g.support = static_cast<float>(p.support);
    // fl(fl32(max) + q): within (1 + 2.1u) of the Wide path's fl(max + q).
    g.reach = max_of(static_cast<float>(p.norm), static_cast<float>(next.norm)) + q;
  }
  return g;
}

/// disk_extent and checked_disk_extent's accepting branch, in float. Certified only when the
/// Wide path surely takes the same branches: disc >= 0 (the ray meets the disk) and the exit
/// point in the vertex's normal cone (both cross products >= 0).
inline FloatExtent float_disk_extent(const FloatFeature& g, float ux, float uy, float q) {
  using std::abs;
  using std::sqrt;
  constexpr float u = kFilterU;
  const float along = g.px * ux + g.py * uy;
  const float across = ux * g.py - uy * g.px;
  // along, across: 3 roundings of each product (two conversions, one multiplication) and one of
  // the sum, 4.01 u r in all.
  const float e1 = 5.0f * u * g.r + kTinyLength;
  const float qq = q * q;
  const float aa = across * across;
  const float disc = qq - aa;
  // |aa - across^2| <= e1 (2 |across| + e1) + u aa; q q and the difference one rounding each.
  const float e_disc = 1.25f * (u * (qq + aa + abs(disc)) + e1 * (2.0f * abs(across) + e1)) + kTinyArea;
  // disc >= 4 e_disc: the Wide disc is >= 3 e_disc > 0 (no support-bound branch) and the exact
  // one too, so |sqrt(disc_f) - sqrt(disc_W)| <= e_disc / sqrt(disc_f) (times 1 + u), plus the
  // two square roots' roundings.
  if (!(disc >= 4.0f * e_disc)) {
    return {};
  }
  const float s = sqrt(disc);
  const float e_s = 1.25f * e_disc / s + 2.0f * u * s;
  const float t = along + s;
  const float e_t = 1.25f * (e1 + e_s + u * abs(t));
  // Exit point minus P: |d_f - d_W| <= e_t + u (2 |t| + r + |d|) per coordinate.
  const float dx = t * ux - g.px;
  const float dy = t * uy - g.py;
  const float dd = abs(dx) + abs(dy);
  const float e_d = 1.25f * (e_t + u * (2.25f * abs(t) + 1.25f * g.r + 1.25f * dd));
  // A unit normal has |nx| + |ny| <= sqrt 2: |c_f - c_W| <= 1.415 e_d + 4.25 u (|dx| + |dy|).
  const float e_c = 1.5f * e_d + 5.0f * u * dd + kTinyLength;
  const float c1 = g.bnx * dy - g.bny * dx;
  const float c2 = dx * g.ny - dy * g.nx;
  // NOLINTNEXTLINE(readability-simplify-boolean-expr): c1 < e_c || c2 < e_c would certify a NaN
  if (!(c1 >= e_c && c2 >= e_c)) {
    return {};
  }
  return {t, e_t, true};
}

/// edge_extent's main branch, in float: certified only when the Wide path surely has facing > 0
/// and t <= max(|P_i|, |P_i+1|) + q (no cap by the support bound).
inline FloatExtent float_edge_extent(const FloatFeature& g, float ux, float uy) {
  using std::abs;
  constexpr float u = kFilterU;
  const float facing = g.nx * ux + g.ny * uy;
  // 4.01 u (|nx ux| + |ny uy|) <= 4.01 u |n| |u|.
  const float e_fac = 5.0f * u;
  if (!(facing >= 8.0f * e_fac)) {
    return {};
  }
  const float t = g.support / facing;
  // eps = e_fac / facing <= 1/8: t_W / t_f lies within 1 +- (1.15 eps + 2.3 u).
  const float eps = e_fac / facing;
  const float e_t = abs(t) * (1.25f * eps + 4.0f * u);
  // fl(t + e_t) <= fl(reach_f (1 - 8u)) gives t_W <= t + e_t < reach_W (reach_f <= reach_W (1 + 2.1u)).
  if (!(t + e_t <= g.reach * (1.0f - 8.0f * u))) {
    return {};
  }
  return {t, e_t, true};
}

/// The float extent of feature g along the ray.
inline FloatExtent float_feature_extent(const FloatFeature& g, float ux, float uy, float q) {
  return (g.f & 1) == 0 ? float_disk_extent(g, ux, uy, q) : float_edge_extent(g, ux, uy);
}

/// d = ceil(fl_W(x_W scale_W)) for every x_W with |x_W - x| <= e, when one integer d fits them
/// all: then d is what store_sector gives the Wide extent. scale_f = fl32(scale_W).
/// units = fl(x scale_f) lies within 2.1 u units + e scale_f (1 + 1.1 u) of fl_W(x_W scale_W);
/// err (evaluated with its own roundings, >= e scale_f (1 + 5u) + 7.9 u units) and the roundings
/// of units +- err keep [lo, hi] around every such value, and lo > d - 1, hi <= d puts each in
/// (d - 1, d]. x - e > 0 makes the Wide max_of(extent, 0) the extent; hi <= kMaxScanUnits
/// excludes the overflow (the Wide path reports it, with its figure).
inline bool certify_units(float x, float e, float scale_f, std::int32_t* whole) {
  constexpr float u = kFilterU;
  if (!(x - e > 0.0f)) {
    return false;
  }
  const float units = x * scale_f;
  const float err = e * scale_f * (1.0f + 8.0f * u) + 8.0f * u * units;
  const float hi = units + err;
  const float lo = units - err;
  if (!(hi <= static_cast<float>(kMaxScanUnits))) {
    return false;
  }
  auto d = static_cast<std::int32_t>(hi);
  if (static_cast<float>(d) < hi) {
    ++d;
  }
  if (!(lo > static_cast<float>(d - 1))) {
    return false;
  }
  *whole = d;
  return true;
}

/// The filter's own range condition (see the analysis above), once per cycle in Wide.
template <class W>
bool scan_filter_applies(const W& q, const W& farthest) {
  return q >= W(0x1p-30) && farthest + q <= W(0x1p30);
}

/// One boundary ray as the filtered sweep carries it from one sector to the next: the feature
/// the walk was on, its float extent, and the Wide extent once computed.
template <class W>
struct FilteredRay {
  std::int32_t f = 0;
  bool stuck = false;  ///< the walk ran out of steps: the Wide path's farthest + q
  FloatExtent approx{};
  bool has_wide = false;
  W wide{};
};

/// The Wide extent of ray r exactly as sweep_sector_rays computes it.
template <class W>
const W& wide_extent_of(std::span<const SamplingVertexT<W>> v, const ScanRayT<W>& r, const W& q,
                        const W& farthest, FilteredRay<W>* ray) {
  if (!ray->has_wide) {
    FeatureWalk<W> at;
    at.f = ray->f;
    ray->wide = ray->stuck ? farthest + q : feature_extent(v, at, r, q);
    ray->has_wide = true;
  }
  return ray->wide;
}

/// Evaluates ray r at the walk's current place in float (refreshing the feature cache).
template <class W>
void filtered_ray(std::span<const SamplingVertexT<W>> v, const FeatureWalk<W>& walk, const ScanRayT<float>& r,
                  float q, FloatFeature* cache, FilteredRay<W>* ray, ScanFilterProbe* probe) {
  ray->f = walk.f;
  ray->stuck = walk.steps_left == 0;
  ray->has_wide = false;
  ray->approx = FloatExtent{};
  if (ray->stuck) {
    return;
  }
  if (cache->f != walk.f) {
    *cache = float_feature(v, walk.f, q);
  }
  ray->approx = float_feature_extent(*cache, r.ux, r.uy, q);
  if (probe != nullptr) {
    ++probe->rays;
    probe->rays_certified += ray->approx.ok ? 1 : 0;
  }
}

/// The probe's check of a certified extent against the Wide one.
template <class W>
void probe_extent(std::span<const SamplingVertexT<W>> v, const ScanRayT<W>& r, const W& q, const W& farthest,
                  FilteredRay<W>* ray, ScanFilterProbe* probe) {
  using std::abs;
  if (!ray->approx.ok) {
    return;
  }
  const double gap = abs(to_double(wide_extent_of(v, r, q, farthest, ray)) - static_cast<double>(ray->approx.x));
  const auto e = static_cast<double>(ray->approx.e);
  if (!(gap <= e)) {
    ++probe->bound_violations;
  }
  const double ratio = e > 0.0 ? gap / e : (gap > 0.0 ? 1e300 : 0.0);
  probe->worst_ratio = max_of(probe->worst_ratio, ratio);
}

/// sweep_sector_rays with the float filter: the same walk (filtered), each ray's extent in float,
/// a sector stored from the float extents when certify_units certifies its d_j, else from the
/// Wide extents of its two rays, as sweep_sector_rays stores it.
template <class S>
Status sweep_sector_rays_filtered(const PreparedScannerT<S>& scanner,
                                  std::span<const SamplingVertexT<WideOf<S>>> v, const S& q_in,
                                  const WideOf<S>& farthest, const WideOf<S>& scale, const WideOf<S>& offset,
                                  FilteredWalk<WideOf<S>>* w, std::span<std::int32_t> out, Diagnostic* d,
                                  ScanFilterProbe* probe) {
  using W = WideOf<S>;
  const auto& rays = scanner.rays;
  const W q = static_cast<W>(q_in);
  const float qf = q_in;
  const auto scale_f = static_cast<float>(scale);
  const auto offset_f = static_cast<float>(offset);
  FloatFeature cache;
  // The two boundary rays of sector j, in turn: ends[j & 1] is ray j (no copy per sector).
  std::array<FilteredRay<W>, 2> ends{};
  const ScanRayT<float> first = float_ray(scanner, 0);
  advance_filtered_walk_to(v, rays[0], first.pseudo + offset_f, offset, offset_f, q, qf, w, probe);
  filtered_ray(v, w->walk, first, qf, &cache, &ends[0], probe);
  if (probe != nullptr) {
    probe_extent(v, rays[0], q, farthest, &ends[0], probe);
  }
  for (std::int32_t j = 0; j < scanner.config.sectors; ++j) {
    const ScanRayT<W>& r0 = rays[static_cast<std::size_t>(j)];
    const ScanRayT<W>& r1 = rays[static_cast<std::size_t>(j) + 1];
    FilteredRay<W>& previous = ends[j & 1];
    FilteredRay<W>& after = ends[(j + 1) & 1];
    // Most rays stay on the walk's feature: that case, settled in float, needs no call.
    const ScanRayT<float> r1_f = float_ray(scanner, j + 1);
    const float at_f = r1_f.pseudo + offset_f;
    if (probe != nullptr || !(w->next_ok && settled_order(w->next_start, at_f, w->next_err, offset_f) < 0)) {
      advance_filtered_walk_to(v, r1, at_f, offset, offset_f, q, qf, w, probe);
    }
    filtered_ray(v, w->walk, r1_f, qf, &cache, &after, probe);
    if (probe != nullptr) {
      probe_extent(v, r1, q, farthest, &after, probe);
    }
    std::int32_t& d_j = out[static_cast<std::size_t>(j)];
    bool stored = false;
    if (previous.approx.ok && after.approx.ok) {
      // best = max(x0, x1) and e = max(e0, e1) keep [best - e, best + e] around max(x0_W, x1_W).
      stored = certify_units(max_of(previous.approx.x, after.approx.x), max_of(previous.approx.e, after.approx.e),
                             scale_f, &d_j);
    }
    if (!stored) {
      const W& best = wide_extent_of(v, r0, q, farthest, &previous);
      const W& last = wide_extent_of(v, r1, q, farthest, &after);
      if (const Status st = store_sector(max_of(best, last), scale, j, &d_j, d); st != Status::safe) {
        return st;
      }
    }
    if (probe != nullptr) {
      ++probe->sectors;
      probe->fallbacks += stored ? 0 : 1;
    }
  }
  return Status::safe;
}

/// Step 3*'s sweep on the filtered path, from the normals on (the feature starts in float, Wide
/// only where needed): the walk, the offset of the ray pseudo-angles (as sampling computes it,
/// from the Wide start of the first feature) and the sweep. Writes the offset for the peaks.
template <class S>
Status sweep_filtered(const PreparedScannerT<S>& scanner, std::span<SamplingVertexT<WideOf<S>>> v, const S& q_in,
                      const WideOf<S>& farthest, const WideOf<S>& scale, WideOf<S>* offset,
                      std::span<std::int32_t> out, Diagnostic* d, ScanFilterProbe* probe) {
  using W = WideOf<S>;
  using std::floor;
  const std::span<const SamplingVertexT<W>> cv(v.data(), v.size());
  const W q = static_cast<W>(q_in);
  FilteredWalk<W> w = begin_filtered_walk(v, q_in, probe);
  *offset = W(-4) * floor((scanner.rays[0].pseudo - start_of_feature(cv, w.walk.first, q)) / W(4));
  return sweep_sector_rays_filtered(scanner, cv, q_in, farthest, scale, *offset, &w, out, d, probe);
}

}  // namespace sams::detail
