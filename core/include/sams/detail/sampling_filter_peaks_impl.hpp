// SPDX-License-Identifier: MIT
// Step 3*'s float filter, the vertex peaks: each peak's repeats inside the field of view, their
// sectors and units settled in float where the bounds settle them (the error model of
// sampling_filter_impl.hpp), in Wide otherwise; the same raises as raise_sectors_to_vertex_peaks.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <span>

#include "sams/detail/common.hpp"
#include "sams/detail/sampling_filter_impl.hpp"
#include "sams/detail/sampling_filter_walk_impl.hpp"
#include "sams/detail/sampling_walk_impl.hpp"
#include "sams/types.hpp"

namespace sams::detail {

/// sector_holding with its comparisons fl(pseudo_j + offset) <= at settled in float where they
/// can be (settled_order; at_f within err of the Wide at). Where they cannot: with `at`, the Wide
/// comparison (the same sector as sector_holding); without it (nullptr), -1.
template <class S>
std::int32_t sector_holding_filtered(const PreparedScannerT<S>& scanner, const WideOf<S>& offset, float offset_f,
                                     float at_f, float err, const WideOf<S>* at, ScanFilterProbe* probe) {
  std::int32_t lo = 0;
  std::int32_t hi = scanner.config.sectors;
  while (hi - lo > 1) {
    const std::int32_t mid = lo + (hi - lo) / 2;
    const int settled = settled_order(float_ray(scanner, mid).pseudo + offset_f, at_f, err, offset_f);
    bool below = settled > 0;
    if (settled == 0 || (probe != nullptr && at != nullptr)) {
      if (at == nullptr) {
        return -1;
      }
      const bool wide = scanner.rays[static_cast<std::size_t>(mid)].pseudo + offset <= *at;
      probe_order(probe, settled, wide);
      below = wide;
    }
    if (below) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return lo;
}

/// Raises sector lo to the units of |P| + q (certify_units: fl(fl32(|P|) + q) is within 2.01 u
/// of the Wide fl(|P| + q) relative, below the 2.5 u passed; else store_sector).
template <class W>
Status raise_sector(const SamplingVertexT<W>& p, float q_f, const W& q, float scale_f, const W& scale,
                    std::int32_t lo, std::span<std::int32_t> out, Diagnostic* d, ScanFilterProbe* probe) {
  const float reach = static_cast<float>(p.norm) + q_f;
  std::int32_t units = 0;
  const bool certified = certify_units(reach, 2.5f * kFilterU * reach, scale_f, &units);
  if (!certified || probe != nullptr) {
    std::int32_t wide = 0;
    if (const Status st = store_sector(p.norm + q, scale, lo, &wide, d); st != Status::safe) {
      return st;
    }
    if (probe != nullptr) {
      probe->bound_violations += certified && wide != units ? 1 : 0;
    }
    units = wide;
  }
  std::int32_t& d_lo = out[static_cast<std::size_t>(lo)];
  if (units > d_lo) {
    d_lo = units;
  }
  return Status::safe;
}

/// The float images of a vertex's peak repeats at = peak + 4 k inside the rays, as the Wide loop
/// at = peak + 4 ceil((first_ray - peak) / 4), at += 4 while at <= last_ray finds them.
/// peak_f = pseudo_angle(fl32(x), fl32(y)) is within 8/7 (1.01 u) + 12 u < 14 u of the Wide peak
/// (the conversions move (x, y) by u (|x| + |y|); see float_feature_start), while |x| + |y| >=
/// 2^-90 keeps underflow out. c = (first - peak) / 4 is within 0.25 (u |first| + 14 u + u |c_f| 4)
/// + u |c_f| of the Wide quotient, below err_c; ceil(c) is certified when [c_f - err_c,
/// c_f + err_c] lies in (K - 1, K]. Each at_f = fl(peak_f + 4 (K + k)) is within 14 u + u |at_f|
/// of the Wide at (whose own additions round by 2^-50 at most), below err_at.
struct FloatPeak {
  bool ok = false;
  float peak = 0.0f;
  std::int32_t turns = 0;  ///< K
};

template <class W>
FloatPeak float_peak(const SamplingVertexT<W>& p, float first_f) {
  using std::abs;
  constexpr float u = kFilterU;
  const auto x = static_cast<float>(p.x);
  const auto y = static_cast<float>(p.y);
  if (!(abs(x) + abs(y) >= 0x1p-90f)) {
    return {};
  }
  const float peak = pseudo_angle(x, y);
  const float c = (first_f - peak) * 0.25f;
  const float err_c = 0.5f * u * (abs(first_f) + 4.0f * abs(c) + 16.0f) + 2.0f * u * abs(c);
  const float hi = c + err_c;
  auto k = static_cast<std::int32_t>(hi);  // ceil(hi) for |hi| < 2^31: truncation, then up
  if (static_cast<float>(k) < hi) {
    ++k;
  }
  if (!(c - err_c > static_cast<float>(k - 1))) {
    return {};
  }
  return {true, peak, k};
}

/// raise_sectors_to_vertex_peaks with each peak, its repeats and their sectors settled in float
/// where they can be (float_peak, settled_order); a vertex with anything unsettled is done as
/// there, in Wide, from its Wide peak. Raising a sector is idempotent, so redoing a vertex after
/// some of its float-settled repeats changes nothing.
template <class S>
Status raise_sectors_filtered(const PreparedScannerT<S>& scanner, std::span<const SamplingVertexT<WideOf<S>>> v,
                              const S& q_in, const WideOf<S>& scale, const WideOf<S>& offset,
                              std::span<std::int32_t> out, Diagnostic* d, ScanFilterProbe* probe) {
  using W = WideOf<S>;
  using std::abs;
  using std::ceil;
  constexpr float u = kFilterU;
  const W q = static_cast<W>(q_in);
  const auto offset_f = static_cast<float>(offset);
  const auto scale_f = static_cast<float>(scale);
  const W first_ray = scanner.rays[0].pseudo + offset;
  const W last_ray = scanner.rays[static_cast<std::size_t>(scanner.config.sectors)].pseudo + offset;
  const auto first_f = static_cast<float>(first_ray);
  const auto last_f = static_cast<float>(last_ray);
  for (const SamplingVertexT<W>& p : v) {
    if (!(p.norm > W(0))) {
      continue;  // as raise_sectors_to_vertex_peaks
    }
    const FloatPeak fp = float_peak(p, first_f);
    bool settled = fp.ok;
    std::array<std::int32_t, 4> float_sectors{};  // for the probe: the sectors found in float
    std::size_t found = 0;
    for (std::int32_t k = fp.turns; settled; ++k) {
      const float at_f = fp.peak + 4.0f * static_cast<float>(k);
      const float err_at = 14.0f * u + 2.0f * u * abs(at_f);
      const int inside = settled_order(at_f, last_f, err_at, 0.0f);  // at <= last_ray, or equal
      if (inside < 0) {
        break;
      }
      const std::int32_t lo =
          inside > 0 ? sector_holding_filtered(scanner, offset, offset_f, at_f, err_at, nullptr, nullptr) : -1;
      if (lo < 0) {
        settled = false;
        break;
      }
      if (const Status st = raise_sector(p, q_in, q, scale_f, scale, lo, out, d, probe); st != Status::safe) {
        return st;
      }
      if (found < float_sectors.size()) {
        float_sectors[found] = lo;
      }
      ++found;
    }
    if (settled && probe == nullptr) {
      continue;
    }
    // Wide (and, for the probe, after every vertex: its sectors must be the float ones).
    const W peak = vertex_peak(p);
    std::size_t wide_found = 0;
    // NOLINTNEXTLINE(cert-flp30-c,clang-analyzer-security.FloatLoopCounter): as raise_sectors_to_vertex_peaks
    for (W at = peak + W(4) * ceil((first_ray - peak) / W(4)); at <= last_ray; at += W(4)) {
      const std::int32_t lo =
          sector_holding_filtered(scanner, offset, offset_f, static_cast<float>(at), 0.0f, &at, probe);
      if (const Status st = raise_sector(p, q_in, q, scale_f, scale, lo, out, d, probe); st != Status::safe) {
        return st;
      }
      if (probe != nullptr && settled && (wide_found >= found || wide_found >= float_sectors.size() ||
                                          float_sectors[wide_found] != lo)) {
        ++probe->walk_violations;
      }
      ++wide_found;
    }
    if (probe != nullptr) {
      ++(settled ? probe->walk_float : probe->walk_wide);
      probe->walk_violations += settled && wide_found != found ? 1 : 0;
    }
  }
  return accept(d);
}

}  // namespace sams::detail
