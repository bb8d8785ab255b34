// SPDX-License-Identifier: MIT
// Step 1 and step 1* with physics: BM*(v, w) = (rho(v, w) tau(u*) + latency) (v, w)
// (docs/braking-model.md §4, §6), and its enclosure over a velocity box.
#pragma once

#include <cmath>
#include <cstdint>

#include "sams/detail/common.hpp"
#include "sams/detail/soft_wide.hpp"
#include "sams/detail/physics_impl.hpp"
#include "sams/types.hpp"

namespace sams::detail {

template <class S, class T>
T characteristic_time_as(const VehicleT<S>& vehicle, const T& u);

/// BM*'s characteristic time rho tau(u*) at one motion, in Wide.
template <class S>
WideOf<S> star_time(const VehicleT<S>& vehicle, const WideOf<S>& v, const WideOf<S>& w, WideOf<S>* u) {
  const PreparedPhysicsT<S>& p = vehicle.physics;
  *u = wide_sqrt(energy_speed_squared(p, v, w));
  return dissipation_ratio(p, v, w) * characteristic_time_as(vehicle, *u);
}

/// [lo, hi] of u*^2 over the box [v0, v1] x [w0, w1] of one closed quadrant: the form is convex, so
/// its largest value is at a corner; its smallest is 0 at the origin, else on an edge.
template <class S>
void energy_range(const PreparedPhysicsT<S>& p, const WideOf<S> (&v)[2], const WideOf<S> (&w)[2],
                  WideOf<S>* lo, WideOf<S>* hi) {
  using W = WideOf<S>;
  W largest(0);
  W smallest(0);
  for (std::int32_t i = 0; i < 2; ++i) {
    for (std::int32_t j = 0; j < 2; ++j) {
      largest = max_of(largest, energy_speed_squared(p, v[i], w[j]));
    }
  }
  const bool has_origin = !(v[0] > W(0)) && !(v[1] < W(0)) && !(w[0] > W(0)) && !(w[1] < W(0));
  if (!has_origin) {
    bool first = true;
    for (std::int32_t i = 0; i < 2; ++i) {
      // Edge v = v[i]: minimum at w = -e_vw v / e_ww, clamped; edge w = w[i]: at v = -e_vw w.
      const W ws = max_of(w[0], min_of(w[1], wide_div(-p.energy_vw * v[i], p.energy_ww)));
      const W vs = max_of(v[0], min_of(v[1], -p.energy_vw * w[i]));
      const W a = energy_speed_squared(p, v[i], ws);
      const W b = energy_speed_squared(p, vs, w[i]);
      smallest = first ? min_of(a, b) : min_of(smallest, min_of(a, b));
      first = false;
    }
  }
  *lo = max_of(W(0), widen_down(smallest, 8));
  *hi = widen_up(largest, 8);
}

/// The sectors that hold the directions of a box of quadrant q (docs/braking-model.md §6): the
/// pseudo-angle t of each corner but the origin, widened by 1e-9 against rounding.
template <class S>
void sector_range(const PreparedPhysicsT<S>& p, std::int32_t q, const WideOf<S> (&v)[2], const WideOf<S> (&w)[2],
                  std::int32_t* first, std::int32_t* last, bool* one_direction = nullptr) {
  using W = WideOf<S>;
  using std::abs;
  using std::floor;
  constexpr std::int32_t per_quadrant = kBmStarSectors / 4;
  W t_lo(2);
  W t_hi(-1);
  for (std::int32_t i = 0; i < 2; ++i) {
    for (std::int32_t j = 0; j < 2; ++j) {
      const W a = abs(v[i]);
      const W b = abs(w[j] * p.scale);
      if (!(a + b > W(0))) {
        continue;
      }
      const W t = wide_div(q % 2 == 0 ? b : a, a + b);
      t_lo = min_of(t_lo, t);
      t_hi = max_of(t_hi, t);
    }
  }
  if (t_hi < t_lo) {  // the box is the origin alone: no direction, any sector serves
    t_lo = W(0);
    t_hi = W(0);
  }
  if (one_direction != nullptr) {
    *one_direction = t_lo == t_hi;
  }
  const W slack(1e-9);
  const W lo = floor(t_lo * W(per_quadrant) - slack);
  const W hi = floor(t_hi * W(per_quadrant) + slack);
  const auto clamp = [](const W& x) {
    return x < W(0) ? std::int32_t{0} : x > W(per_quadrant - 1) ? per_quadrant - 1 : static_cast<std::int32_t>(to_double(x));
  };
  *first = q * per_quadrant + clamp(lo);
  *last = q * per_quadrant + clamp(hi);
}

/// Running extremes of step 1 and step 1*: the box of every part added so far.
template <class W>
struct BoxAccumulator {
  W s_min{};
  W s_max{};
  W a_min{};
  W a_max{};
  bool empty = true;

  void add(const W& s_lo, const W& s_hi, const W& a_lo, const W& a_hi) {
    if (empty) {
      s_min = s_lo;
      s_max = s_hi;
      a_min = a_lo;
      a_max = a_hi;
      empty = false;
      return;
    }
    s_min = min_of(s_min, s_lo);
    s_max = max_of(s_max, s_hi);
    a_min = min_of(a_min, a_lo);
    a_max = max_of(a_max, a_hi);
  }
};

/// x * [lo, hi] for x of one sign, widened outward by one rounding.
template <class W>
void scale_range(const W& x0, const W& x1, const W& t_lo, const W& t_hi, W* lo, W* hi) {
  // x in [x0, x1] of one sign, t in [t_lo, t_hi] positive: the product's extremes are corners.
  const W a = x0 * t_lo;
  const W b = x0 * t_hi;
  const W c = x1 * t_lo;
  const W d = x1 * t_hi;
  *lo = widen_down(min_of(min_of(a, b), min_of(c, d)), 1);
  *hi = widen_up(max_of(max_of(a, b), max_of(c, d)), 1);
}

/// One box of a closed quadrant q: Lambda in [rho_lo tau(u*_lo), rho_hi tau(u*_hi)] + latency,
/// times its v and w ranges.
template <class S>
void star_part(const VehicleT<S>& vehicle, std::int32_t q, const WideOf<S> (&v)[2], const WideOf<S> (&w)[2],
               BoxAccumulator<WideOf<S>>* acc) {
  using W = WideOf<S>;
  const PreparedPhysicsT<S>& p = vehicle.physics;
  W u2_lo;
  W u2_hi;
  energy_range(p, v, w, &u2_lo, &u2_hi);
  const W u_hi = widen_up(wide_sqrt(u2_hi), 2);
  const W u_lo = widen_down(wide_sqrt(u2_lo), 2);
  std::int32_t first = 0;
  std::int32_t last = 0;
  bool one_direction = false;
  sector_range(p, q, v, w, &first, &last, &one_direction);
  W rho_lo = static_cast<W>(p.rho_lo[static_cast<std::size_t>(first)]);
  W rho_hi = static_cast<W>(p.rho_hi[static_cast<std::size_t>(first)]);
  for (std::int32_t k = first + 1; k <= last; ++k) {
    rho_lo = min_of(rho_lo, static_cast<W>(p.rho_lo[static_cast<std::size_t>(k)]));
    rho_hi = max_of(rho_hi, static_cast<W>(p.rho_hi[static_cast<std::size_t>(k)]));
  }
  if (one_direction) {
    // Every motion of the box has one direction (a point box, or a box on an axis): rho is that
    // direction's, evaluated at the corner farthest out (a few dozen roundings, widened by 64).
    const W at = dissipation_ratio(p, v[v[1] != W(0) ? 1 : 0], w[w[1] != W(0) ? 1 : 0]);
    rho_lo = widen_down(at, 64);
    rho_hi = widen_up(at, 64);
  }
  // tau is non-decreasing in u for a convex table through (0, 0) (step 1's own argument).
  const W tau_lo = widen_down(characteristic_time_as(vehicle, u_lo), 4);
  const W tau_hi = widen_up(characteristic_time_as(vehicle, u_hi), 4);
  const W latency = static_cast<W>(vehicle.latency);
  const W time_lo = widen_down(widen_down(rho_lo * tau_lo, 1) + latency, 1);
  const W time_hi = widen_up(widen_up(rho_hi * tau_hi, 1) + latency, 1);
  W s_lo;
  W s_hi;
  W a_lo;
  W a_hi;
  scale_range(v[0], v[1], time_lo, time_hi, &s_lo, &s_hi);
  scale_range(w[0], w[1], time_lo, time_hi, &a_lo, &a_hi);
  acc->add(s_lo, s_hi, a_lo, a_hi);
}

/// Step 1* with BM*: the velocity box is cut at v = 0 and w = 0 into parts of closed quadrants;
/// a part whose directions span more than two sectors is cut into kBmStarSubdivisions^2 boxes.
/// Each box contributes the enclosure of star_part; the union encloses BM* over the velocity box.
template <class S>
Status braking_star_interval(const VehicleT<S>& vehicle, const VelocityBoxT<S>& box, BrakingBoxT<S>* out,
                             const WideOf<S>& limit, Diagnostic* d) {
  using W = WideOf<S>;
  const W vb[2] = {static_cast<W>(box.v_min), static_cast<W>(box.v_max)};
  const W wb[2] = {static_cast<W>(box.w_min), static_cast<W>(box.w_max)};
  // u* is convex, so its largest value over the box is at a corner: the domain rule of step 1.
  W u2_max(0);
  for (const W& v : vb) {
    for (const W& w : wb) {
      u2_max = max_of(u2_max, energy_speed_squared(vehicle.physics, v, w));
    }
  }
  if (const W u = wide_sqrt(u2_max); u > limit) {
    return reject(d, Status::speed_beyond_braking_table, "velocity", -1, "u", to_double(u), to_double(limit));
  }
  BoxAccumulator<W> acc;
  for (std::int32_t q = 0; q < 4; ++q) {
    // Quadrant q: 0 (v >= 0, w >= 0), 1 (v <= 0, w >= 0), 2 (v <= 0, w <= 0), 3 (v >= 0, w <= 0).
    const bool v_positive = q == 0 || q == 3;
    const bool w_positive = q <= 1;
    const W v[2] = {v_positive ? max_of(vb[0], W(0)) : vb[0], v_positive ? vb[1] : min_of(vb[1], W(0))};
    const W w[2] = {w_positive ? max_of(wb[0], W(0)) : wb[0], w_positive ? wb[1] : min_of(wb[1], W(0))};
    if (v[1] < v[0] || w[1] < w[0]) {
      continue;
    }
    std::int32_t first = 0;
    std::int32_t last = 0;
    sector_range(vehicle.physics, q, v, w, &first, &last);
    const std::int32_t parts = last - first + 1 > 2 ? kBmStarSubdivisions : 1;
    for (std::int32_t i = 0; i < parts; ++i) {
      // Shared cut values: part i ends where part i + 1 begins, and the outer ends are exact.
      const W v_part[2] = {i == 0 ? v[0] : v[0] + (v[1] - v[0]) * W(i) / W(parts),
                           i + 1 == parts ? v[1] : v[0] + (v[1] - v[0]) * W(i + 1) / W(parts)};
      for (std::int32_t j = 0; j < parts; ++j) {
        const W w_part[2] = {j == 0 ? w[0] : w[0] + (w[1] - w[0]) * W(j) / W(parts),
                             j + 1 == parts ? w[1] : w[0] + (w[1] - w[0]) * W(j + 1) / W(parts)};
        star_part(vehicle, q, v_part, w_part, &acc);
      }
    }
  }
  *out = BrakingBoxT<S>{round_down<S>(acc.s_min), round_up<S>(acc.s_max), round_down<S>(acc.a_min),
                        round_up<S>(acc.a_max)};
  return accept(d);
}

}  // namespace sams::detail
