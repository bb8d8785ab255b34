// SPDX-License-Identifier: MIT
// BM*'s physics (docs/braking-model.md): the checks of SPEC §5 `physics`, the energy form, the
// dissipation ratio rho of a direction of motion, and its enclosure per direction sector, prepared
// once per vehicle.
//
// Notation (docs/braking-model.md §2-§4). A motion (v, w) keeps its curvature while braking (A2),
// so it is lambda (v, w) with lambda falling from 1 to 0. Brake k at b_k moves at
// w_k = |(v - y_k w, x_k w)|; the kinetic energy is E = m u*^2 / 2 with
// u*^2 = v^2 - 2 y_g v w + (J / m) w^2. Per kind e (coulomb 0, proportional 1, power -1) the curved
// dissipation is D_e = sum c_k w_k^(e+1) (power: sum of the c_k of the brakes that move) and
// the straight one at the same energy S_e = C_e u*^(e+1), C_e = sum c_k. rho = max_e S_e / D_e
// stretches the straight characteristic time at speed u* into a bound of the curved one.
#pragma once

#include <cmath>
#include <cstdint>

#include "sams/detail/common.hpp"
#include "sams/detail/soft_wide.hpp"
#include "sams/scalar.hpp"
#include "sams/types.hpp"

namespace sams::detail {

inline constexpr std::int32_t kKindCount = 3;  // coulomb, proportional, power: the kinds BM* admits

inline std::int32_t kind_index(BrakeKind kind) { return static_cast<std::int32_t>(kind); }

template <class S>
Status check_physics_coordinate(const S& value, const char* field, std::int32_t index, const char* member,
                                Diagnostic* d) {
  using std::abs;
  if (!is_finite(value)) {
    return reject(d, Status::value_not_finite, field, index, member, to_double(value), 0.0);
  }
  if (abs(value) > S(kMaxCoordinate)) {
    return reject(d, Status::physics_coordinate_out_of_range, field, index, member, to_double(value),
                  kMaxCoordinate);
  }
  return Status::safe;
}

/// The rules of SPEC §5 `physics` that need no preparation: mass, brakes, centroid, inertia.
template <class S>
Status check_physics(const PhysicsConfigT<S>& p, Diagnostic* d) {
  using W = WideOf<S>;
  if (!is_finite(p.mass)) {
    return reject(d, Status::value_not_finite, "physics.mass", -1, nullptr, to_double(p.mass), 0.0);
  }
  if (!(p.mass > S(0)) || p.mass > S(kMaxMass)) {
    return reject(d, Status::physics_mass_out_of_range, "physics.mass", -1, nullptr, to_double(p.mass),
                  p.mass > S(0) ? double{kMaxMass} : 0.0);
  }
  if (p.brakes.empty()) {
    return reject(d, Status::physics_brakes_empty, "physics.brakes", -1, nullptr, 0.0, 1.0);
  }
  if (p.brakes.size() > static_cast<std::size_t>(kMaxBrakes)) {
    return reject(d, Status::physics_brakes_too_many, "physics.brakes", -1, nullptr,
                  static_cast<double>(p.brakes.size()), kMaxBrakes);
  }
  for (std::size_t i = 0; i < p.brakes.size(); ++i) {
    const auto index = static_cast<std::int32_t>(i);
    const BrakeT<S>& b = p.brakes[i];
    if (const Status st = check_physics_coordinate(b.at.x, "physics.brakes", index, "at.x", d); st != Status::safe) {
      return st;
    }
    if (const Status st = check_physics_coordinate(b.at.y, "physics.brakes", index, "at.y", d); st != Status::safe) {
      return st;
    }
    const auto kind = static_cast<std::int32_t>(b.kind);
    if (kind < 0 || kind > static_cast<std::int32_t>(BrakeKind::viscous)) {
      return reject(d, Status::physics_brake_kind_invalid, "physics.brakes", index, "kind", kind,
                    static_cast<double>(BrakeKind::viscous));
    }
    if (b.kind == BrakeKind::viscous) {
      return reject(d, Status::physics_brake_viscous, "physics.brakes", index, "kind", kind,
                    static_cast<double>(BrakeKind::power));
    }
    if (!is_finite(b.c)) {
      return reject(d, Status::value_not_finite, "physics.brakes", index, "c", to_double(b.c), 0.0);
    }
    if (!(b.c > S(0)) || b.c > S(kMaxBrakeCoefficient)) {
      return reject(d, Status::physics_brake_coefficient_out_of_range, "physics.brakes", index, "c",
                    to_double(b.c), b.c > S(0) ? double{kMaxBrakeCoefficient} : 0.0);
    }
  }
  if (const Status st = check_physics_coordinate(p.centroid.x, "physics.centroid", 0, nullptr, d);
      st != Status::safe) {
    return st;
  }
  if (const Status st = check_physics_coordinate(p.centroid.y, "physics.centroid", 1, nullptr, d);
      st != Status::safe) {
    return st;
  }
  if (!is_finite(p.inertia)) {
    return reject(d, Status::value_not_finite, "physics.inertia", -1, nullptr, to_double(p.inertia), 0.0);
  }
  // J about the mass centre, J - m |g|^2, must be positive: then u*^2 is positive definite.
  const W gx = static_cast<W>(p.centroid.x);
  const W gy = static_cast<W>(p.centroid.y);
  const W about_centroid = static_cast<W>(p.mass) * (gx * gx + gy * gy);
  const W limit = static_cast<W>(kMaxMass) * W(2) * static_cast<W>(kMaxCoordinate) * static_cast<W>(kMaxCoordinate);
  if (!(static_cast<W>(p.inertia) > about_centroid) || static_cast<W>(p.inertia) > limit) {
    return reject(d, Status::physics_inertia_out_of_range, "physics.inertia", -1, nullptr, to_double(p.inertia),
                  to_double(about_centroid));
  }
  return Status::safe;
}

/// u*^2 = v^2 + 2 e_vw v w + e_ww w^2 of the prepared energy form.
template <class S, class W>
W energy_speed_squared(const PreparedPhysicsT<S>& p, const W& v, const W& w) {
  return v * v + W(2) * p.energy_vw * v * w + p.energy_ww * w * w;
}

/// Brake k's velocity (v - y_k w, x_k w) for the motion (v, w).
template <class S, class W>
void brake_velocity(const BrakeT<S>& b, const W& v, const W& w, W* zx, W* zy) {
  *zx = v - static_cast<W>(b.at.y) * w;
  *zy = static_cast<W>(b.at.x) * w;
}

/// rho(v, w) of docs/braking-model.md (4.4) at one motion, in W: max over the kinds present of
/// S_e / D_e; 1 at standstill and for straight motion. A prepared vehicle has D_e > 0 for every
/// direction (else rho_max would be infinite and preparation refused), so no division by zero.
template <class S, class W>
W dissipation_ratio(const PreparedPhysicsT<S>& p, const W& v, const W& w) {
  if (v == W(0) && w == W(0)) {
    return W(1);
  }
  const W u2 = energy_speed_squared(p, v, w);
  W dissipation[kKindCount] = {W(0), W(0), W(0)};
  for (std::int32_t k = 0; k < p.brake_count; ++k) {
    const BrakeT<S>& b = p.brakes[static_cast<std::size_t>(k)];
    W zx;
    W zy;
    brake_velocity(b, v, w, &zx, &zy);
    const W speed2 = zx * zx + zy * zy;
    const W c = static_cast<W>(b.c);
    switch (b.kind) {
      case BrakeKind::coulomb: dissipation[0] += c * wide_sqrt(speed2); break;
      case BrakeKind::proportional: dissipation[1] += c * speed2; break;
      case BrakeKind::power:
      case BrakeKind::viscous:  // refused by check_physics; never in a prepared vehicle
        if (speed2 > W(0)) {  // a power brake at the centre of rotation does no work
          dissipation[2] += c;
        }
        break;
    }
  }
  const W straight[kKindCount] = {p.total[0] * wide_sqrt(u2), p.total[1] * u2, p.total[2]};
  W rho(0);
  for (std::int32_t e = 0; e < kKindCount; ++e) {
    if (p.total[static_cast<std::size_t>(e)] > W(0)) {
      // D_e rounds to 0 only within rounding of a stand-still direction: rho_max bounds it there.
      rho = max_of(rho, dissipation[e] > W(0) ? straight[e] / dissipation[e] : static_cast<W>(p.rho_max));
    }
  }
  return rho;
}

/// A convex function f on [0, 1] known by its ends and one-sided slopes there: the lower bound
/// max(f0 + g0 s, f1 + g1 (s - 1)) minimised over s (docs/braking-model.md §5).
template <class W>
W convex_lower_bound(const W& f0, const W& g0, const W& f1, const W& g1) {
  if (!(g0 < W(0))) {
    return f0;
  }
  if (!(g1 > W(0))) {
    return f1;
  }
  const W s = (f1 - g1 - f0) / (g0 - g1);
  return min_of(min_of(f0, f1), f0 + g0 * s);
}

/// min over s in [0, 1] of a + 2 b s + c s^2 with c >= 0.
template <class W>
W quadratic_min(const W& a, const W& b, const W& c) {
  W s = c > W(0) ? -b / c : W(0);
  s = max_of(W(0), min_of(W(1), s));
  return a + W(2) * b * s + c * s * s;
}

/// The diamond point of pseudo-angle t in [0, 1] of quadrant q, in (a, b) = (v, scale w).
template <class W>
void diamond_point(std::int32_t q, const W& t, W* a, W* b) {
  switch (q) {
    case 0: *a = W(1) - t; *b = t; break;
    case 1: *a = -t; *b = W(1) - t; break;
    case 2: *a = t - W(1); *b = -t; break;
    default: *a = t; *b = t - W(1); break;
  }
}

/// Enclosure [lo, hi] of rho over the directions of sector `sector` (docs/braking-model.md §5):
/// the sector's two boundary directions, scaled onto the ellipse u* = 1, span a chord on which
/// u* <= 1; each kind's curved dissipation is bounded below on the chord (convex: two tangents;
/// quadratic: its minimum) and above at its ends. False when the bound is unbounded (a kind
/// whose brakes can all stand still in a direction of the sector).
template <class S>
bool sector_ratio_bounds(const PreparedPhysicsT<S>& p, std::int32_t sector, WideOf<S>* lo, WideOf<S>* hi) {
  using W = WideOf<S>;
  using std::abs;
  constexpr std::int32_t per_quadrant = kBmStarSectors / 4;
  const std::int32_t q = sector / per_quadrant;
  const std::int32_t j = sector % per_quadrant;
  W ends[2][2];
  for (std::int32_t i = 0; i < 2; ++i) {
    W a;
    W b;
    diamond_point(q, W(j + i) / W(per_quadrant), &a, &b);
    const W v = a;
    const W w = b / p.scale;
    const W norm = wide_sqrt(energy_speed_squared(p, v, w));
    ends[i][0] = v / norm;
    ends[i][1] = w / norm;
  }
  const W dv = ends[1][0] - ends[0][0];
  const W dw = ends[1][1] - ends[0][1];
  // u*^2 along the chord: its minimum bounds u* from below (for the lower bound of rho).
  const W e_a = energy_speed_squared(p, ends[0][0], ends[0][1]);
  const W e_b = ends[0][0] * dv + p.energy_vw * (ends[0][0] * dw + ends[0][1] * dv) + p.energy_ww * ends[0][1] * dw;
  const W e_c = energy_speed_squared(p, dv, dw);
  const W u2_min = max_of(W(0), quadratic_min(e_a, e_b, e_c));
  const W u_min = wide_sqrt(u2_min);
  W f0[kKindCount] = {W(0), W(0), W(0)};  // coulomb sum c |z| at the ends, slopes there
  W f1[kKindCount] = {W(0), W(0), W(0)};
  W g0(0);
  W g1(0);
  W quad_b(0);
  W quad_c(0);
  W moving_power(0);  // power brakes that move in every direction of the sector
  W slack(0);         // scale of the rounding of the sums: |terms|
  for (std::int32_t k = 0; k < p.brake_count; ++k) {
    const BrakeT<S>& brake = p.brakes[static_cast<std::size_t>(k)];
    const W c = static_cast<W>(brake.c);
    W z0x;
    W z0y;
    W dzx;
    W dzy;
    brake_velocity(brake, ends[0][0], ends[0][1], &z0x, &z0y);
    brake_velocity(brake, dv, dw, &dzx, &dzy);
    const W z1x = z0x + dzx;
    const W z1y = z0y + dzy;
    const W n0 = wide_sqrt(z0x * z0x + z0y * z0y);
    const W n1 = wide_sqrt(z1x * z1x + z1y * z1y);
    const W nd = wide_sqrt(dzx * dzx + dzy * dzy);
    const W dot0 = z0x * dzx + z0y * dzy;
    const W dot1 = z1x * dzx + z1y * dzy;
    switch (brake.kind) {
      case BrakeKind::coulomb:
        f0[0] += c * n0;
        f1[0] += c * n1;
        g0 += c * (n0 > W(0) ? dot0 / n0 : nd);
        g1 += c * (n1 > W(0) ? dot1 / n1 : -nd);
        slack += c * (n0 + n1 + W(2) * nd);
        break;
      case BrakeKind::proportional:
        f0[1] += c * n0 * n0;
        f1[1] += c * n1 * n1;
        quad_b += c * dot0;
        quad_c += c * nd * nd;
        slack += c * (n0 * n0 + n1 * n1 + W(2) * abs(dot0) + nd * nd);
        break;
      case BrakeKind::power:
      case BrakeKind::viscous: {  // viscous: refused by check_physics before this runs
        // The brake stands still somewhere in the sector when |z|^2 reaches ~0 on the chord.
        const W reach = quadratic_min(n0 * n0, dot0, nd * nd);
        if (reach > W(64) * ScalarTraits<W>::epsilon() * (n0 * n0 + nd * nd)) {
          moving_power += c;
        }
        break;
      }
    }
  }
  const W margin = W(64) * ScalarTraits<W>::epsilon();
  W rho_hi(0);
  W rho_lo(0);
  if (p.total[0] > W(0)) {
    const W lower = convex_lower_bound(f0[0], g0, f1[0], g1) - margin * slack;
    if (!(lower > W(0))) {
      return false;
    }
    rho_hi = max_of(rho_hi, p.total[0] / lower);
    rho_lo = max_of(rho_lo, p.total[0] * u_min / max_of(f0[0], f1[0]));
  }
  if (p.total[1] > W(0)) {
    const W lower = quadratic_min(f0[1], quad_b, quad_c) - margin * slack;
    if (!(lower > W(0))) {
      return false;
    }
    rho_hi = max_of(rho_hi, p.total[1] / lower);
    rho_lo = max_of(rho_lo, p.total[1] * u2_min / max_of(f0[1], f1[1]));
  }
  if (p.total[2] > W(0)) {
    if (!(moving_power > W(0))) {
      return false;
    }
    rho_hi = max_of(rho_hi, p.total[2] / moving_power);
    rho_lo = max_of(rho_lo, W(1));
  }
  *hi = widen_up(rho_hi, 64);
  *lo = widen_down(rho_lo, 64);
  return true;
}

/// Copies the physics into the prepared vehicle and encloses rho per sector. Fails with
/// physics_dissipation_ratio_too_large when some sector's bound exceeds kMaxDissipationRatio.
template <class S>
Status prepare_physics(const PhysicsConfigT<S>& config, const WideOf<S>& scale, PreparedPhysicsT<S>* p,
                       Diagnostic* d) {
  using W = WideOf<S>;
  p->brake_count = static_cast<std::int32_t>(config.brakes.size());
  p->total = {W(0), W(0), W(0)};
  for (std::size_t k = 0; k < config.brakes.size(); ++k) {
    p->brakes[k] = config.brakes[k];
    p->total[static_cast<std::size_t>(kind_index(config.brakes[k].kind))] += static_cast<W>(config.brakes[k].c);
  }
  p->mass = config.mass;
  p->inertia = config.inertia;
  p->centroid = config.centroid;
  p->energy_vw = -static_cast<W>(config.centroid.y);
  p->energy_ww = static_cast<W>(config.inertia) / static_cast<W>(config.mass);
  p->scale = scale;
  W largest(0);
  std::int32_t worst = 0;
  for (std::int32_t k = 0; k < kBmStarSectors; ++k) {
    W lo(0);
    W hi(0);
    const bool bounded = sector_ratio_bounds(*p, k, &lo, &hi);
    if (!bounded || !(hi <= W(kMaxDissipationRatio))) {
      // The value is the sector's bound; an unbounded one is reported as float's largest.
      return reject(d, Status::physics_dissipation_ratio_too_large, "physics.brakes", -1, "rho",
                    bounded ? to_double(hi) : 3.4028234663852886e38, kMaxDissipationRatio);
    }
    p->rho_lo[static_cast<std::size_t>(k)] = round_down<S>(lo);
    p->rho_hi[static_cast<std::size_t>(k)] = round_up<S>(hi);
    if (hi > largest) {
      largest = hi;
      worst = k;
    }
  }
  p->rho_max = p->rho_hi[static_cast<std::size_t>(worst)];
  return Status::safe;
}

}  // namespace sams::detail
