// SPDX-License-Identifier: MIT
// Step 3*: the laser-scan form of the zone, paper §5.5, as a sweep over the sector rays.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <utility>

#include "sams/detail/common.hpp"
#include "sams/detail/sampling_filter_impl.hpp"
#include "sams/detail/sampling_filter_peaks_impl.hpp"
#include "sams/detail/sampling_stream_impl.hpp"
#include "sams/detail/sampling_walk_impl.hpp"
#include "sams/types.hpp"

namespace sams::detail {

/// Fills the sector boundary rays once per configuration: direction of phi_j = phi_0 + j Delta
/// and its pseudo-angle, unwrapped so that it grows with j (the field of view may be the whole
/// circle, whose two ends are the same direction).
template <class S>
void prepare_scan_rays(PreparedScannerT<S>* scanner) {
  using W = WideOf<S>;
  using std::cos;
  using std::floor;
  using std::sin;
  const ScannerConfigT<S>& c = scanner->config;
  const W phi0 = static_cast<W>(c.fov_min);
  const W phi1 = static_cast<W>(c.fov_max);
  const W delta = (phi1 - phi0) / W(c.sectors);
  const W four_over_pi_half = W(2) / static_cast<W>(ScalarTraits<S>::pi());  // 2 / pi
  for (std::int32_t j = 0; j <= c.sectors; ++j) {
    const W phi = j == c.sectors ? phi1 : phi0 + W(j) * delta;
    ScanRayT<W>& ray = scanner->rays[static_cast<std::size_t>(j)];
    ray.ux = cos(phi);
    ray.uy = sin(phi);
    const W raw = pseudo_angle(ray.ux, ray.uy);
    // 2 phi / pi follows the pseudo-angle to within 0.3, so this picks the right turn count.
    const W turns = floor((phi * four_over_pi_half - raw) / W(4) + W(1) / W(2));
    ray.pseudo = raw + W(4) * turns;
    if (j > 0) {
      ray.pseudo = max_of(ray.pseudo, scanner->rays[static_cast<std::size_t>(j - 1)].pseudo);
    }
  }
  if constexpr (kScanRaysInFloat<S>) {
    for (std::size_t j = 0; j <= static_cast<std::size_t>(c.sectors); ++j) {
      const ScanRayT<W>& r = scanner->rays[j];
      scanner->rays_f[j] = {static_cast<float>(r.ux), static_cast<float>(r.uy), static_cast<float>(r.pseudo)};
    }
  }
  const S theta = c.theta;
  scanner->cos_theta = cos(static_cast<W>(theta));
  scanner->sin_theta = sin(static_cast<W>(theta));
}

/// Every sector gets the same covering bound (the coarse path and the one-disk zone).
template <class W>
Status store_every_sector(const W& bound, const W& scale, std::int32_t sectors, std::span<std::int32_t> out,
                          Diagnostic* d) {
  for (std::int32_t j = 0; j < sectors; ++j) {
    if (const Status st = store_sector(bound, scale, j, &out[static_cast<std::size_t>(j)], d);
        st != Status::safe) {
      return st;
    }
  }
  return accept(d);
}

/// Rejects what step 3* cannot take (IN-1), before any arithmetic: out shorter than N sectors, an
/// empty hull, work shorter than the hull (where the path reads a work buffer), a non-finite or
/// negative q, a non-finite hull point.
template <bool needs_work, class S>
Status check_sampling_inputs(std::int32_t sectors, std::span<const Vec2T<S>> hull, const S& q_in,
                             [[maybe_unused]] std::size_t work_size, std::size_t out_size, Diagnostic* d) {
  const auto ng = static_cast<std::int32_t>(hull.size());
  if (static_cast<std::int32_t>(out_size) < sectors) {
    return reject(d, Status::capacity_exceeded, "scan", -1, nullptr, static_cast<double>(out_size), sectors);
  }
  if (ng == 0) {
    return reject(d, Status::shape_empty, "hull", -1, nullptr, 0.0, 1.0);
  }
  if constexpr (needs_work) {
    if (static_cast<std::int32_t>(work_size) < ng) {
      return reject(d, Status::capacity_exceeded, "sampling_work", -1, nullptr, static_cast<double>(work_size),
                    ng);
    }
  }
  // A direct caller's q and hull are inputs like any other (IN-1). A NaN would slip past the
  // comparisons below (max_of keeps its first argument when they fail), and a negative q has
  // no zone: the coarse path would store negative counts.
  if (!is_finite(q_in)) {
    return reject(d, Status::value_not_finite, "q", -1, nullptr, to_double(q_in), 0.0);
  }
  if (q_in < S(0)) {
    return reject(d, Status::buffer_radius_negative, "q", -1, nullptr, to_double(q_in), 0.0);
  }
  for (std::int32_t i = 0; i < ng; ++i) {
    const Vec2T<S>& p = hull[static_cast<std::size_t>(i)];
    if (!is_finite(p.x) || !is_finite(p.y)) {
      const bool x_bad = !is_finite(p.x);
      return reject(d, Status::value_not_finite, "hull", i, x_bad ? "x" : "y", to_double(x_bad ? p.x : p.y), 0.0);
    }
  }
  return Status::safe;
}

/// The zone's largest coordinate M (at a hull vertex) in scan units is at most kMaxScanUnits:
/// float32 rounds W at ~2^-24 of M, so d_j can stay within 1 unit of the exact zone (NUM-1) only
/// while M / unit <= kMaxScanUnits, however small the extents themselves are.
template <class S>
Status check_scan_coordinates(std::span<const Vec2T<S>> hull, const S& unit, Diagnostic* d) {
  using W = WideOf<S>;
  using std::abs;
  S largest(0);
  for (const Vec2T<S>& p : hull) {
    largest = max_of(largest, max_of(abs(p.x), abs(p.y)));
  }
  const W units = static_cast<W>(largest) / static_cast<W>(unit);
  if (units > W(kMaxScanUnits)) {
    return reject(d, Status::scan_overflow, "scan", -1, "coordinates", to_double(units), kMaxScanUnits);
  }
  return Status::safe;
}

/// d_j for every sector from its two boundary rays: the larger of their extents (the walk's
/// features at the rays; `offset` shifts ray pseudo-angles into the walk's first turn).
template <class S, class V>
Status sweep_sector_rays(const PreparedScannerT<S>& scanner, V v, const WideOf<S>& q, const WideOf<S>& farthest,
                         const WideOf<S>& scale, const WideOf<S>& offset, FeatureWalk<WideOf<S>>* walk,
                         std::span<std::int32_t> out, Diagnostic* d) {
  using W = WideOf<S>;
  const auto& rays = scanner.rays;
  advance_feature_to(v, rays[0].pseudo + offset, walk);
  W previous = feature_extent(v, *walk, rays[0], q);
  for (std::int32_t j = 0; j < scanner.config.sectors; ++j) {
    const ScanRayT<W>& r1 = rays[static_cast<std::size_t>(j) + 1];
    W best = previous;
    advance_feature_to(v, r1.pseudo + offset, walk);
    W after = feature_extent(v, *walk, r1, q);
    if (walk->steps_left == 0) {
      // The walk went round more often than a convex zone allows (rounding at degenerate
      // features): fall back to the bound that needs no order, the farthest vertex plus q.
      after = farthest + q;
    }
    best = max_of(best, after);
    if (const Status st = store_sector(best, scale, j, &out[static_cast<std::size_t>(j)], d);
        st != Status::safe) {
      return st;
    }
    previous = after;
  }
  return Status::safe;
}

/// The sector [rays[lo], rays[lo + 1]] that holds pseudo-angle `at` (shifted by `offset`), by
/// binary search; `at` must lie within the rays.
template <class S>
std::int32_t sector_holding(const PreparedScannerT<S>& scanner, const WideOf<S>& offset, const WideOf<S>& at) {
  std::int32_t lo = 0;
  std::int32_t hi = scanner.config.sectors;
  while (hi - lo > 1) {
    const std::int32_t mid = lo + (hi - lo) / 2;
    if (scanner.rays[static_cast<std::size_t>(mid)].pseudo + offset <= at) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return lo;
}

/// Raises each d_j to the far point |P_i| + q of every vertex whose direction lies in sector j.
/// Inside a sector the distance peaks only there (along an offset edge it has no interior
/// maximum). That point belongs to the zone, so it may count in its sector whatever feature the
/// walk met there: each vertex is placed by its own direction, independent of the walk's order.
template <class S, class V>
Status raise_sectors_to_vertex_peaks(const PreparedScannerT<S>& scanner, V v, const WideOf<S>& q,
                                     const WideOf<S>& scale, const WideOf<S>& offset, std::span<std::int32_t> out,
                                     Diagnostic* d) {
  using W = WideOf<S>;
  using std::ceil;
  const W first_ray = scanner.rays[0].pseudo + offset;
  const W last_ray = scanner.rays[static_cast<std::size_t>(scanner.config.sectors)].pseudo + offset;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const PlacedVertex<W> p = placed_vertex(v, i);
    if (!(p.norm > W(0))) {
      continue;  // the vertex at the scanner: |P| + q = q, within every sector's extent
    }
    // The peak's repeats (pseudo-angles have period 4) inside the field of view, whose span is at
    // most 4: at most two passes, and each step adds 4, so the loop ends whatever the rounding.
    const W peak = vertex_peak(p);
    // NOLINTNEXTLINE(cert-flp30-c,clang-analyzer-security.FloatLoopCounter): bounded as said above
    for (W at = peak + W(4) * ceil((first_ray - peak) / W(4)); at <= last_ray; at += W(4)) {
      const std::int32_t lo = sector_holding(scanner, offset, at);
      std::int32_t units = 0;
      if (const Status st = store_sector(p.norm + q, scale, lo, &units, d); st != Status::safe) {
        return st;
      }
      std::int32_t& d_lo = out[static_cast<std::size_t>(lo)];
      if (units > d_lo) {
        d_lo = units;
      }
    }
  }
  return Status::safe;
}

/// After the sweep (either path): the vertex peaks, then success.
template <class S, class V>
Status finish_sampling(const PreparedScannerT<S>& scanner, V v, const WideOf<S>& q, const WideOf<S>& scale,
                       const WideOf<S>& offset, std::span<std::int32_t> out, Diagnostic* d) {
  if (const Status st = raise_sectors_to_vertex_peaks(scanner, v, q, scale, offset, out, d); st != Status::safe) {
    return st;
  }
  return accept(d);
}

/// The two cases that need no sweep, `done` when one applies. The sweep's rounding bound (a
/// grazing ray loses up to farthest / q * 2^-52 relative, below the 2^-20 raise) needs q >= 2^-12
/// (farthest + q), which every q of compute_zone meets (q >= q_num = 0.1 % of the zone's largest
/// coordinate M, and farthest <= 2 sqrt(2) M since the scanner lies in conv(W)). A direct call
/// with a smaller q (or q = 0) gets the bound of the farthest vertex in every sector: covering,
/// not tight. A one-vertex zone is one disk around the scanner (which lies in conv(W), here one
/// point): |P| + q bounds every sector, and is its exact extent up to the rounding of |P|.
template <class V, class W>
std::pair<bool, Status> store_without_sweep(V v, const W& q, const W& farthest, const W& scale,
                                            std::int32_t sectors, std::span<std::int32_t> out, Diagnostic* d) {
  if (!(q >= (farthest + q) / W(4096))) {
    return {true, store_every_sector(farthest + q, scale, sectors, out, d)};
  }
  if (v.size() == 1) {
    return {true, store_every_sector(placed_vertex(v, 0).norm + q, scale, sectors, out, d)};
  }
  return {false, Status::safe};
}

/// The Wide sweep once the vertices have their normals and feature starts: the walk, the shift of
/// the ray pseudo-angles by whole turns so that ray 0 falls in [start, start + 4), the sector
/// rays, then the vertex peaks.
template <class S, class V>
Status sweep_and_finish(const PreparedScannerT<S>& scanner, V v, const WideOf<S>& q, const WideOf<S>& farthest,
                        const WideOf<S>& scale, std::span<std::int32_t> out, Diagnostic* d) {
  using W = WideOf<S>;
  using std::floor;
  FeatureWalk<W> walk = begin_feature_walk<W>(v);
  const W offset = W(-4) * floor((scanner.rays[0].pseudo - feature_start<W>(v, walk.first)) / W(4));
  if (const Status st = sweep_sector_rays(scanner, v, q, farthest, scale, offset, &walk, out, d); st != Status::safe) {
    return st;
  }
  return finish_sampling(scanner, v, q, scale, offset, out, d);
}

/// Step 3*. `hull` is conv(W) in C0, counter-clockwise (convex_hull's output); q the buffer radius.
/// For each sector, the largest distance of A(hull; q) inside the sector is attained on a sector
/// boundary ray or at the far point |P_i| + q of a vertex arc whose direction lies in the sector,
/// because along an offset edge the distance has no interior maximum. The sweep walks the zone's
/// boundary features (arc, edge, arc, ...) in angular order together with the rays: O(N + hull).
/// The scanner lies in conv(R), inside conv(W), so it is at depth >= q inside the zone and every
/// ray leaves the zone exactly once. `path` picks the sweep's arithmetic and whether it keeps its
/// vertices in `work` (the same d_j every way; `work` is not read on ScanPath::wide_streamed);
/// `probe`, for the harness only, records what the float filter did (nullptr: nothing). Kept out
/// of line: inlined into compute_zone (its one caller there) it crowds the inlining of the
/// sweep's own helpers, which costs more than the call (callgrind, `sams bench --n 8`).
template <ScanPath path, class S>
[[gnu::noinline]] Status sampling_by(const PreparedScannerT<S>& scanner, std::span<const Vec2T<S>> hull,
                   const S& q_in, std::span<SamplingVertexT<WideOf<S>>> work, std::span<std::int32_t> out,
                   Diagnostic* d, [[maybe_unused]] ScanFilterProbe* probe) {
  using W = WideOf<S>;
  const ScannerConfigT<S>& c = scanner.config;
  constexpr bool streamed = path == ScanPath::wide_streamed;
  if (const Status st = check_sampling_inputs<!streamed>(c.sectors, hull, q_in, work.size(), out.size(), d);
      st != Status::safe) {
    return st;
  }
  if (const Status st = check_scan_coordinates(hull, c.unit, d); st != Status::safe) {
    return st;
  }
  const W q = static_cast<W>(q_in);
  const W scale = (W(1) + W(1) / W(1048576)) / static_cast<W>(c.unit);
  if constexpr (streamed) {
    StreamedVertexState<S> cache(scanner, hull, q);
    const StreamedVerticesT<S> v(&cache);
    W farthest(0);
    for (std::size_t i = 0; i < v.size(); ++i) {
      farthest = max_of(farthest, v.placed(i).norm);
    }
    if (const auto [done, st] = store_without_sweep(v, q, farthest, scale, c.sectors, out, d); done) {
      return st;
    }
    return sweep_and_finish(scanner, v, q, farthest, scale, out, d);
  } else {
    const std::span<SamplingVertexT<W>> v = work.first(hull.size());
    const std::span<const SamplingVertexT<W>> cv(v.data(), v.size());
    const W farthest = place_in_scanner_frame(scanner, hull, v);
    if (const auto [done, st] = store_without_sweep(cv, q, farthest, scale, c.sectors, out, d); done) {
      return st;
    }
    compute_edge_normals(scanner, hull, v, q);
    inherit_normals_of_zero_length_edges(v, q);
    if constexpr (kFilteredScan<path, S>) {
      if (scan_filter_applies(q, farthest)) {
        W offset{};
        if (const Status st = sweep_filtered(scanner, v, q_in, farthest, scale, &offset, out, d, probe);
            st != Status::safe) {
          return st;
        }
        return raise_sectors_filtered(scanner, cv, q_in, scale, offset, out, d, probe);
      }
    }
    compute_feature_starts(v, q);
    return sweep_and_finish(scanner, cv, q, farthest, scale, out, d);
  }
}

/// Step 3* on the platform's path (kScanPath): every d_j is the same on either path.
template <class S>
Status sampling(const PreparedScannerT<S>& scanner, std::span<const Vec2T<S>> hull, const S& q_in,
                std::span<SamplingVertexT<WideOf<S>>> work, std::span<std::int32_t> out,
                Diagnostic* d) {
  return sampling_by<kScanPath>(scanner, hull, q_in, work, out, d, nullptr);
}

}  // namespace sams::detail
