// SPDX-License-Identifier: MIT
// Step 3*'s vertices without the work buffer: each derived from the hull where the sweep reads it.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "sams/detail/common.hpp"
#include "sams/detail/sampling_walk_impl.hpp"
#include "sams/types.hpp"

namespace sams::detail {

/// What a StreamedVerticesT reads (the scanner, the hull, q) and the last four vertices it
/// derived, by index.
template <class S>
struct StreamedVertexState {
  StreamedVertexState(const PreparedScannerT<S>& s, std::span<const Vec2T<S>> h, const WideOf<S>& radius)
      : scanner(&s), hull(h), q(radius) {}
  const PreparedScannerT<S>* scanner;
  std::span<const Vec2T<S>> hull;
  WideOf<S> q;
  std::array<SamplingVertexT<WideOf<S>>, 4> vertices{};
  std::array<std::int32_t, 4> tags{-1, -1, -1, -1};
};

/// The hull's vertices as the Wide sweep reads them (a sequence V of sampling_walk_impl.hpp),
/// each derived from the hull on demand instead of read from the work buffer: the same
/// expressions as place_in_scanner_frame, compute_edge_normals,
/// inherit_normals_of_zero_length_edges and compute_feature_starts, in the same order, so every
/// field and every d_j is the buffered path's bit for bit (tests/test_sampling_filter.cpp). A
/// vertex costs two square roots, four divisions and a rotation; the last four derived are kept
/// (StreamedVertexState, in the caller's frame with what the view reads), since the walk
/// reads a vertex and its neighbours ray after ray. The view itself is one pointer, passed by
/// value like the span (in a register on the M7, where a five-word view cost 8 % of the cycle).
/// An edge of zero length takes the normal of the nearest edge before it that has one, as the
/// buffered pass hands it on; that search is O(ng) and only a direct caller's repeated vertices
/// need it.
template <class S>
class StreamedVerticesT {
 public:
  using W = WideOf<S>;
  using value_type = SamplingVertexT<W>;

  explicit StreamedVerticesT(StreamedVertexState<S>* state) : cache_(state) {}

  [[nodiscard]] std::size_t size() const { return cache_->hull.size(); }

  /// Vertex i in the scanner frame and its distance, as place_in_scanner_frame computes them.
  [[nodiscard]] PlacedVertex<W> placed(std::size_t i) const {
    const W dx = static_cast<W>(cache_->hull[i].x) - static_cast<W>(cache_->scanner->config.x);
    const W dy = static_cast<W>(cache_->hull[i].y) - static_cast<W>(cache_->scanner->config.y);
    PlacedVertex<W> p;
    p.x = cache_->scanner->cos_theta * dx + cache_->scanner->sin_theta * dy;
    p.y = cache_->scanner->cos_theta * dy - cache_->scanner->sin_theta * dx;
    p.norm = wide_sqrt(p.x * p.x + p.y * p.y);
    return p;
  }

  /// Vertex i with every field the buffered path stores.
  [[nodiscard]] value_type operator[](std::size_t i) const {
    const std::size_t slot = i & 3U;
    if (cache_->tags[slot] != static_cast<std::int32_t>(i)) {
      cache_->vertices[slot] = derive(i);
      cache_->tags[slot] = static_cast<std::int32_t>(i);
    }
    return cache_->vertices[slot];
  }

 private:
  struct Normal {
    W nx{};
    W ny{};
  };

  [[nodiscard]] std::int32_t count() const { return static_cast<std::int32_t>(cache_->hull.size()); }

  /// The outward unit normal of edge i (to vertex i + 1), zero for a zero-length edge, as
  /// compute_edge_normals computes it.
  [[nodiscard]] Normal own_normal(std::int32_t i) const {
    const Vec2T<S>& c = cache_->hull[static_cast<std::size_t>(i)];
    const Vec2T<S>& c_next = cache_->hull[next_vertex(i, count())];
    const W ecx = static_cast<W>(c_next.x) - static_cast<W>(c.x);
    const W ecy = static_cast<W>(c_next.y) - static_cast<W>(c.y);
    const W ex = cache_->scanner->cos_theta * ecx + cache_->scanner->sin_theta * ecy;
    const W ey = cache_->scanner->cos_theta * ecy - cache_->scanner->sin_theta * ecx;
    const W length = wide_sqrt(ex * ex + ey * ey);
    Normal n;
    n.nx = length > W(0) ? wide_div(ey, length) : W(0);
    n.ny = length > W(0) ? wide_div(-ex, length) : W(0);
    return n;
  }

  /// Edge i's normal after inherit_normals_of_zero_length_edges: its own, or that of the nearest
  /// edge before it with one (zero when no edge has one).
  [[nodiscard]] Normal normal(std::int32_t i) const {
    std::int32_t e = i;
    for (std::int32_t k = 0; k < count(); ++k) {
      const Normal n = own_normal(e);
      if (n.nx != W(0) || n.ny != W(0)) {
        return n;
      }
      e = static_cast<std::int32_t>(previous_vertex(e, count()));
    }
    return Normal{};
  }

  [[nodiscard]] value_type derive(std::size_t i) const {
    const auto at = static_cast<std::int32_t>(i);
    const PlacedVertex<W> placed_at = placed(i);
    value_type p;
    p.x = placed_at.x;
    p.y = placed_at.y;
    p.norm = placed_at.norm;
    const Normal n = normal(at);
    p.nx = n.nx;
    p.ny = n.ny;
    p.support = p.nx * p.x + p.ny * p.y + cache_->q;
    const Normal before = normal(static_cast<std::int32_t>(previous_vertex(at, count())));
    p.arc_start = pseudo_angle(p.x + cache_->q * before.nx, p.y + cache_->q * before.ny);
    p.edge_start = pseudo_angle(p.x + cache_->q * p.nx, p.y + cache_->q * p.ny);
    return p;
  }

  StreamedVertexState<S>* cache_;
};

}  // namespace sams::detail
