// SPDX-License-Identifier: MIT
// Velocity boxes: the encoder model of paper §6.5 (±e on each wheel of a differential drive),
// boxes containing 0 in v, in w or both, pure spin, reverse, standstill, and boxes at the edge
// of the domain (u within 1e-6 of 1.5 v_m). Every box keeps u <= 1.5 v_m at its corners.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "properties/gen/floats.hpp"
#include "sams/types.hpp"

namespace sams::gen {

enum class BoxKind { encoder, zero_in_v, zero_in_w, zero_in_both, spin, reverse, standstill, edge };

inline const char* box_kind_name(BoxKind k) {
  switch (k) {
    case BoxKind::encoder: return "encoder";
    case BoxKind::zero_in_v: return "zero_in_v";
    case BoxKind::zero_in_w: return "zero_in_w";
    case BoxKind::zero_in_both: return "zero_in_both";
    case BoxKind::spin: return "spin";
    case BoxKind::reverse: return "reverse";
    case BoxKind::standstill: return "standstill";
    case BoxKind::edge: return "edge";
  }
  return "?";
}

/// Largest u = sqrt(v^2 + D^2 w^2) over the corners of the box, in long double.
inline long double corner_speed(const VelocityBox& b, long double d) {
  long double u = 0;
  for (float v : {b.v_min, b.v_max}) {
    for (float w : {b.w_min, b.w_max}) {
      u = std::max(u, std::sqrt(static_cast<long double>(v) * v + d * d * w * w));
    }
  }
  return u;
}

/// Scales the box towards (0, 0) until u <= target at every corner (float rounding included).
inline VelocityBox fit_speed(VelocityBox b, long double d, long double target) {
  for (int i = 0; i < 200 && corner_speed(b, d) > target; ++i) {
    const float f = static_cast<float>(std::min<long double>(0.999L, target / corner_speed(b, d)));
    b = {b.v_min * f, b.v_max * f, b.w_min * f, b.w_max * f};
  }
  return b;
}

struct KindedBox {
  BoxKind kind;
  VelocityBox box;
};

/// A box for a vehicle with top table speed v_m and radius D (|w| <= 20, |v| <= 30 kept).
inline rc::Gen<KindedBox> velocity_box(float v_m, float d) {
  return rc::gen::exec([v_m, d] {
    const long double limit = 1.5L * v_m;
    const float v_top = std::min(30.0f, static_cast<float>(limit));
    const float w_top = d > 0 ? std::min(20.0f, static_cast<float>(limit / d)) : 20.0f;
    const auto kind = static_cast<BoxKind>(*sams::gen::in_range(0, 8));
    VelocityBox b{};
    switch (kind) {
      case BoxKind::encoder: {  // wheels v -+ w b/2, each known to within ±e
        const float v = *uniform(-0.5f, 1.0f) * v_top;
        const float w = *uniform(-0.8f, 0.8f) * w_top;
        const float e = *uniform(0.001f, 0.05f);
        const float track = *uniform(0.3f, 1.5f);
        // v = (v_r + v_l)/2, w = (v_r - v_l)/b: the wheel errors e |v_r| and e |v_l| give
        // v +- e max(|v|, |w| b/2) and w +- e max(2|v|/b, |w|).
        const float dv = e * std::max(std::fabs(v), std::fabs(w) * track / 2);
        const float dw = e * std::max(2.0f * std::fabs(v) / track, std::fabs(w));
        b = {v - dv, v + dv, w - dw, w + dw};
        break;
      }
      case BoxKind::zero_in_v:
        b = {-*uniform(0.0f, 0.5f) * v_top, *uniform(0.0f, 0.9f) * v_top, *uniform(0.0f, 0.5f) * w_top,
             *uniform(0.5f, 1.0f) * w_top};
        break;
      case BoxKind::zero_in_w:
        b = {*uniform(0.0f, 0.5f) * v_top, *uniform(0.5f, 1.0f) * v_top, -*uniform(0.0f, 0.5f) * w_top,
             *uniform(0.0f, 0.5f) * w_top};
        break;
      case BoxKind::zero_in_both:
        b = {-*uniform(0.0f, 0.5f) * v_top, *uniform(0.0f, 0.9f) * v_top, -*uniform(0.0f, 0.7f) * w_top,
             *uniform(0.0f, 0.7f) * w_top};
        break;
      case BoxKind::spin: {
        const float w = *uniform(-1.0f, 1.0f) * w_top;
        const float dv = *uniform(0.0f, 0.02f) * v_top;
        b = {-dv, dv, w - std::fabs(w) * 0.05f, w + std::fabs(w) * 0.05f};
        break;
      }
      case BoxKind::reverse:
        b = {-*uniform(0.5f, 1.0f) * v_top, -*uniform(0.0f, 0.5f) * v_top, -*uniform(0.0f, 0.3f) * w_top,
             *uniform(0.0f, 0.3f) * w_top};
        break;
      case BoxKind::standstill:
        b = {0.0f, 0.0f, 0.0f, 0.0f};
        break;
      case BoxKind::edge: {
        const float v = *uniform(0.3f, 1.0f) * v_top;
        b = {v * 0.98f, v, -*uniform(0.0f, 0.3f) * w_top, *uniform(0.0f, 0.3f) * w_top};
        break;
      }
    }
    if (b.v_min > b.v_max) std::swap(b.v_min, b.v_max);
    if (b.w_min > b.w_max) std::swap(b.w_min, b.w_max);
    const long double target = kind == BoxKind::edge ? limit * (1 - 1e-6L) : limit * 0.999L;
    b = fit_speed(b, d, target);
    if (kind == BoxKind::edge && corner_speed(b, d) > 0) {  // push the fastest corner to the edge
      for (int i = 0; i < 60; ++i) {
        const VelocityBox up{b.v_min * 1.0001f, b.v_max * 1.0001f, b.w_min * 1.0001f, b.w_max * 1.0001f};
        if (corner_speed(up, d) > target) break;
        b = up;
      }
    }
    return KindedBox{kind, b};
  });
}

}  // namespace sams::gen
