// SPDX-License-Identifier: MIT
// Step 3*'s view of the zone A(hull; q): the hull vertices in the scanner frame, the boundary
// features (arc, offset edge, arc, ...) in angular order as the sweep walks them, and each
// feature's extent along a ray.
#pragma once

#include <cmath>
#include <cstdint>
#include <span>

#include "sams/detail/common.hpp"
#include "sams/detail/soft_wide.hpp"
#include "sams/types.hpp"

namespace sams {

/// One hull vertex in the scanner frame with what the sweep reads of it more than once. What it
/// reads once is derived where it is read: the vertex in C0 from the hull itself (the edge
/// vectors), the vertex's own direction from (x, y) (the peak pass).
template <class W>
struct SamplingVertexT {
  W x{};
  W y{};
  W nx{};          ///< outward unit normal of the edge from this vertex to the next
  W ny{};
  W norm{};        ///< distance from the scanner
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
    return x >= zero ? wide_div(y, x + y) : W(1) - wide_div(x, y - x);
  }
  return x < zero ? W(2) - wide_div(y, -x - y) : W(3) + wide_div(x, x - y);
}

/// A vertex's place in the scanner frame: what the sweep reads of every vertex in turn (the
/// support bound, the peaks), without the normals.
template <class W>
struct PlacedVertex {
  W x{};
  W y{};
  W norm{};
};

/// The vertices the sweep reads are a sequence V of SamplingVertexT: the work buffer (a span), or
/// a view that derives each vertex from the hull where it is read (StreamedVerticesT, no buffer).
/// Either gives v.size() and v[i]; a view also gives v.placed(i) without deriving the normals.
template <class V>
auto placed_vertex(V v, std::size_t i) {
  if constexpr (requires { v.placed(i); }) {
    return v.placed(i);
  } else {
    const auto& p = v[i];
    return PlacedVertex<decltype(p.x)>{p.x, p.y, p.norm};
  }
}

/// The neighbours of vertex i around a hull of ng vertices.
inline std::size_t next_vertex(std::int32_t i, std::int32_t ng) {
  return static_cast<std::size_t>(i + 1 < ng ? i + 1 : 0);
}
inline std::size_t previous_vertex(std::int32_t i, std::int32_t ng) {
  return static_cast<std::size_t>(i > 0 ? i - 1 : ng - 1);
}

/// max_i P_i . u + q: the support line of A(hull; q) in direction u, an upper bound of the
/// zone's extent along the ray t u that needs no feature order.
template <class W, class V = std::span<const SamplingVertexT<W>>>
W support_bound(V v, const W& ux, const W& uy, const W& q) {
  const PlacedVertex<W> p0 = placed_vertex(v, 0);
  W best = p0.x * ux + p0.y * uy;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const PlacedVertex<W> p = placed_vertex(v, i);
    best = max_of(best, p.x * ux + p.y * uy);
  }
  return best + q;
}

/// Far intersection of the ray t u, t >= 0, with the disk of radius q around p; a disk inside the
/// zone, so this never exceeds the zone's extent. Falls back to the support bound when the ray
/// misses (rounding at a feature change).
template <class W, class V = std::span<const SamplingVertexT<W>>>
W disk_extent(V v, const SamplingVertexT<W>& p, const W& ux, const W& uy, const W& q) {
  const W along = p.x * ux + p.y * uy;
  const W across = ux * p.y - uy * p.x;
  const W disc = q * q - across * across;
  if (disc < W(0)) {
    return support_bound(v, ux, uy, q);
  }
  return along + wide_sqrt(disc);
}

/// The disk extent t of vertex p, kept only when its exit point leaves p within p's normal cone
/// [n_before, n_p], i.e. on the zone's boundary. Otherwise the walk met a disk the ray does not
/// leave through (where a vertex turns by less than its short edge's normal can resolve, the
/// feature order is not reliable), and t is only a point inside the zone, no bound: the bound is
/// then the smallest of the support bound and the two adjacent offset edge lines that face the
/// ray, each a line supporting the zone.
template <class W, class V = std::span<const SamplingVertexT<W>>>
W checked_disk_extent(V v, const SamplingVertexT<W>& before, const SamplingVertexT<W>& p, const W& ux,
                      const W& uy, const W& q, const W& t) {
  const W dx = t * ux - p.x;
  const W dy = t * uy - p.y;
  if (before.nx * dy - before.ny * dx >= W(0) && dx * p.ny - dy * p.nx >= W(0)) {
    return t;
  }
  W bound = support_bound(v, ux, uy, q);
  const auto line = [&](const SamplingVertexT<W>& e) {
    const W facing = e.nx * ux + e.ny * uy;
    if (facing > W(0)) {
      bound = min_of(bound, wide_div(e.support, facing));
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
/// far shorter than q, where a grazing line hit can lie far beyond the zone, so the value is
/// capped by the support bound, also an upper bound and there the tight one.
template <class W, class V = std::span<const SamplingVertexT<W>>>
W edge_extent(V v, const SamplingVertexT<W>& p, const SamplingVertexT<W>& next, const W& ux, const W& uy,
              const W& q) {
  // p.support = n . P + q, precomputed per vertex.
  const W facing = p.nx * ux + p.ny * uy;
  if (!(facing > W(0))) {
    return support_bound(v, ux, uy, q);
  }
  const W t = wide_div(p.support, facing);
  if (t > max_of(p.norm, next.norm) + q) {
    return min_of(t, support_bound(v, ux, uy, q));
  }
  return t;
}

/// Fills each vertex's scanner-frame position (x, y) and distance `norm` from the hull; returns
/// the largest distance, `farthest`.
template <class S>
WideOf<S> place_in_scanner_frame(const PreparedScannerT<S>& scanner, std::span<const Vec2T<S>> hull,
                                 std::span<SamplingVertexT<WideOf<S>>> v) {
  using W = WideOf<S>;
  const W sx = static_cast<W>(scanner.config.x);
  const W sy = static_cast<W>(scanner.config.y);
  W farthest(0);
  for (std::size_t i = 0; i < v.size(); ++i) {
    SamplingVertexT<W>& p = v[i];
    const W dx = static_cast<W>(hull[i].x) - sx;
    const W dy = static_cast<W>(hull[i].y) - sy;
    p.x = scanner.cos_theta * dx + scanner.sin_theta * dy;
    p.y = scanner.cos_theta * dy - scanner.sin_theta * dx;
    p.norm = wide_sqrt(p.x * p.x + p.y * p.y);
    farthest = max_of(farthest, p.norm);
  }
  return farthest;
}

/// The pseudo-angle of vertex p's own direction from the scanner, where its arc is farthest (p a
/// SamplingVertexT or a PlacedVertex).
template <class P>
auto vertex_peak(const P& p) {
  return pseudo_angle(p.x, p.y);
}

/// Fills each vertex's outward unit normal (nx, ny) of the edge to the next vertex and its offset
/// line `support` = n . P + q; a zero-length edge gets the zero normal (no division). `hull` is
/// the one v was placed from.
template <class S>
void compute_edge_normals(const PreparedScannerT<S>& scanner, std::span<const Vec2T<S>> hull,
                          std::span<SamplingVertexT<WideOf<S>>> v, const WideOf<S>& q) {
  using W = WideOf<S>;
  const auto ng = static_cast<std::int32_t>(v.size());
  for (std::int32_t i = 0; i < ng; ++i) {
    SamplingVertexT<W>& p = v[static_cast<std::size_t>(i)];
    const Vec2T<S>& c = hull[static_cast<std::size_t>(i)];
    const Vec2T<S>& c_next = hull[next_vertex(i, ng)];
    // The edge vector rotated from the difference of the C0 vertices (exact in Wide for most
    // floats), not the difference of the rotated ones: that loses the rotation's rounding of
    // the coordinates (2^-53 of |P|) against the edge's length, and a normal wrong by more than
    // the vertex's turn puts the features out of order.
    const W ecx = static_cast<W>(c_next.x) - static_cast<W>(c.x);
    const W ecy = static_cast<W>(c_next.y) - static_cast<W>(c.y);
    const W ex = scanner.cos_theta * ecx + scanner.sin_theta * ecy;
    const W ey = scanner.cos_theta * ecy - scanner.sin_theta * ecx;
    const W length = wide_sqrt(ex * ex + ey * ey);
    // Distinct float vertices give length >= ~2^-150; a repeated vertex of a direct caller's hull,
    // or wider coordinates 2^-1074 apart, give 0: no division then, and the normal is taken from
    // the edge before (inherit_normals_of_zero_length_edges).
    p.nx = length > W(0) ? wide_div(ey, length) : W(0);
    p.ny = length > W(0) ? wide_div(-ex, length) : W(0);
    p.support = p.nx * p.x + p.ny * p.y + q;
  }
}

/// After it, every vertex has a nonzero normal unless all have (a hull of one repeated point).
/// A zero-length edge (a vertex repeated in a direct caller's hull) takes the normal of the edge
/// before it: it and the copy's arc then have zero width where the vertex's arc begins. With the
/// zero normal both would start at the vertex's own direction, out of the walk's order, and rays
/// would stay on a disk whose exit check the zero normal disarms, below the zone's extent (SC-1
/// coverage).
template <class W>
void inherit_normals_of_zero_length_edges(std::span<SamplingVertexT<W>> v, const W& q) {
  const auto ng = static_cast<std::int32_t>(v.size());
  std::int32_t last_edge = -1;
  for (std::int32_t i = 0; i < ng; ++i) {
    const SamplingVertexT<W>& p = v[static_cast<std::size_t>(i)];
    if (p.nx != W(0) || p.ny != W(0)) {
      last_edge = i;
    }
  }
  if (last_edge < 0) {
    return;
  }
  for (std::int32_t k = 1; k < ng; ++k) {
    const std::int32_t i = (last_edge + k) % ng;
    SamplingVertexT<W>& p = v[static_cast<std::size_t>(i)];
    if (p.nx == W(0) && p.ny == W(0)) {
      const SamplingVertexT<W>& prev = v[previous_vertex(i, ng)];
      p.nx = prev.nx;
      p.ny = prev.ny;
      p.support = p.nx * p.x + p.ny * p.y + q;
    }
  }
}

/// The pseudo-angle where feature f begins, from the normals: f = 2i the arc around P_i, at
/// P_i + q n_{i-1}; f = 2i + 1 the offset edge, at P_i + q n_i.
template <class W>
W start_at(const SamplingVertexT<W>& p, const SamplingVertexT<W>& n, const W& q) {
  return pseudo_angle(p.x + q * n.nx, p.y + q * n.ny);  // P_i + q n, n the normal of `n`'s edge
}
template <class W, class V = std::span<const SamplingVertexT<W>>>
W start_of_feature(V v, std::int32_t f, const W& q) {
  const auto ng = static_cast<std::int32_t>(v.size());
  const std::int32_t i = f >> 1;
  const SamplingVertexT<W>& p = v[static_cast<std::size_t>(i)];
  return (f & 1) == 0 ? start_at(p, v[previous_vertex(i, ng)], q) : start_at(p, p, q);
}

/// Fills the pseudo-angles where each vertex's arc (P_i + q n_{i-1}) and each offset edge
/// (P_i + q n_i) begin, from the normals.
template <class W>
void compute_feature_starts(std::span<SamplingVertexT<W>> v, const W& q) {
  const auto ng = static_cast<std::int32_t>(v.size());
  for (std::int32_t i = 0; i < ng; ++i) {
    SamplingVertexT<W>& p = v[static_cast<std::size_t>(i)];
    p.arc_start = start_at(p, v[previous_vertex(i, ng)], q);
    p.edge_start = start_at(p, p, q);
  }
}

/// Where feature f begins: f = 2i is the arc around P_i, f = 2i + 1 the offset edge P_i P_{i+1}.
template <class W, class V = std::span<const SamplingVertexT<W>>>
W feature_start(V v, std::int32_t f) {
  const SamplingVertexT<W>& p = v[static_cast<std::size_t>(f >> 1)];
  return (f & 1) == 0 ? p.arc_start : p.edge_start;
}

/// The sweep's place among the 2 ng features in angular order. Invariant: `next_start` is the
/// start of feature `next` unwrapped into the current turn, so it never decreases while the walk
/// advances; `steps_left` bounds the walk whatever rounding does to the order.
template <class W>
struct FeatureWalk {
  std::int32_t count = 0;      ///< 2 ng features
  std::int32_t first = 0;      ///< the feature after the wrap of the starts: one turn begins here
  std::int32_t f = 0;          ///< the feature the walk is on
  std::int32_t next = 0;       ///< the one after it
  W next_start{};              ///< where `next` begins, plus `turn`
  W turn{};                    ///< 4 per completed turn around the features
  std::int32_t steps_left = 0;
};

/// A walk of `count` features on feature `first`, all but next_start.
template <class W>
FeatureWalk<W> feature_walk_from(std::int32_t count, std::int32_t first) {
  FeatureWalk<W> walk;
  walk.count = count;
  walk.first = first;
  walk.f = first;
  walk.turn = W(0);
  walk.next = first + 1 < count ? first + 1 : 0;
  walk.steps_left = 3 * count;  // the rays span one turn; this bounds the walk regardless
  return walk;
}

/// The whole turn added to the start of `next` when it is the walk's first feature again.
template <class W>
W next_start_extra(const FeatureWalk<W>& walk) {
  return walk.next == walk.first ? W(4) : W(0);
}

/// A walk on its first feature. Around the hull the feature starts increase except once, where
/// the pseudo-angle wraps; the walk starts after that step, so one turn of features from there
/// increases within [start, start + 4). The wrap is the largest backward step, not
/// merely the smallest start: a feature of zero width (an edge between vertices that coincide in
/// the scanner frame) can start exactly where, or a rounding behind where, the feature after it
/// does, and taken first it would hold the rays of the whole last arc, judged by its line
/// (covering, but loose: SC-1 tightness).
template <class W, class V = std::span<const SamplingVertexT<W>>>
FeatureWalk<W> begin_feature_walk(V v) {
  const auto nf = 2 * static_cast<std::int32_t>(v.size());
  std::int32_t first = 0;
  W wrap = feature_start<W>(v, 0) - feature_start<W>(v, nf - 1);
  for (std::int32_t f = 1; f < nf; ++f) {
    const W back = feature_start<W>(v, f) - feature_start<W>(v, f - 1);
    if (back < wrap) {
      wrap = back;
      first = f;
    }
  }
  FeatureWalk<W> walk = feature_walk_from<W>(nf, first);
  walk.next_start = feature_start<W>(v, walk.next) + next_start_extra(walk);
  return walk;
}

/// Moves the walk onto its next feature, all but next_start and steps_left; `turn` adds 4 each
/// time the walk comes round again.
template <class W>
void step_feature(FeatureWalk<W>* walk) {
  walk->f = walk->next;
  if (walk->f == walk->first) {
    walk->turn += W(4);
  }
  walk->next = walk->f + 1 < walk->count ? walk->f + 1 : 0;
}

/// Moves the walk onto its next feature.
template <class W, class V = std::span<const SamplingVertexT<W>>>
void advance_feature(V v, FeatureWalk<W>* walk) {
  step_feature(walk);
  walk->next_start = feature_start<W>(v, walk->next) + walk->turn + next_start_extra(*walk);
  --walk->steps_left;
}

/// Advances the walk onto the feature that holds pseudo-angle `at` (or until its step bound).
template <class W, class V = std::span<const SamplingVertexT<W>>>
void advance_feature_to(V v, const W& at, FeatureWalk<W>* walk) {
  while (walk->steps_left > 0 && walk->next_start <= at) {
    advance_feature(v, walk);
  }
}

/// The extent along ray r of the walk's current feature: the checked disk of its vertex, or the
/// line of its offset edge; an upper bound of the zone's extent along r either way.
template <class W, class V = std::span<const SamplingVertexT<W>>>
W feature_extent(V v, const FeatureWalk<W>& walk, const ScanRayT<W>& r, const W& q) {
  const auto ng = static_cast<std::int32_t>(v.size());
  const std::int32_t i = walk.f >> 1;
  const SamplingVertexT<W>& p = v[static_cast<std::size_t>(i)];
  if ((walk.f & 1) == 0) {
    const W t = disk_extent(v, p, r.ux, r.uy, q);
    return checked_disk_extent(v, v[previous_vertex(i, ng)], p, r.ux, r.uy, q, t);
  }
  return edge_extent(v, p, v[next_vertex(i, ng)], r.ux, r.uy, q);
}

}  // namespace sams::detail
