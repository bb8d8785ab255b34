// SPDX-License-Identifier: MIT
// Step 3*: the laser-scan form of a zone.
#pragma once

#include <span>

#include "sams/detail/sampling_impl.hpp"
#include "sams/status.hpp"
#include "sams/types.hpp"

namespace sams {

template <class S>
using SamplingVertexOf = SamplingVertexT<WideOf<S>>;

/// For each sector j of the prepared scanner, the smallest d_j with d_j unit >= the largest
/// distance from the scanner of A(hull; q) inside the sector (SC-1); the excess over the exact
/// extent is below 2^-20 relative + 1 unit while q >= 2^-12 (farthest vertex + q), as every q of
/// compute_zone is (q >= q_num = 0.1 % of the zone). For a smaller q (and q = 0) every d_j is the
/// farthest vertex's bound |P|max + q: covering, not tight. `hull` is conv(W) in C0,
/// counter-clockwise, with the scanner inside it. Fails with capacity_exceeded (out < N, or work < hull
/// where the build keeps the work buffer: not with SAMS_SCAN_STREAMED), shape_empty,
/// value_not_finite (q or a hull coordinate), buffer_radius_negative (q < 0) or scan_overflow
/// (a d_j beyond kMaxScanUnits units).
template <class S>
[[nodiscard]] Status sampling(const PreparedScannerT<S>& scanner, std::span<const Vec2T<S>> hull,
                              const S& q, std::span<SamplingVertexOf<S>> work,
                              std::span<std::int32_t> out, Diagnostic* d = nullptr) {
  return detail::sampling(scanner, hull, q, work, out, d);
}

extern template Status sampling<float>(const PreparedScannerT<float>&, std::span<const Vec2>,
                                       const float&, std::span<SamplingVertexOf<float>>,
                                       std::span<std::int32_t>, Diagnostic*);

}  // namespace sams
