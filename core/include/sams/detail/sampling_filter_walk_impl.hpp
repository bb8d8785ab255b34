// SPDX-License-Identifier: MIT
// Step 3*'s float filter, the walk: the feature starts in float with a forward error bound, and
// the walk's decisions (which feature comes first, when to step onto the next) settled in float
// where the bound settles them, in Wide (from the one start needed) otherwise. The walk takes the
// same steps as the Wide walk of sampling_walk_impl.hpp; only the Wide starts nobody needs are
// never computed. The error model is sampling_filter_impl.hpp's (u = 2^-24; each bound covers
// the float and the Wide error).
#pragma once

#include <cmath>
#include <cstdint>
#include <span>

#include "sams/detail/common.hpp"
#include "sams/detail/sampling_walk_impl.hpp"
#include "sams/types.hpp"

namespace sams::detail {

inline constexpr float kWalkU = 0x1p-24f;

/// What the filtered sweep did, for the harness (tests/test_sampling_filter.cpp). With a probe,
/// the sweep also evaluates every certified extent in Wide and records how it compares with its
/// bound; without one (production) it does no extra work.
struct ScanFilterProbe {
  std::int64_t sectors = 0;          ///< sectors the sweep stored
  std::int64_t fallbacks = 0;        ///< of them, stored by the Wide path
  std::int64_t rays = 0;             ///< ray extents evaluated in float
  std::int64_t rays_certified = 0;   ///< of them with a bound (the rest go to the Wide path)
  std::int64_t bound_violations = 0; ///< certified extents with |x_f - x_W| > e (must stay 0)
  double worst_ratio = 0;            ///< largest |x_f - x_W| / e over the certified extents
  std::int64_t walk_float = 0;       ///< order comparisons (walk steps, peak sectors) settled in float
  std::int64_t walk_wide = 0;        ///< order comparisons left to Wide
  std::int64_t walk_violations = 0;  ///< float-settled comparisons that Wide decides otherwise (must stay 0)
  std::int64_t start_violations = 0; ///< float starts beyond their bound of the Wide start (must stay 0)
  std::int64_t first_wide = 0;       ///< walks whose first feature the Wide starts chose
  std::int64_t first_violations = 0; ///< float-chosen first features that Wide chooses otherwise (must stay 0)
};

/// A feature start in float: |value - start_W| <= err when `ok`.
struct FloatStart {
  float value = 0.0f;
  float err = 0.0f;
  bool ok = false;
};

/// start_of_feature in float. X = x + q n_x, Y likewise: the conversions of x and n and the two
/// roundings give |X_f - X| + |Y_f - Y| <= u (|x| + |y|) + 2.83 u q + u (|X_f| + |Y_f|) (the Wide
/// error is 2^-29 of that), below e. The pseudo-angle moves by at most (|dX| + |dY|) / (|X| + |Y|)
/// (its gradient is at most 1 / (|X| + |Y|) in every quadrant, and it is continuous across them),
/// so with e <= (|X_f| + |Y_f|) / 8 the start moves by at most 8/7 e / (|X_f| + |Y_f|); the float
/// evaluation of a value in [0, 4) adds at most 12 u.
template <class W>
FloatStart float_feature_start(std::span<const SamplingVertexT<W>> v, std::int32_t f, float q) {
  using std::abs;
  constexpr float u = kWalkU;
  const auto ng = static_cast<std::int32_t>(v.size());
  const std::int32_t i = f >> 1;
  const SamplingVertexT<W>& p = v[static_cast<std::size_t>(i)];
  const SamplingVertexT<W>& n = (f & 1) == 0 ? v[previous_vertex(i, ng)] : p;
  const auto x = static_cast<float>(p.x);
  const auto y = static_cast<float>(p.y);
  const float sx = x + q * static_cast<float>(n.nx);
  const float sy = y + q * static_cast<float>(n.ny);
  const float size = abs(sx) + abs(sy);
  const float e = 2.5f * u * (abs(x) + abs(y) + 2.0f * q + size) + 0x1p-100f;
  if (!(8.0f * e <= size)) {
    return {};
  }
  return {pseudo_angle(sx, sy), 1.25f * e / size + 16.0f * u, true};
}

/// The Wide walk's state plus the float image of next_start. walk.next_start holds the Wide value
/// only while `next_exact` (computed when a comparison needs it).
template <class W>
struct FilteredWalk {
  FeatureWalk<W> walk;
  bool next_exact = false;
  bool next_ok = false;      ///< the float start of `next` has a bound
  float next_start = 0.0f;   ///< fl((start_f + turn) + extra)
  float next_err = 0.0f;     ///< |next_start - next_start_W| <= next_err when next_ok
};

/// Refreshes the float image of next_start after the walk moved: (start + turn) + extra, the Wide
/// expression of advance_feature (begin_feature_walk's start + extra is the same with turn = +0);
/// turn and extra are small multiples of 4, exact in float, and the two float sums round by at
/// most 2^-23 (|next_start| + 4), inside the 2^-20 term.
template <class W>
void refresh_next_start(std::span<const SamplingVertexT<W>> v, float q, FilteredWalk<W>* w) {
  using std::abs;
  const FloatStart s = float_feature_start(v, w->walk.next, q);
  w->next_exact = false;
  w->next_ok = s.ok;
  w->next_start = s.value + static_cast<float>(w->walk.turn) + static_cast<float>(next_start_extra(w->walk));
  w->next_err = s.err + 0x1p-20f * (abs(w->next_start) + 4.0f);
}

/// The Wide next_start, as advance_feature computes it.
template <class W>
const W& exact_next_start(std::span<const SamplingVertexT<W>> v, const W& q, FilteredWalk<W>* w) {
  if (!w->next_exact) {
    w->walk.next_start = start_of_feature(v, w->walk.next, q) + w->walk.turn + next_start_extra(w->walk);
    w->next_exact = true;
  }
  return w->walk.next_start;
}

/// begin_feature_walk's choice of the first feature (the largest backward step between
/// consecutive starts, the first of equals) from float starts: back_f lies within
/// e_f + e_{f-1} + 4u (|back_f| + 8) of the Wide step (the subtraction's rounding, that of the
/// interval ends below, the Wide rounding), and the candidate is certified when its interval lies
/// strictly below every other step's: then it is the Wide minimum, and the only one. Returns
/// false (the Wide choice is then needed) when a start has no bound or the intervals overlap.
template <class W>
bool first_feature_in_float(std::span<const SamplingVertexT<W>> v, float q, std::int32_t* first) {
  using std::abs;
  constexpr float u = kWalkU;
  const auto nf = 2 * static_cast<std::int32_t>(v.size());
  FloatStart before = float_feature_start(v, nf - 1, q);
  std::int32_t candidate = 0;
  float candidate_back = 0.0f;
  float candidate_hi = 0.0f;
  std::int32_t lowest_at = -1;  // the smallest lower end and the second smallest
  float lowest = 0.0f;
  float second = 0.0f;
  for (std::int32_t f = 0; f < nf; ++f) {
    const FloatStart s = float_feature_start(v, f, q);
    if (!s.ok || !before.ok) {
      return false;
    }
    const float back = s.value - before.value;
    const float err = s.err + before.err + 4.0f * u * (abs(back) + 8.0f);
    const float lo = back - err;
    if (f == 0 || back < candidate_back) {
      candidate = f;
      candidate_back = back;
      candidate_hi = back + err;
    }
    if (lowest_at < 0 || lo < lowest) {
      second = lowest_at < 0 ? lo : lowest;
      lowest = lo;
      lowest_at = f;
    } else if (f == 1 || lo < second) {
      second = lo;
    }
    before = s;
  }
  const float others = lowest_at == candidate ? second : lowest;
  if (!(candidate_hi < others)) {
    return false;
  }
  *first = candidate;
  return true;
}

/// begin_feature_walk without the Wide starts where the float ones settle the first feature; else
/// the Wide starts of every feature (compute_feature_starts) and begin_feature_walk itself.
template <class W>
FilteredWalk<W> begin_filtered_walk(std::span<SamplingVertexT<W>> v, float q, ScanFilterProbe* probe) {
  const std::span<const SamplingVertexT<W>> cv(v.data(), v.size());
  FilteredWalk<W> w;
  std::int32_t first = 0;
  const bool settled = first_feature_in_float(cv, q, &first);
  if (settled) {
    w.walk = feature_walk_from<W>(2 * static_cast<std::int32_t>(v.size()), first);
  }
  if (!settled || probe != nullptr) {
    compute_feature_starts(v, static_cast<W>(q));
    const FeatureWalk<W> wide = begin_feature_walk<W>(cv);
    if (probe != nullptr) {
      probe->first_wide += settled ? 0 : 1;
      probe->first_violations += settled && wide.first != first ? 1 : 0;
    }
    w.walk = wide;
  }
  refresh_next_start(cv, q, &w);
  return w;
}

/// The order of two Wide values a_W, b_W from float images a, b: 1 when surely a_W < b_W, -1 when
/// surely a_W > b_W, 0 when the float gap does not settle it. `err` bounds |a - a_W| beyond the
/// terms here: the images of pseudo-angles shifted by whole turns (fl32 of a Wide value, or
/// fl(fl32(pseudo) + offset_f) for the Wide fl(pseudo + offset)) are within 3.2 u S of their Wide
/// values together with the gap's rounding, S = |a| + |b| + |offset_f|; the margin 2^-19 S = 32 u S,
/// plus 2^-100 for underflow, covers that and its own rounding.
inline int settled_order(float a, float b, float err, float offset_f) {
  using std::abs;
  const float gap = b - a;
  const float margin = err + 0x1p-19f * (abs(a) + abs(b) + abs(offset_f)) + 0x1p-100f;
  if (gap > margin) {
    return 1;
  }
  return gap < -margin ? -1 : 0;
}

/// The probe's record of one order decision: settled in float (and then checked against the
/// Wide one) or left to Wide.
inline void probe_order(ScanFilterProbe* probe, int settled, bool wide) {
  if (probe != nullptr) {
    ++(settled != 0 ? probe->walk_float : probe->walk_wide);
    probe->walk_violations += settled != 0 && wide != (settled > 0) ? 1 : 0;
  }
}

/// advance_feature_to with its comparisons next_start <= fl(pseudo + offset) settled in float
/// (settled_order, next_err for the start) where they can be, in Wide otherwise: the walk takes
/// the same steps. at_f = fl(fl32(r.pseudo) + offset_f), the float image of the ray.
template <class W>
void advance_filtered_walk_to(std::span<const SamplingVertexT<W>> v, const ScanRayT<W>& r, float at_f, const W& offset,
                              float offset_f, const W& q, float q_f, FilteredWalk<W>* w, ScanFilterProbe* probe) {
  bool has_at = false;
  W at{};
  while (w->walk.steps_left > 0) {
    // advance while next_start_W <= at_W; a start without a bound is left to Wide.
    const int settled = w->next_ok ? settled_order(w->next_start, at_f, w->next_err, offset_f) : 0;
    bool advance = settled > 0;
    if (settled == 0 || probe != nullptr) {
      if (!has_at) {
        at = r.pseudo + offset;
        has_at = true;
      }
      const bool wide = exact_next_start(v, q, w) <= at;
      if (probe != nullptr) {
        using std::abs;
        const double off = abs(static_cast<double>(w->next_start) - to_double(w->walk.next_start));
        probe->start_violations += w->next_ok && !(off <= static_cast<double>(w->next_err)) ? 1 : 0;
      }
      probe_order(probe, settled, wide);
      advance = wide;
    }
    if (!advance) {
      return;
    }
    step_feature(&w->walk);
    --w->walk.steps_left;
    refresh_next_start(v, q_f, w);
  }
}

}  // namespace sams::detail
