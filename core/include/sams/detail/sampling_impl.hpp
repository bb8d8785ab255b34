// SPDX-License-Identifier: MIT
// Step 3*: the laser-scan form of the zone, paper §5.5, as a sweep over the sector rays.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <span>

#include "sams/detail/common.hpp"
#include "sams/types.hpp"

namespace sams {

/// One hull vertex in the scanner frame with what the sweep needs of it.
template <class W>
struct SamplingVertexT {
  W x{};
  W y{};
  W cx{};          ///< the vertex in C0, from which the edge vectors are taken
  W cy{};
  W nx{};          ///< outward unit normal of the edge from this vertex to the next
  W ny{};
  W norm{};        ///< distance from the scanner
  W peak{};        ///< pseudo-angle of the vertex direction (where its arc is farthest)
  W arc_start{};   ///< pseudo-angle of P_i + q n_{i-1}, where the arc around P_i begins
  W edge_start{};  ///< pseudo-angle of P_i + q n_i, where the offset edge begins
  W support{};     ///< n_i . P_i + q: the offset edge line is n_i . x = support
};

}  // namespace sams

namespace sams::detail {

/// Monotone stand-in for the angle of (x, y) in [0, 4) ("diamond angle"): 0 at +x, 1 at +y,
/// 2 at -x, 3 at -y. Comparing these needs one division instead of an atan2.
template <class W>
W pseudo_angle(const W& x, const W& y) {
  const W zero(0);
  if (x == zero && y == zero) {
    return zero;
  }
  if (y >= zero) {
    return x >= zero ? y / (x + y) : W(1) - x / (y - x);
  }
  return x < zero ? W(2) - y / (-x - y) : W(3) + x / (x - y);
}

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
  const S theta = c.theta;
  scanner->cos_theta = cos(static_cast<W>(theta));
  scanner->sin_theta = sin(static_cast<W>(theta));
}


template <class W>
W support_bound(std::span<const SamplingVertexT<W>> v, const W& ux, const W& uy, const W& q) {
  W best = v[0].x * ux + v[0].y * uy;
  for (const SamplingVertexT<W>& p : v) {
    best = max_of(best, p.x * ux + p.y * uy);
  }
  return best + q;
}

/// Far intersection of the ray t u, t >= 0, with the disk of radius q around p; a disk inside the
/// zone, so this never exceeds the zone's extent. Falls back to the support bound when the ray
/// misses (rounding at a feature change).
template <class W>
W disk_extent(std::span<const SamplingVertexT<W>> v, const SamplingVertexT<W>& p, const W& ux,
              const W& uy, const W& q) {
  using std::sqrt;
  const W along = p.x * ux + p.y * uy;
  const W across = ux * p.y - uy * p.x;
  const W disc = q * q - across * across;
  if (disc < W(0)) {
    return support_bound(v, ux, uy, q);
  }
  return along + sqrt(disc);
}

/// The disk extent t of vertex p, kept only when its exit point leaves p within p's normal cone
/// [n_before, n_p], i.e. on the zone's boundary. Otherwise the walk met a disk the ray does not
/// leave through (a test-harness finding: at a vertex whose turn was below the resolution of a
/// short edge's normal, the feature order came out wrong and d_j = 0 where the zone reaches 1.74 m),
/// and t is only a point inside the zone: the bound is then the smallest of the support bound
/// and the two adjacent offset edge lines that face the ray, each a line supporting the zone.
template <class W>
W checked_disk_extent(std::span<const SamplingVertexT<W>> v, const SamplingVertexT<W>& before,
                      const SamplingVertexT<W>& p, const W& ux, const W& uy, const W& q, const W& t) {
  const W dx = t * ux - p.x;
  const W dy = t * uy - p.y;
  if (before.nx * dy - before.ny * dx >= W(0) && dx * p.ny - dy * p.nx >= W(0)) {
    return t;
  }
  W bound = support_bound(v, ux, uy, q);
  const auto line = [&](const SamplingVertexT<W>& e) {
    const W facing = e.nx * ux + e.ny * uy;
    if (facing > W(0)) {
      bound = min_of(bound, e.support / facing);
    }
  };
  line(before);
  line(p);
  return bound;
}

/// Intersection of the ray with the offset edge line n.x = n.p + q. That line supports the zone,
/// so the value is never below the extent, whatever feature the ray really leaves through. A hit
/// on the offset edge itself is at most max(|P_i|, |P_i+1|) + q from the scanner; a farther one
/// means the ray really leaves through an arc: the walk's feature order is unreliable at edges
/// far shorter than q (a fuzz finding: a cluster of points 1e-20 m apart gave 217 units where the
/// zone's extent was 1), so the value is capped by the support bound, also an upper bound and
/// there the tight one.
template <class W>
W edge_extent(std::span<const SamplingVertexT<W>> v, const SamplingVertexT<W>& p,
              const SamplingVertexT<W>& next, const W& ux, const W& uy, const W& q) {
  // p.support = n . P + q, precomputed per vertex.
  const W facing = p.nx * ux + p.ny * uy;
  if (!(facing > W(0))) {
    return support_bound(v, ux, uy, q);
  }
  const W t = p.support / facing;
  if (t > max_of(p.norm, next.norm) + q) {
    return min_of(t, support_bound(v, ux, uy, q));
  }
  return t;
}

/// Smallest integer d with d * unit >= extent, as d = ceil(extent * scale) where scale is
/// (1 + 2^-20) / unit, at most kMaxScanUnits: the extent is raised by 2^-20 relative because the Wide evaluation of a
/// grazing ray loses up to rho/q * 2^-52 < 2^-40 relative; the allowed excess is 0.2 % + 1 unit.
/// The ceiling is taken by truncation and one step up (no libm call on the hot path). A NaN
/// extent (none is known) is refused with the overflow, never clamped to 0: max_of keeps its first
/// argument when the comparison fails (a test finding: the clamp's operands the other way round
/// stored d = 0).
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

/// Step 3*. `hull` is conv(W) in C0, counter-clockwise (convex_hull's output); q the buffer radius.
/// For each sector, the largest distance of A(hull; q) inside the sector is attained on a sector
/// boundary ray or at the far point |P_i| + q of a vertex arc whose direction lies in the sector,
/// because along an offset edge the distance has no interior maximum. The sweep walks the zone's
/// boundary features (arc, edge, arc, ...) in angular order together with the rays: O(N + hull).
/// The scanner lies in conv(R), inside conv(W), so it is at depth >= q inside the zone and every
/// ray leaves the zone exactly once.
template <class S>
Status sampling(const PreparedScannerT<S>& scanner, std::span<const Vec2T<S>> hull, const S& q_in,
                std::span<SamplingVertexT<WideOf<S>>> work, std::span<std::int32_t> out,
                Diagnostic* d) {
  using W = WideOf<S>;
  using std::floor;
  using std::sqrt;
  const ScannerConfigT<S>& c = scanner.config;
  const std::int32_t sectors = c.sectors;
  const auto ng = static_cast<std::int32_t>(hull.size());
  if (static_cast<std::int32_t>(out.size()) < sectors) {
    return reject(d, Status::capacity_exceeded, "scan", -1, nullptr, static_cast<double>(out.size()),
                  sectors);
  }
  if (ng == 0) {
    return reject(d, Status::shape_empty, "hull", -1, nullptr, 0.0, 1.0);
  }
  if (static_cast<std::int32_t>(work.size()) < ng) {
    return reject(d, Status::capacity_exceeded, "sampling_work", -1, nullptr,
                  static_cast<double>(work.size()), ng);
  }
  // A direct caller's q and hull are inputs like any other (IN-1). A NaN would slip past the
  // comparisons below (max_of keeps its first argument when they fail), and a negative q has
  // no zone: the coarse path would store negative counts (a finding of the mutation review).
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
  // The zone's coordinates must be resolvable in scan units: float32 rounds W at ~2^-24 of its
  // largest coordinate M (the max over conv(W) is at a hull vertex), so d_j can stay within 1
  // unit of the exact zone (NUM-1) only while M / unit <= kMaxScanUnits (a property finding: a
  // point at 20 m scanned in micrometres was 2 units off).
  {
    using std::abs;
    S largest(0);
    for (const Vec2T<S>& p : hull) {
      largest = max_of(largest, max_of(abs(p.x), abs(p.y)));
    }
    const W units = static_cast<W>(largest) / static_cast<W>(c.unit);
    if (units > W(kMaxScanUnits)) {
      return reject(d, Status::scan_overflow, "scan", -1, "coordinates", to_double(units), kMaxScanUnits);
    }
  }
  const W sx = static_cast<W>(c.x);
  const W sy = static_cast<W>(c.y);
  W farthest(0);
  for (std::int32_t i = 0; i < ng; ++i) {
    SamplingVertexT<W>& p = work[static_cast<std::size_t>(i)];
    p.cx = static_cast<W>(hull[static_cast<std::size_t>(i)].x);
    p.cy = static_cast<W>(hull[static_cast<std::size_t>(i)].y);
    const W dx = p.cx - sx;
    const W dy = p.cy - sy;
    p.x = scanner.cos_theta * dx + scanner.sin_theta * dy;
    p.y = scanner.cos_theta * dy - scanner.sin_theta * dx;
    p.norm = sqrt(p.x * p.x + p.y * p.y);
    p.peak = pseudo_angle(p.x, p.y);
    farthest = max_of(farthest, p.norm);
  }
  const W q = static_cast<W>(q_in);
  const std::span<SamplingVertexT<W>> v = work.first(static_cast<std::size_t>(ng));
  const std::span<const SamplingVertexT<W>> cv(v.data(), v.size());
  const auto& rays = scanner.rays;
  // The neighbours of vertex i around the hull.
  const auto next_of = [ng](std::int32_t i) { return static_cast<std::size_t>(i + 1 < ng ? i + 1 : 0); };
  const auto prev_of = [ng](std::int32_t i) { return static_cast<std::size_t>(i > 0 ? i - 1 : ng - 1); };
  const W scale = (W(1) + W(1) / W(1048576)) / static_cast<W>(c.unit);
  // The sweep's rounding bound (a grazing ray loses up to farthest / q * 2^-52 relative, below the
  // 2^-20 raise) needs q >= 2^-12 (farthest + q), which every q of compute_zone meets (q >= q_num
  // = 0.1 % of the zone's largest coordinate M, and farthest <= 2 sqrt(2) M since the scanner lies
  // in conv(W)). A direct call with a smaller q (or q = 0) gets the bound of the farthest vertex
  // in every sector: covering, not tight.
  if (!(q >= (farthest + q) / W(4096))) {
    for (std::int32_t j = 0; j < sectors; ++j) {
      if (const Status st = store_sector(farthest + q, scale, j, &out[static_cast<std::size_t>(j)], d);
          st != Status::safe) {
        return st;
      }
    }
    return accept(d);
  }
  if (ng == 1) {
    // The zone is one disk, around the scanner (which lies in conv(W), here one point): |P| + q
    // bounds every sector, and is its exact extent up to the rounding of |P|.
    const W bound = v[0].norm + q;
    for (std::int32_t j = 0; j < sectors; ++j) {
      if (const Status st = store_sector(bound, scale, j, &out[static_cast<std::size_t>(j)], d);
          st != Status::safe) {
        return st;
      }
    }
    return accept(d);
  }
  // Outward normals, offset edge lines, and the pseudo-angles where each arc and each offset
  // edge begin.
  for (std::int32_t i = 0; i < ng; ++i) {
    SamplingVertexT<W>& p = v[static_cast<std::size_t>(i)];
    const SamplingVertexT<W>& next = v[next_of(i)];
    // The edge vector rotated from the difference of the C0 vertices (exact in Wide for most
    // floats), not the difference of the rotated ones: that loses the rotation's rounding of
    // the coordinates (2^-53 of |P|) against the edge's length, and a normal wrong by more than
    // the vertex's turn put the features out of order (the finding of checked_disk_extent).
    const W ecx = next.cx - p.cx;
    const W ecy = next.cy - p.cy;
    const W ex = scanner.cos_theta * ecx + scanner.sin_theta * ecy;
    const W ey = scanner.cos_theta * ecy - scanner.sin_theta * ecx;
    const W length = sqrt(ex * ex + ey * ey);
    // Distinct float vertices give length >= ~2^-150; a repeated vertex of a direct caller's hull,
    // or wider coordinates 2^-1074 apart, give 0: no division then, and the normal is taken from
    // the edge before (below).
    p.nx = length > W(0) ? ey / length : W(0);
    p.ny = length > W(0) ? -ex / length : W(0);
    p.support = p.nx * p.x + p.ny * p.y + q;
  }
  // A zero-length edge (a vertex repeated in a direct caller's hull) takes the normal of the edge
  // before it: it and the copy's arc then have zero width where the vertex's arc begins. With the
  // zero normal both started at the vertex's own direction, out of the walk's order, and rays
  // stayed on a disk whose exit check the zero normal disarmed (a harness finding: d_164 = 4206
  // units where the zone reaches 4287.6, SC-1 coverage). A hull of one repeated point keeps 0.
  std::int32_t last_edge = -1;
  for (std::int32_t i = 0; i < ng; ++i) {
    const SamplingVertexT<W>& p = v[static_cast<std::size_t>(i)];
    if (p.nx != W(0) || p.ny != W(0)) {
      last_edge = i;
    }
  }
  if (last_edge >= 0) {
    for (std::int32_t k = 1; k < ng; ++k) {
      const std::int32_t i = (last_edge + k) % ng;
      SamplingVertexT<W>& p = v[static_cast<std::size_t>(i)];
      if (p.nx == W(0) && p.ny == W(0)) {
        const SamplingVertexT<W>& prev = v[prev_of(i)];
        p.nx = prev.nx;
        p.ny = prev.ny;
        p.support = p.nx * p.x + p.ny * p.y + q;
      }
    }
  }
  for (std::int32_t i = 0; i < ng; ++i) {
    SamplingVertexT<W>& p = v[static_cast<std::size_t>(i)];
    const SamplingVertexT<W>& prev = v[prev_of(i)];
    p.arc_start = pseudo_angle(p.x + q * prev.nx, p.y + q * prev.ny);
    p.edge_start = pseudo_angle(p.x + q * p.nx, p.y + q * p.ny);
  }
  // Features f = 2i (arc around P_i) and 2i+1 (offset edge P_i P_{i+1}) in angular order. Around
  // the hull their starts increase except once, where the pseudo-angle wraps; the walk starts
  // after that step, so one turn of features from there increases within [start, start + 4);
  // `turn` adds 4 each time the walk comes round again. The wrap is the largest backward step, not
  // merely the smallest start: a feature of zero width (an edge between vertices that coincide in
  // the scanner frame) can start exactly where, or a rounding behind where, the feature after it
  // does, and taken first it held the rays of the whole last arc (a harness finding: d_61 = 479
  // units where the zone reaches 426, SC-1 tightness).
  const std::int32_t nf = 2 * ng;
  const auto start_of = [&v](std::int32_t f) -> const W& {
    const SamplingVertexT<W>& p = v[static_cast<std::size_t>(f >> 1)];
    return (f & 1) == 0 ? p.arc_start : p.edge_start;
  };
  std::int32_t first = 0;
  W wrap = start_of(0) - start_of(nf - 1);
  for (std::int32_t f = 1; f < nf; ++f) {
    const W back = start_of(f) - start_of(f - 1);
    if (back < wrap) {
      wrap = back;
      first = f;
    }
  }
  // Ray pseudo-angles are shifted by whole turns so that ray 0 falls in [start, start + 4).
  const W offset = W(-4) * floor((rays[0].pseudo - start_of(first)) / W(4));
  std::int32_t f = first;
  W turn(0);
  std::int32_t next = first + 1 < nf ? first + 1 : 0;
  W next_start = start_of(next) + (next == first ? W(4) : W(0));
  std::int32_t steps_left = 3 * nf;  // the rays span one turn; this bounds the walk regardless
  const auto step = [&]() {
    f = next;
    if (f == first) {
      turn += W(4);
    }
    next = f + 1 < nf ? f + 1 : 0;
    next_start = start_of(next) + turn + (next == first ? W(4) : W(0));
    --steps_left;
  };
  const auto extent = [&](const ScanRayT<W>& r) {
    const std::int32_t i = f >> 1;
    const SamplingVertexT<W>& p = v[static_cast<std::size_t>(i)];
    if ((f & 1) == 0) {
      const W t = disk_extent(cv, p, r.ux, r.uy, q);
      return checked_disk_extent(cv, v[prev_of(i)], p, r.ux, r.uy, q, t);
    }
    return edge_extent(cv, p, v[next_of(i)], r.ux, r.uy, q);
  };
  while (steps_left > 0 && next_start <= rays[0].pseudo + offset) {
    step();
  }
  W previous = extent(rays[0]);
  for (std::int32_t j = 0; j < sectors; ++j) {
    const ScanRayT<W>& r1 = rays[static_cast<std::size_t>(j + 1)];
    const W p1 = r1.pseudo + offset;
    W best = previous;
    while (steps_left > 0 && next_start <= p1) {
      step();
    }
    W after = extent(r1);
    if (steps_left == 0) {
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
  // Inside a sector the distance peaks only at the far point |P_i| + q of a vertex whose
  // direction lies in it (along an offset edge it has no interior maximum). That point belongs to
  // the zone, so it may count in its sector whatever feature the walk met there: each vertex is
  // placed by its own direction, a binary search over the rays, independent of the walk's order.
  const W first_ray = rays[0].pseudo + offset;
  const W last_ray = rays[static_cast<std::size_t>(sectors)].pseudo + offset;
  for (const SamplingVertexT<W>& p : cv) {
    if (!(p.norm > W(0))) {
      continue;  // the vertex at the scanner: |P| + q = q, within every sector's extent
    }
    using std::ceil;
    for (W at = p.peak + W(4) * ceil((first_ray - p.peak) / W(4)); at <= last_ray; at += W(4)) {
      std::int32_t lo = 0;  // the sector [rays[lo], rays[lo + 1]] that holds `at`
      std::int32_t hi = sectors;
      while (hi - lo > 1) {
        const std::int32_t mid = lo + (hi - lo) / 2;
        if (rays[static_cast<std::size_t>(mid)].pseudo + offset <= at) {
          lo = mid;
        } else {
          hi = mid;
        }
      }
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
  return accept(d);
}

}  // namespace sams::detail
